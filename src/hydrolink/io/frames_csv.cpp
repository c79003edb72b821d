#include "hydrolink/io/frames_csv.hpp"

#include <fmt/format.h>

namespace hydrolink::io {

FrameIndex::FrameIndex(const std::filesystem::path &path)
    : out_(path, "frame,time,file,bodies_file,bgeo_file,particles,emitted,removed") {}

void FrameIndex::add(int frame, double time, const FrameFiles &files, const Snapshot &s) {
  out_.append(fmt::format("{},{:.9g},{},{},{},{},{},{}\n", frame, time, files.vtk, files.bodies,
                          files.bgeo, s.particles.size(), s.emitted, s.removed));
}

}  // namespace hydrolink::io
