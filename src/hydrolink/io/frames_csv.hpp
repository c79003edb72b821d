// frames.csv: one row `frame,time,file,bodies_file,bgeo_file,particles,emitted,removed` per
// output frame, files relative to the output dir: the fluid's .vtk frame, the bodies' .vtk frame
// and the fluid's .bgeo frame, each empty when not written (format not chosen, no collision
// shape); then the fluid particles in the frame, and those emitted and removed by sinks so far.
#pragma once

#include "hydrolink/io/csv_file.hpp"
#include "hydrolink/io/snapshot.hpp"

#include <filesystem>
#include <string>

namespace hydrolink::io {

struct FrameFiles {
  std::string vtk, bodies, bgeo;
};

class FrameIndex {
 public:
  explicit FrameIndex(const std::filesystem::path &path);
  void add(int frame, double time, const FrameFiles &files, const Snapshot &snapshot);

 private:
  CsvFile out_;
};

}  // namespace hydrolink::io
