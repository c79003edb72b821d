// Writes body surfaces into one legacy VTK polydata file; the layout is described in the header.
#include "hydrolink/io/bodies_vtk.hpp"

#include "hydrolink/io/atomic_file.hpp"
#include "hydrolink/io/big_endian.hpp"

#include <fmt/format.h>

#include <iterator>
#include <vector>

namespace hydrolink::io {

void write_bodies_vtk(const std::filesystem::path &file, const SurfaceFrame &surfaces) {
  const std::size_t points = surfaces.vertices.size(), triangles = surfaces.triangles.size();
  std::vector<char> buf;
  buf.reserve(12 * points + 20 * triangles + 1024);
  auto text = std::back_inserter(buf);
  fmt::format_to(text,
                 "# vtk DataFile Version 3.0\nhydrolink bodies, time {:.9g} s\nBINARY\n"
                 "DATASET POLYDATA\nPOINTS {} float\n",
                 surfaces.time, points);
  for (const Vec3f &v : surfaces.vertices)
    for (int k = 0; k < 3; ++k) put_big_endian(buf, v[k]);
  fmt::format_to(text, "\nPOLYGONS {} {}\n", triangles, 4 * triangles);
  for (const auto &t : surfaces.triangles) {
    put_big_endian(buf, std::int32_t{3});
    for (const std::int32_t i : t) put_big_endian(buf, i);
  }
  fmt::format_to(text, "\nCELL_DATA {}\nSCALARS body int 1\nLOOKUP_TABLE default\n", triangles);
  for (const std::int32_t body : surfaces.body) put_big_endian(buf, body);
  buf.push_back('\n');
  write_atomically(file, [&](std::ostream &out) {
    out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
  });
}

}  // namespace hydrolink::io
