// A minimal reader of the legacy VTK layout write_fluid_vtk() promises (VTK file format
// documentation, "Simple Legacy Formats"): text keywords, big-endian binary arrays. Shared by the
// tests that compare other outputs with the VTK frames.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace hydrolink::testing {

struct VtkFrame {
  std::string title;
  std::vector<float> points;
  std::map<std::string, std::vector<float>> floats;  // velocity, density, pressure
  std::vector<std::int32_t> ids;
  std::map<std::string, std::vector<std::int32_t>> ints;  // id, phase
};

template <class T>
std::vector<T> read_big_endian(std::istream &in, std::size_t count) {
  std::vector<T> out(count);
  for (T &v : out) {
    std::uint32_t u;
    in.read(reinterpret_cast<char *>(&u), 4);
    if constexpr (std::endian::native == std::endian::little) u = __builtin_bswap32(u);
    std::memcpy(&v, &u, 4);
  }
  return out;
}

inline VtkFrame read_vtk(const std::filesystem::path &path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in) << path;
  VtkFrame f;
  std::string line, word;
  std::getline(in, line);
  EXPECT_EQ(line, "# vtk DataFile Version 3.0");
  std::getline(in, f.title);
  std::getline(in, line);
  EXPECT_EQ(line, "BINARY");
  std::getline(in, line);
  EXPECT_EQ(line, "DATASET POLYDATA");
  std::size_t n = 0, cells = 0, size = 0;
  in >> word >> n >> line;
  EXPECT_EQ(word, "POINTS");
  EXPECT_EQ(line, "float");
  in.get();
  f.points = read_big_endian<float>(in, 3 * n);
  in >> word >> cells >> size;
  EXPECT_EQ(word, "VERTICES");
  EXPECT_EQ(cells, n);
  in.get();
  const auto vertices = read_big_endian<std::int32_t>(in, size);
  for (std::size_t k = 0; k < n; ++k) {
    EXPECT_EQ(vertices[2 * k], 1);
    EXPECT_EQ(vertices[2 * k + 1], static_cast<std::int32_t>(k));
  }
  in >> word >> size;
  EXPECT_EQ(word, "POINT_DATA");
  EXPECT_EQ(size, n);
  std::string name, type;
  while (in >> word >> name >> type) {
    int components = 3;
    if (word == "SCALARS") {
      in >> components >> line >> line;  // "1", "LOOKUP_TABLE default"
      EXPECT_EQ(components, 1);
    } else {
      EXPECT_EQ(word, "VECTORS");
    }
    in.get();
    if (type == "int")
      f.ints[name] = read_big_endian<std::int32_t>(in, n);
    else
      f.floats[name] = read_big_endian<float>(in, components * n);
  }
  f.ids = f.ints["id"];
  return f;
}

}  // namespace hydrolink::testing
