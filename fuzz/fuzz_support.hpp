// Shared by the fuzz targets: a private scratch directory per process, removed at exit,
// writing an input into a file there (the loaders read paths, not buffers), and the leak
// suppressions.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

// Leaks that are not hydrolink's (each target includes this header once):
// - gz-physics' DART plugin profiles every world step with ign-common's Remotery, whose samples
//   LeakSanitizer cannot see being held;
// - ign-common's COLLADA loader loses the mesh it is building when reading it throws (the
//   exception becomes an InputError).
extern "C" const char *__lsan_default_suppressions() {
  return "leak:libignition-common4-profiler.so\n"
         "leak:ignition::common::ColladaLoader::Load\n";
}
extern "C" const char *__lsan_default_options() { return "print_suppressions=0"; }

namespace hydrolink::fuzz {

class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "hydrolink_fuzz_XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) {
      std::perror("hydrolink fuzz: mkdtemp");
      std::abort();
    }
    path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);  // does not follow symbolic links
  }
  ScratchDir(const ScratchDir &) = delete;
  ScratchDir &operator=(const ScratchDir &) = delete;

  const std::filesystem::path &path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline void write_file(const std::filesystem::path &file, const void *data, std::size_t size) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(static_cast<const char *>(data), static_cast<std::streamsize>(size));
  if (!out.flush()) {
    std::fprintf(stderr, "hydrolink fuzz: cannot write %s\n", file.c_str());
    std::abort();
  }
}

// With HYDROLINK_FUZZ_VERBOSE set, says what became of each input (replaying inputs by hand).
inline void report(const char *outcome) {
  static const bool verbose = std::getenv("HYDROLINK_FUZZ_VERBOSE") != nullptr;
  if (verbose) std::fprintf(stderr, "hydrolink fuzz: %s\n", outcome);
}

}  // namespace hydrolink::fuzz
