#include "hydrolink/io/vtk.hpp"

#include "hydrolink/io/atomic_file.hpp"
#include "hydrolink/io/big_endian.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <vector>

namespace hydrolink::io {
namespace {

void put_text(std::vector<char> &buf, const std::string &s) {
  buf.insert(buf.end(), s.begin(), s.end());
}

}  // namespace

void write_fluid_vtk(const std::filesystem::path &path, const sph::FluidParticles &p, double time,
                     double particle_radius) {
  const std::size_t n = p.size();
  const std::vector<std::uint32_t> by_id = p.id_order();

  std::vector<char> buf;
  buf.reserve(n * 48 + 1024);
  put_text(buf, fmt::format("# vtk DataFile Version 3.0\n"
                            "hydrolink fluid, time {:.9g} s, particle radius {} m\nBINARY\n"
                            "DATASET POLYDATA\nPOINTS {} float\n",
                            time, particle_radius, n));
  for (std::uint32_t i : by_id)
    for (int k = 0; k < 3; ++k) put_big_endian(buf, p.x[i][k]);
  put_text(buf, fmt::format("\nVERTICES {} {}\n", n, 2 * n));
  for (std::uint32_t k = 0; k < n; ++k) {
    put_big_endian(buf, std::int32_t{1});
    put_big_endian(buf, static_cast<std::int32_t>(k));
  }
  put_text(buf, fmt::format("\nPOINT_DATA {}\nVECTORS velocity float\n", n));
  for (std::uint32_t i : by_id)
    for (int k = 0; k < 3; ++k) put_big_endian(buf, p.v[i][k]);
  auto scalars = [&](const char *name, const char *type, auto &&value) {
    put_text(buf, fmt::format("\nSCALARS {} {} 1\nLOOKUP_TABLE default\n", name, type));
    for (std::uint32_t i : by_id) put_big_endian(buf, value(i));
  };
  scalars("density", "float", [&](std::uint32_t i) { return p.density[i]; });
  scalars("pressure", "float", [&](std::uint32_t i) { return p.pressure[i]; });
  scalars("id", "int", [&](std::uint32_t i) { return p.id[i]; });
  // The index of the particle's <fluid> in the world file.
  scalars("phase", "int", [&](std::uint32_t i) { return static_cast<std::int32_t>(p.phase[i]); });
  put_text(buf, "\n");
  write_atomically(path, [&](std::ostream &out) {
    out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
  });
}

}  // namespace hydrolink::io
