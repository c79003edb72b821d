// ParaView's file series (`NAME.vtk.series`, JSON): every frame file with its simulated time, so
// that ParaView's time axis is the simulation's. Rewritten atomically after each frame, so a
// killed run leaves a series of the frames it finished.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace hydrolink::io {

class FileSeries {
 public:
  explicit FileSeries(std::filesystem::path path) : path_(std::move(path)) {}
  // `file` relative to the series file's directory.
  void add(const std::string &file, double time);

 private:
  std::filesystem::path path_;
  std::vector<std::pair<std::string, double>> files_;
};

}  // namespace hydrolink::io
