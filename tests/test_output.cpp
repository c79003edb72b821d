// The files `hydrolink run` writes: legacy binary VTK frames parsed back byte by byte,
// frames.csv and summary.json.
#include "validation_support.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

namespace hydrolink {
namespace {

namespace fs = std::filesystem;

// A minimal reader of the legacy VTK layout write_fluid_vtk() promises (VTK file format
// documentation, "Simple Legacy Formats"): text keywords, big-endian binary arrays.
struct VtkFrame {
  std::string title;
  std::vector<float> points;
  std::map<std::string, std::vector<float>> floats;  // velocity, density, pressure
  std::vector<std::int32_t> ids;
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

VtkFrame read_vtk(const fs::path &path) {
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
      f.ids = read_big_endian<std::int32_t>(in, n);
    else
      f.floats[name] = read_big_endian<float>(in, components * n);
  }
  return f;
}

TEST(Output, FramesIndexAndSummaryMatchTheSimulation) {
  const fs::path out = fs::temp_directory_path() / ("hydrolink_output_" + std::to_string(getpid()));
  fs::remove_all(out);
  const scene::WorldConfig config = testing::test_world("tiny_tank.sdf");
  auto world = driver::build_world(config);
  const std::size_t n = world->fluid.particles().size();
  std::vector<sph::Vec3f> initial(n);
  for (std::size_t i = 0; i < n; ++i)
    initial[world->fluid.particles().id[i]] = world->fluid.particles().x[i];

  driver::RunOptions options;
  options.end_time = 0.02;  // rate 100: frames at 0, 0.01, 0.02
  options.out = out;
  const driver::RunTotals totals = driver::run(*world, options);

  std::ifstream csv(out / "frames.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "frame,time,file,bodies_file");
  std::vector<std::pair<double, std::string>> frames;
  while (std::getline(csv, line)) {
    std::istringstream row(line);
    std::string frame, time, file, bodies;
    std::getline(row, frame, ',');
    std::getline(row, time, ',');
    std::getline(row, file, ',');
    std::getline(row, bodies);
    EXPECT_EQ(bodies, fmt::format("bodies/bodies_{:06d}.vtk", frames.size()));
    EXPECT_TRUE(fs::exists(out / bodies)) << bodies;
    EXPECT_EQ(std::stoi(frame), static_cast<int>(frames.size()));
    frames.emplace_back(std::stod(time), file);
  }
  ASSERT_EQ(frames.size(), 3u);
  for (std::size_t k = 0; k < frames.size(); ++k) EXPECT_NEAR(frames[k].first, 0.01 * k, 1e-9);

  const VtkFrame first = read_vtk(out / frames.front().second);
  ASSERT_EQ(first.points.size(), 3 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) EXPECT_EQ(first.points[3 * i + a], initial[i][a]);

  const VtkFrame last = read_vtk(out / frames.back().second);
  const sph::FluidParticles &p = world->fluid.particles();
  ASSERT_EQ(last.ids.size(), n);
  ASSERT_EQ(last.floats.at("velocity").size(), 3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t id = p.id[i];
    EXPECT_EQ(last.ids[id], id);  // written in id order
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(last.points[3 * id + a], p.x[i][a]);
      EXPECT_EQ(last.floats.at("velocity")[3 * id + a], p.v[i][a]);
    }
    EXPECT_EQ(last.floats.at("density")[id], p.density[i]);
    EXPECT_EQ(last.floats.at("pressure")[id], p.pressure[i]);
  }

  std::ifstream summary_file(out / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(summary_file);
  EXPECT_EQ(summary.at("fluid_particles"), n);
  EXPECT_EQ(summary.at("boundary_particles"), world->boundary.size());
  EXPECT_EQ(summary.at("steps"), totals.steps);
  EXPECT_EQ(summary.at("frames"), 3);
  EXPECT_EQ(summary.at("solver"), "dfsph");
  EXPECT_NEAR(summary.at("sim_time_s").get<double>(), 0.02, 1e-9);
  for (const char *key : {"wall_time_s", "real_time_factor", "mean_density_error_percent",
                          "max_density_error_percent", "mean_pressure_iterations"})
    EXPECT_TRUE(summary.contains(key)) << key;
  EXPECT_FALSE(summary.at("diverged").get<bool>());
  fs::remove_all(out);
}

}  // namespace
}  // namespace hydrolink
