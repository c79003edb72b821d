#include "hydrolink/io/atomic_file.hpp"

#include <fstream>
#include <stdexcept>

namespace hydrolink::io {

void write_atomically(const std::filesystem::path &path,
                      const std::function<void(std::ostream &)> &write) {
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    write(out);
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace hydrolink::io
