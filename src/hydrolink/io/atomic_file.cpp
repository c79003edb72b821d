#include "hydrolink/io/atomic_file.hpp"

#include "hydrolink/io/output_error.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

namespace hydrolink::io {

std::string last_write_error() { return errno != 0 ? std::strerror(errno) : "the write failed"; }

void write_atomically(const std::filesystem::path &path,
                      const std::function<void(std::ostream &)> &write) {
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  errno = 0;
  bool written = false;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (out) {
      try {
        write(out);
      } catch (...) {
        out.close();
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw;
      }
      out.close();  // flushes; a full disk shows here at the latest
      written = !out.fail();
    }
  }
  std::error_code renamed;
  if (written) std::filesystem::rename(tmp, path, renamed);
  if (written && !renamed) return;
  const std::string reason = written ? renamed.message() : last_write_error();
  std::error_code ignored;
  std::filesystem::remove(tmp, ignored);
  throw OutputError(path.string() + ": " + reason);
}

void create_output_directories(const std::filesystem::path &path) {
  std::error_code error;
  std::filesystem::create_directories(path, error);
  if (error) throw OutputError(path.string() + ": " + error.message());
}

}  // namespace hydrolink::io
