#include "hydrolink/io/frames_csv.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace hydrolink::io {

FrameIndex::FrameIndex(const std::filesystem::path &path) : out_(path, std::ios::trunc) {
  if (!out_) throw std::runtime_error("cannot write " + path.string());
  out_ << "frame,time,file,bodies_file,bgeo_file\n" << std::flush;
}

void FrameIndex::add(int frame, double time, const FrameFiles &files) {
  out_ << fmt::format("{},{:.9g},{},{},{}\n", frame, time, files.vtk, files.bodies, files.bgeo)
       << std::flush;
}

}  // namespace hydrolink::io
