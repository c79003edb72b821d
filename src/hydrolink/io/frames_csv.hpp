// frames.csv: one row `frame,time,file` per output frame, file relative to the output dir.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace hydrolink::io {

class FrameIndex {
 public:
  explicit FrameIndex(const std::filesystem::path &path);
  void add(int frame, double time, const std::string &file);

 private:
  std::ofstream out_;
};

}  // namespace hydrolink::io
