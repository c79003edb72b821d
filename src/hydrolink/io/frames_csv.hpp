// frames.csv: one row `frame,time,file,bodies_file` per output frame, files relative to the
// output dir (bodies_file empty when the world has no collision shape).
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace hydrolink::io {

class FrameIndex {
 public:
  explicit FrameIndex(const std::filesystem::path &path);
  void add(int frame, double time, const std::string &file, const std::string &bodies_file);

 private:
  std::ofstream out_;
};

}  // namespace hydrolink::io
