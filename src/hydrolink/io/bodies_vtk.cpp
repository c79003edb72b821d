// Writes body surfaces into one legacy VTK polydata file; the layout is described in the header.
#include "hydrolink/io/bodies_vtk.hpp"

#include "hydrolink/io/atomic_file.hpp"
#include "hydrolink/io/big_endian.hpp"

#include <fmt/format.h>

#include <iterator>
#include <vector>

namespace hydrolink::io {
namespace {

void put_points(std::vector<char> &buf, std::span<const SurfacePart> parts) {
  for (const SurfacePart &part : parts)
    for (const Vec3 &v : part.mesh->vertices) {
      const Vec3 w = part.pose * v;
      for (int k = 0; k < 3; ++k) put_big_endian(buf, static_cast<float>(w[k]));
    }
}

// Each part's indices are shifted past the vertices of the parts before it.
void put_triangles(std::vector<char> &buf, std::span<const SurfacePart> parts) {
  std::int32_t first = 0;
  for (const SurfacePart &part : parts) {
    for (const auto &t : part.mesh->triangles) {
      put_big_endian(buf, std::int32_t{3});
      for (const std::uint32_t i : t) put_big_endian(buf, first + static_cast<std::int32_t>(i));
    }
    first += static_cast<std::int32_t>(part.mesh->vertices.size());
  }
}

void put_bodies(std::vector<char> &buf, std::span<const SurfacePart> parts) {
  for (const SurfacePart &part : parts)
    for (std::size_t t = 0; t < part.mesh->triangles.size(); ++t) put_big_endian(buf, part.body);
}

}  // namespace

void write_bodies_vtk(const std::filesystem::path &file, std::span<const SurfacePart> parts,
                      double time) {
  std::size_t points = 0, triangles = 0;
  for (const SurfacePart &part : parts) {
    points += part.mesh->vertices.size();
    triangles += part.mesh->triangles.size();
  }
  std::vector<char> buf;
  buf.reserve(12 * points + 20 * triangles + 1024);
  auto text = std::back_inserter(buf);
  fmt::format_to(text,
                 "# vtk DataFile Version 3.0\nhydrolink bodies, time {:.9g} s\nBINARY\n"
                 "DATASET POLYDATA\nPOINTS {} float\n",
                 time, points);
  put_points(buf, parts);
  fmt::format_to(text, "\nPOLYGONS {} {}\n", triangles, 4 * triangles);
  put_triangles(buf, parts);
  fmt::format_to(text, "\nCELL_DATA {}\nSCALARS body int 1\nLOOKUP_TABLE default\n", triangles);
  put_bodies(buf, parts);
  buf.push_back('\n');
  write_atomically(file, [&](std::ostream &out) {
    out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
  });
}

}  // namespace hydrolink::io
