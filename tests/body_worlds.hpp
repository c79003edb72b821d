// Worlds for the coupling tests: a closed box tank of water with moving models in it, written
// to a temporary SDF file.
#pragma once

#include "validation_support.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

namespace hydrolink::testing {

struct TankSpec {
  double side = 0.2;    // inner x and y extent, m; the tank spans [0, side]^2
  double height = 0.2;  // of the walls above the floor at z = 0
  double depth = 0.08;  // of the water block
  double radius = 0.005;
  double rigid_step = 0.001;
  // The <fluid> elements; empty: one block of water of `depth` over the floor.
  std::string fluids;
};

// A model of one link named `link` with a single collision shape and the mass and inertia of
// a solid of that shape at `density`.
inline std::string solid_model(const std::string &name, const std::string &pose,
                               const std::string &geometry, double mass,
                               const Eigen::Vector3d &inertia, const std::string &extra = "") {
  return fmt::format(
      "    <model name=\"{0}\"><pose>{1}</pose>\n"
      "      <link name=\"link\">\n"
      "        <inertial><mass>{2}</mass><inertia><ixx>{3}</ixx><iyy>{4}</iyy><izz>{5}</izz>"
      "</inertia></inertial>\n"
      "        <collision name=\"shape\"><geometry>{6}</geometry></collision>\n"
      "      </link>\n{7}"
      "    </model>\n",
      name, pose, mass, inertia.x(), inertia.y(), inertia.z(), geometry, extra);
}

inline std::string box_model(const std::string &name, const std::string &pose,
                             const Eigen::Vector3d &size, double density,
                             const std::string &extra = "") {
  const double m = density * size.prod();
  const Eigen::Vector3d s2 = size.cwiseProduct(size);
  const Eigen::Vector3d inertia =
      m / 12.0 * Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y());
  return solid_model(name, pose,
                     fmt::format("<box><size>{} {} {}</size></box>", size.x(), size.y(), size.z()),
                     m, inertia, extra);
}

inline std::string sphere_model(const std::string &name, const std::string &pose, double r,
                                double density, const std::string &extra = "") {
  const double m = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  return solid_model(name, pose, fmt::format("<sphere><radius>{}</radius></sphere>", r), m,
                     Eigen::Vector3d::Constant(0.4 * m * r * r), extra);
}

// A <collision> box of full size (sx, sy, sz), centred at (x, y, z), unrotated.
inline std::string box_collision(const char *name, double x, double y, double z, double sx,
                                 double sy, double sz) {
  return fmt::format(
      "        <collision name=\"{}\"><pose>{:.6g} {:.6g} {:.6g} 0 0 0</pose><geometry><box>"
      "<size>{:.6g} {:.6g} {:.6g}</size></box></geometry></collision>\n",
      name, x, y, z, sx, sy, sz);
}

// An open box tank over [0, lx] x [0, ly]: a floor and four walls `h` high, all `w` thick.
inline std::string open_tank_walls(double lx, double ly, double h, double w) {
  return box_collision("floor", lx / 2, ly / 2, -w / 2, lx + 2 * w, ly + 2 * w, w) +
         box_collision("x_min", -w / 2, ly / 2, h / 2, w, ly + 2 * w, h) +
         box_collision("x_max", lx + w / 2, ly / 2, h / 2, w, ly + 2 * w, h) +
         box_collision("y_min", lx / 2, -w / 2, h / 2, lx, w, h) +
         box_collision("y_max", lx / 2, ly + w / 2, h / 2, lx, w, h);
}

inline std::string tank_world(const TankSpec &t, const std::string &models) {
  const double s = t.side, h = t.height, w = 0.05;
  const auto wall = box_collision;
  return fmt::format(
      "<?xml version=\"1.0\"?>\n<sdf version=\"1.9\">\n  <world name=\"tank\">\n"
      "    <gravity>0 0 -9.81</gravity>\n"
      "    <physics type=\"dart\"><max_step_size>{0}</max_step_size></physics>\n"
      "    <model name=\"tank\"><static>true</static><link name=\"walls\">\n{1}{2}{3}{4}{5}"
      "    </link></model>\n{6}"
      "    <plugin filename=\"hydrolink\" name=\"hydrolink::Fluid\">\n"
      "      <particle_radius>{7}</particle_radius>\n"
      "      {8}\n"
      "    </plugin>\n  </world>\n</sdf>\n",
      t.rigid_step, wall("floor", s / 2, s / 2, -w / 2, s + 2 * w, s + 2 * w, w),
      wall("back", -w / 2, s / 2, h / 2, w, s + 2 * w, h),
      wall("front", s + w / 2, s / 2, h / 2, w, s + 2 * w, h),
      wall("left", s / 2, -w / 2, h / 2, s + 2 * w, w, h),
      wall("right", s / 2, s + w / 2, h / 2, s + 2 * w, w, h), models, t.radius,
      !t.fluids.empty() ? t.fluids
                        : fmt::format("<fluid name=\"water\"><block><min>0 0 0</min>"
                                      "<max>{0} {0} {1}</max></block></fluid>",
                                      s, t.depth));
}

// Writes `text` as NAME in a fresh temporary directory and loads it.
inline scene::WorldConfig load_text_world(const std::string &text, const std::string &name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   fmt::format("hydrolink_{}_{}", name, static_cast<long>(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / (name + ".sdf");
  std::ofstream(path) << text;
  return scene::load_world(path.string());
}

// A floating two-link chain with one revolute joint (effort limit 0.05 N m), a fixed joint
// and whatever `plugin` puts inside the model.
inline std::string chain_world(const std::string &plugin) {
  const std::string links =
      box_model("chain", "0.1 0.1 0.1 0 0 0", Eigen::Vector3d(0.04, 0.02, 0.02), 600.0);
  // box_model writes one link; add a second one, its joints and the plugin before </model>.
  const std::string extra =
      "      <link name=\"tail\"><pose>-0.05 0 0 0 0 0</pose>\n"
      "        <inertial><mass>0.01</mass><inertia><ixx>1e-6</ixx><iyy>1e-6</iyy><izz>1e-6</izz>"
      "</inertia></inertial>\n"
      "        <collision name=\"shape\"><geometry><box><size>0.04 0.02 0.02</size></box>"
      "</geometry></collision>\n"
      "      </link>\n"
      "      <link name=\"fin\"><pose>-0.08 0 0 0 0 0</pose>\n"
      "        <inertial><mass>0.01</mass><inertia><ixx>1e-6</ixx><iyy>1e-6</iyy><izz>1e-6</izz>"
      "</inertia></inertial>\n"
      "      </link>\n"
      "      <joint name=\"yaw\" type=\"revolute\"><parent>link</parent><child>tail</child>\n"
      "        <axis><xyz>0 0 1</xyz><limit><lower>-0.5</lower><upper>0.6</upper>"
      "<effort>0.05</effort></limit></axis>\n"
      "      </joint>\n"
      "      <joint name=\"weld\" "
      "type=\"fixed\"><parent>tail</parent><child>fin</child></joint>\n" +
      plugin;
  std::string model = links;
  model.insert(model.rfind("    </model>"), extra);
  return tank_world({}, model);
}

inline double fluid_volume(const driver::World &world) {
  const auto &p = world.fluid.particles();
  double v = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) v += p.mass[i] / p.rest_density[i];
  return v;
}

inline rigid::LinkState link_state(const driver::World &world, std::size_t link) {
  std::vector<rigid::LinkState> states;
  world.rigid->read_links(states);
  return states.at(link);
}

}  // namespace hydrolink::testing
