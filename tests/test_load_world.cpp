// load_world(): values, defaults and poses of valid worlds, and located errors for bad ones.
#include "hydrolink/driver/build.hpp"
#include "hydrolink/input_error.hpp"
#include "hydrolink/scene/load_world.hpp"
#include "hydrolink/scene/sdf_element.hpp"
#include "hydrolink/sph/forces/xsph.hpp"
#include "hydrolink/sph/solvers/dfsph.hpp"
#include "hydrolink/sph/solvers/wcsph.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace hydrolink::scene {
namespace {

namespace fs = std::filesystem;

// 1-based line of the first occurrence of `needle`; the tests locate errors with it.
int line_of(const std::string &text, const std::string &needle) {
  const auto pos = text.find(needle);
  EXPECT_NE(pos, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n'));
}

const std::string kRadius = "      <particle_radius>0.01</particle_radius>\n";
const std::string kFluid =
    "      <fluid name=\"water\">\n"
    "        <block><min>0 0 0</min><max>0.1 0.2 0.3</max></block>\n"
    "      </fluid>\n";

// A world whose plugin holds `plugin_body`, followed by `extra` (models) inside <world>.
std::string world(const std::string &plugin_body, const std::string &extra = "",
                  const std::string &before_plugin = "") {
  return "<?xml version=\"1.0\"?>\n"
         "<sdf version=\"1.9\">\n"
         "  <world name=\"test\">\n" +
         before_plugin + "    <plugin filename=\"libwhatever.so\" name=\"hydrolink::Fluid\">\n" +
         plugin_body + "    </plugin>\n" + extra +
         "  </world>\n"
         "</sdf>\n";
}

std::string static_model(const std::string &name, const std::string &body,
                         const std::string &pose = "0 0 0 0 0 0") {
  return "    <model name=\"" + name + "\">\n      <static>true</static>\n      <pose>" + pose +
         "</pose>\n" + body + "    </model>\n";
}

std::string collision(const std::string &name, const std::string &geometry,
                      const std::string &pose = "0 0 0 0 0 0") {
  return "        <collision name=\"" + name + "\"><pose>" + pose + "</pose><geometry>" + geometry +
         "</geometry></collision>\n";
}

class LoadWorld : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "hydrolink_load_world_XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string &text, const std::string &name = "w.sdf") {
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path.string();
  }

  // Loads `text`, expecting an InputError; returns its message.
  std::string error_of(const std::string &text) {
    path_ = write(text);
    try {
      load_world(path_);
    } catch (const InputError &e) {
      return e.what();
    }
    ADD_FAILURE() << "no InputError for:\n" << text;
    return {};
  }

  // Expects the error of `text` to start with "PATH:LINE: <element>: " where LINE is that of
  // `line_needle`, and to contain `detail`.
  void expect_error(const std::string &text, const std::string &element,
                    const std::string &line_needle, const std::string &detail = "") {
    const std::string message = error_of(text);
    const std::string prefix =
        path_ + ":" + std::to_string(line_of(text, line_needle)) + ": <" + element + ">: ";
    EXPECT_EQ(message.substr(0, prefix.size()), prefix) << message;
    EXPECT_NE(message.find(detail), std::string::npos) << message;
  }

  fs::path dir_;
  std::string path_;
};

TEST_F(LoadWorld, ReadsEveryPluginValue) {
  const std::string text = world(
      "      <particle_radius>0.0125</particle_radius>\n"
      "      <solver>wcsph</solver>\n"
      "      <kernel>wendland</kernel>\n"
      "      <cfl>0.25</cfl>\n"
      "      <max_time_step>0.002</max_time_step>\n"
      "      <min_time_step>1e-6</min_time_step>\n"
      "      <max_density_error>0.05</max_density_error>\n"
      "      <max_divergence_error>0.2</max_divergence_error>\n"
      "      <max_iterations>50</max_iterations>\n"
      "      <xsph>0</xsph>\n"
      "      <speed_of_sound>30</speed_of_sound>\n"
      "      <tait_exponent>1</tait_exponent>\n"
      "      <end_time>2.5</end_time>\n"
      "      <fluid name=\"water\">\n"
      "        <density>998</density>\n"
      "        <viscosity>0</viscosity>\n"
      "        <boundary_viscosity>0.02</boundary_viscosity>\n"
      "        <block><min>0 0 0</min><max>0.1 0.2 0.3</max></block>\n"
      "        <block><min>-1 -1 -1</min><max>-0.5 -0.5 -0.5</max></block>\n"
      "      </fluid>\n"
      "      <fluid name=\"oil\">\n"
      "        <density>900</density>\n"
      "        <block><min>1 1 1</min><max>2 2 2</max></block>\n"
      "      </fluid>\n"
      "      <output><rate>60</rate><format> bgeo  vtk </format></output>\n"
      "      <transport><rate>10</rate></transport>\n",
      "", "    <gravity>0 1 -3.7</gravity>\n");
  const std::string path = write(text);
  const WorldConfig c = load_world(path);
  EXPECT_EQ(c.file, path);
  EXPECT_EQ(c.name, "test");
  EXPECT_EQ(c.gravity, Vec3(0, 1, -3.7));
  const ParameterValues &v = c.parameters;
  EXPECT_DOUBLE_EQ(c.particle_radius(), 0.0125);
  EXPECT_EQ(v.choice(sph::kSolver), "wcsph");
  EXPECT_EQ(v.choice(sph::kKernel), "wendland");
  EXPECT_DOUBLE_EQ(v.number(sph::kCfl), 0.25);
  EXPECT_DOUBLE_EQ(v.number(sph::kMaxTimeStep), 0.002);
  EXPECT_DOUBLE_EQ(v.number(sph::kMinTimeStep), 1e-6);
  EXPECT_DOUBLE_EQ(v.number(sph::kMaxDensityError), 0.05);
  EXPECT_DOUBLE_EQ(v.number(sph::Dfsph::kMaxDivergenceError), 0.2);
  EXPECT_EQ(v.number(sph::kMaxIterations), 50);
  EXPECT_DOUBLE_EQ(v.number(sph::Xsph::kCoefficient), 0.0);
  EXPECT_DOUBLE_EQ(v.number(sph::Wcsph::kSpeedOfSound), 30.0);
  EXPECT_DOUBLE_EQ(v.number(sph::Wcsph::kTaitExponent), 1.0);
  EXPECT_DOUBLE_EQ(c.end_time, 2.5);
  EXPECT_DOUBLE_EQ(c.output.rate, 60.0);
  EXPECT_TRUE(c.output.vtk);
  EXPECT_TRUE(c.output.bgeo);
  EXPECT_DOUBLE_EQ(c.transport.rate, 10.0);
  ASSERT_EQ(c.fluids.size(), 2u);
  EXPECT_EQ(c.fluids[0].name, "water");
  EXPECT_DOUBLE_EQ(c.fluids[0].density(), 998.0);
  EXPECT_DOUBLE_EQ(c.fluids[0].viscosity(), 0.0);
  EXPECT_DOUBLE_EQ(c.fluids[0].boundary_viscosity(), 0.02);
  ASSERT_EQ(c.fluids[0].blocks.size(), 2u);
  EXPECT_EQ(c.fluids[0].blocks[0].min, Vec3(0, 0, 0));
  EXPECT_EQ(c.fluids[0].blocks[0].max, Vec3(0.1, 0.2, 0.3));
  EXPECT_EQ(c.fluids[0].blocks[1].min, Vec3(-1, -1, -1));
  EXPECT_EQ(c.fluids[0].blocks[0].location,
            path + ":" + std::to_string(line_of(text, "<block><min>0 0 0")));
  EXPECT_EQ(c.fluids[1].name, "oil");
  EXPECT_DOUBLE_EQ(c.fluids[1].density(), 900.0);
  EXPECT_DOUBLE_EQ(c.fluids[1].viscosity(), 1e-6);
  EXPECT_DOUBLE_EQ(c.fluids[1].boundary_viscosity(), 1e-6);  // the fluid's own
  EXPECT_TRUE(c.static_collisions.empty());
  // The parameters of the implicit solvers, given for WCSPH.
  ASSERT_EQ(c.warnings.size(), 3u);
  for (const char *name : {"max_density_error", "max_divergence_error", "max_iterations"})
    EXPECT_TRUE(std::any_of(c.warnings.begin(), c.warnings.end(), [&](const std::string &w) {
      return w.find(path + ":" + std::to_string(line_of(text, std::string("<") + name + ">")) +
                    ": <" + name + ">: not a parameter of solver wcsph; ignored") !=
             std::string::npos;
    })) << name;
}

// Surface tension raises a viscosity below its stability floor 0.3 sqrt(sigma r / rho) (here
// 0.3 sqrt(0.0728 * 0.01 / 1000) = 2.56e-4 m^2/s), naming the element; a higher one is kept, and
// the wall's viscosity follows the fluid's unless given.
TEST_F(LoadWorld, SurfaceTensionRaisesALowViscosityToItsFloor) {
  const std::string text = world(kRadius +
                                 "      <fluid name=\"water\"><surface_tension>0.0728"
                                 "</surface_tension>\n"
                                 "        <block><min>0 0 0</min><max>0.1 0.2 0.3</max></block>\n"
                                 "      </fluid>\n"
                                 "      <fluid name=\"oil\"><surface_tension>0.0728"
                                 "</surface_tension><viscosity>1e-3</viscosity>\n"
                                 "        <block><min>1 0 0</min><max>1.1 0.2 0.3</max></block>\n"
                                 "      </fluid>\n");
  const std::string path = write(text);
  const WorldConfig c = load_world(path);
  const double floor = 0.3 * std::sqrt(0.0728 * 0.01 / 1000.0);
  EXPECT_DOUBLE_EQ(c.fluids[0].viscosity(), floor);
  EXPECT_DOUBLE_EQ(c.fluids[0].boundary_viscosity(), floor);
  EXPECT_DOUBLE_EQ(c.fluids[1].viscosity(), 1e-3);
  ASSERT_EQ(c.warnings.size(), 1u);
  EXPECT_NE(c.warnings[0].find(path + ":" + std::to_string(line_of(text, "<surface_tension>")) +
                               ": <surface_tension>: <viscosity> 1e-06 m^2/s raised to 0.000256"),
            std::string::npos)
      << c.warnings[0];
}

TEST_F(LoadWorld, AppliesDefaults) {
  const WorldConfig c = load_world(write(world(kRadius + kFluid)));
  const ParameterValues &v = c.parameters;
  EXPECT_EQ(c.gravity, Vec3(0, 0, -9.8));  // SDF's default
  EXPECT_EQ(v.choice(sph::kSolver), "dfsph");
  EXPECT_EQ(v.choice(sph::kKernel), "cubic");
  EXPECT_DOUBLE_EQ(v.number(sph::kCfl), 0.4);
  EXPECT_DOUBLE_EQ(v.number(sph::kMaxTimeStep), 0.005);
  EXPECT_DOUBLE_EQ(v.number(sph::kMinTimeStep), 1e-5);
  EXPECT_DOUBLE_EQ(v.number(sph::kMaxDensityError), 0.01);
  EXPECT_DOUBLE_EQ(v.number(sph::Dfsph::kMaxDivergenceError), 0.1);
  EXPECT_EQ(v.number(sph::kMaxIterations), 100);
  EXPECT_DOUBLE_EQ(v.number(sph::Xsph::kCoefficient), 0.05);
  EXPECT_DOUBLE_EQ(v.number(sph::Wcsph::kSpeedOfSound), 0.0);
  EXPECT_DOUBLE_EQ(v.number(sph::Wcsph::kTaitExponent), 7.0);
  EXPECT_FALSE(v.given(sph::kCfl));
  EXPECT_DOUBLE_EQ(c.end_time, 1.0);
  EXPECT_DOUBLE_EQ(c.output.rate, 25.0);
  EXPECT_TRUE(c.output.vtk);
  EXPECT_FALSE(c.output.bgeo);
  EXPECT_DOUBLE_EQ(c.transport.rate, 0.0);
  ASSERT_EQ(c.fluids.size(), 1u);
  EXPECT_DOUBLE_EQ(c.fluids[0].density(), 1000.0);
  EXPECT_DOUBLE_EQ(c.fluids[0].viscosity(), 1e-6);
  EXPECT_DOUBLE_EQ(c.fluids[0].boundary_viscosity(), 1e-6);
}

TEST_F(LoadWorld, ToleratesWhitespaceCommentsAndPlusSigns) {
  const WorldConfig c =
      load_world(write(world("      <!-- <cfl>7</cfl> is commented out -->\n"
                             "      <particle_radius>\n  +0.01 \n</particle_radius>\n"
                             "      <solver> wcsph </solver>\n" +
                             kFluid)));
  EXPECT_DOUBLE_EQ(c.particle_radius(), 0.01);
  EXPECT_EQ(c.parameters.choice(sph::kSolver), "wcsph");
  EXPECT_DOUBLE_EQ(c.parameters.number(sph::kCfl), 0.4);
}

TEST_F(LoadWorld, ComposesModelLinkAndCollisionPoses) {
  const std::string text = world(
      kRadius + kFluid,
      static_model("tank",
                   "      <link name=\"base\">\n"
                   "        <pose>0 1 0 0 0 1.5707963267948966</pose>\n" +
                       collision("floor", "<box><size>1 2 3</size></box>", "0.5 0 0.25 0.3 0 0") +
                       "      </link>\n",
                   "1 2 3 0 0 1.5707963267948966"));
  const WorldConfig c = load_world(write(text));
  ASSERT_EQ(c.static_collisions.size(), 1u);
  const Collision &col = c.static_collisions[0];
  EXPECT_EQ(col.model, "tank");
  EXPECT_EQ(col.link, "base");
  EXPECT_EQ(col.name, "floor");
  const auto yaw = [](double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()); };
  Pose model = Pose::Identity(), link = Pose::Identity(), coll = Pose::Identity();
  model.translate(Vec3(1, 2, 3)).rotate(yaw(M_PI / 2));
  link.translate(Vec3(0, 1, 0)).rotate(yaw(M_PI / 2));
  coll.translate(Vec3(0.5, 0, 0.25)).rotate(Eigen::AngleAxisd(0.3, Vec3::UnitX()));
  const Pose expected = model * link * coll;
  // Rotation and translation apart: a 4x4 isApprox trips a GCC 12 AVX-512 false warning.
  EXPECT_TRUE(col.pose.linear().isApprox(expected.linear(), 1e-12)) << col.pose.linear();
  EXPECT_TRUE(col.pose.translation().isApprox(expected.translation(), 1e-12))
      << col.pose.translation().transpose();
  // Hand-checked: link origin at (1,2,3) + Rz(90)(0,1,0) = (0,2,3); the collision offset is
  // turned 180 degrees: (0,2,3) + (-0.5,0,0.25).
  EXPECT_TRUE(col.pose.translation().isApprox(Vec3(-0.5, 2, 3.25), 1e-12))
      << col.pose.translation().transpose();
}

TEST_F(LoadWorld, ReadsEveryShapeType) {
  const std::string text = world(
      kRadius + kFluid,
      static_model(
          "shapes",
          "      <link name=\"l\">\n" + collision("box", "<box><size>1 2 3</size></box>") +
              collision("sphere", "<sphere><radius>0.5</radius></sphere>") +
              collision("cylinder",
                        "<cylinder><radius>0.2</radius><length>1.5</length></cylinder>") +
              collision("capsule", "<capsule><radius>0.1</radius><length>0.4</length></capsule>") +
              collision("ellipsoid", "<ellipsoid><radii>1 2 3</radii></ellipsoid>") +
              collision("plane", "<plane><normal>0 3 4</normal><size>0.1 0.1</size></plane>") +
              "      </link>\n"));
  const std::string path = write(text);
  const WorldConfig c = load_world(path);
  ASSERT_EQ(c.static_collisions.size(), 6u);
  const auto &s = c.static_collisions;
  EXPECT_EQ(std::get<Box>(s[0].shape).size, Vec3(1, 2, 3));
  EXPECT_DOUBLE_EQ(std::get<Sphere>(s[1].shape).radius, 0.5);
  EXPECT_DOUBLE_EQ(std::get<Cylinder>(s[2].shape).radius, 0.2);
  EXPECT_DOUBLE_EQ(std::get<Cylinder>(s[2].shape).length, 1.5);
  EXPECT_DOUBLE_EQ(std::get<Capsule>(s[3].shape).radius, 0.1);
  EXPECT_DOUBLE_EQ(std::get<Capsule>(s[3].shape).length, 0.4);
  EXPECT_EQ(std::get<Ellipsoid>(s[4].shape).radii, Vec3(1, 2, 3));
  EXPECT_TRUE(std::get<Plane>(s[5].shape).normal.isApprox(Vec3(0, 0.6, 0.8), 1e-12));
  EXPECT_EQ(s[5].name, "plane");
  EXPECT_EQ(s[0].location, path + ":" + std::to_string(line_of(text, "<collision name=\"box\"")));
}

TEST_F(LoadWorld, NestedModelsComposeAndInheritStatic) {
  const std::string text = world(
      kRadius + kFluid,
      static_model("outer",
                   "      <link name=\"anchor\"/>\n"
                   "      <model name=\"inner\">\n"
                   "        <pose>0 2 0 0 0 0</pose>\n"
                   "        <link name=\"l\">\n"
                   "          <pose>0 0 3 0 0 0</pose>\n" +
                       collision("c", "<sphere><radius>1</radius></sphere>", "0.5 0 0 0 0 0") +
                       "        </link>\n"
                       "      </model>\n",
                   "1 0 0 0 0 0"));
  const WorldConfig c = load_world(write(text));
  ASSERT_EQ(c.static_collisions.size(), 1u);
  EXPECT_EQ(c.static_collisions[0].model, "outer::inner");
  EXPECT_TRUE(c.static_collisions[0].pose.translation().isApprox(Vec3(1.5, 2, 3)));
  EXPECT_TRUE(c.warnings.empty());
}

TEST_F(LoadWorld, ReadsTheLinksAndJointsOfMovingModels) {
  const std::string text = world(kRadius + kFluid,
                                 "    <model name=\"arm\">\n"
                                 "      <pose>1 0 0 0 0 0</pose>\n"
                                 "      <link name=\"base\">\n"
                                 "        <pose>0 0 2 0 0 0</pose>\n"
                                 "        <inertial><pose>0 0 0.1 0 0 1.5707963267948966</pose>\n"
                                 "          <mass>3</mass><inertia><ixx>1</ixx><iyy>2</iyy><izz>3</izz>"
                                 "</inertia>\n"
                                 "        </inertial>\n" +
                                     collision("hull", "<box><size>1 1 1</size></box>") +
                                     "      </link>\n"
                                     "      <link name=\"tip\"><pose>0 1 2 0 0 1.5707963267948966</pose>"
                                     "</link>\n"
                                     "      <joint name=\"hinge\" type=\"revolute\">\n"
                                     "        <pose>0.5 0 0 0 0 0</pose>\n"
                                     "        <parent>base</parent><child>tip</child>\n"
                                     "        <axis><xyz expressed_in=\"__model__\">1 0 0</xyz>\n"
                                     "          <dynamics><damping>0.3</damping><friction>0.1</friction>"
                                     "</dynamics></axis>\n"
                                     "      </joint>\n"
                                     "    </model>\n");
  const WorldConfig c = load_world(write(text));
  EXPECT_TRUE(c.static_collisions.empty());
  ASSERT_EQ(c.links.size(), 2u);
  const Link &base = c.links[0];
  EXPECT_EQ(base.model, "arm");
  EXPECT_EQ(base.name, "base");
  EXPECT_DOUBLE_EQ(base.mass, 3.0);
  EXPECT_TRUE(base.center_of_mass.isApprox(Vec3(0, 0, 0.1)));
  EXPECT_TRUE(base.pose.translation().isApprox(Vec3(1, 0, 2)));
  ASSERT_EQ(base.collisions.size(), 1u);
  EXPECT_TRUE(base.collisions[0].pose.translation().isApprox(Vec3::Zero()));  // link frame
  EXPECT_DOUBLE_EQ(c.links[1].mass, 1.0);                                     // sdformat's default
  ASSERT_EQ(c.joints.size(), 1u);
  EXPECT_EQ(c.joints[0].name, "hinge");
  EXPECT_EQ(c.joints[0].type, "revolute");
  EXPECT_EQ(c.joints[0].parent, "base");
  EXPECT_EQ(c.joints[0].child, "tip");
  // The inertia tensor turned out of its inertial frame (90 degrees about z) into the link's.
  EXPECT_TRUE(base.inertia.isApprox(Vec3(2, 1, 3).asDiagonal().toDenseMatrix(), 1e-12))
      << base.inertia;
  // The model's x axis in the tip's frame (turned 90 degrees about z): -y.
  ASSERT_EQ(c.joints[0].axes.size(), 1u);
  const JointAxis &axis = c.joints[0].axes[0];
  EXPECT_TRUE(axis.xyz.isApprox(Vec3(0, -1, 0), 1e-12)) << axis.xyz.transpose();
  EXPECT_DOUBLE_EQ(axis.damping, 0.3);
  EXPECT_DOUBLE_EQ(axis.friction, 0.1);
  EXPECT_TRUE(c.joints[0].pose_in_child.translation().isApprox(Vec3(0.5, 0, 0)));
}

TEST_F(LoadWorld, MovingLinkWithZeroMass) {
  const std::string text = world(kRadius + kFluid,
                                 "    <model name=\"boat\">\n"
                                 "      <link name=\"hull\">\n"
                                 "        <inertial><mass>0</mass></inertial>\n" +
                                     collision("hull", "<box><size>1 1 1</size></box>") +
                                     "      </link>\n"
                                     "    </model>\n");
  expect_error(text, "mass", "<mass>", "needs a positive mass");
}

TEST_F(LoadWorld, PlaneOnAMovingLink) {
  const std::string text = world(kRadius + kFluid,
                                 "    <model name=\"boat\">\n"
                                 "      <link name=\"hull\">\n" +
                                     collision("deck", "<plane><normal>0 0 1</normal></plane>") +
                                     "      </link>\n"
                                     "    </model>\n");
  expect_error(text, "plane", "<plane>", "cannot belong to a moving model");
}

TEST_F(LoadWorld, MakesRelativePathsAbsolute) {
  // "world.sdf" would load sdformat's own spec file if passed through unchanged.
  write(world(kRadius + kFluid), "world.sdf");
  const fs::path previous = fs::current_path();
  fs::current_path(dir_);
  WorldConfig c;
  EXPECT_NO_THROW(c = load_world("world.sdf"));
  fs::current_path(previous);
  EXPECT_EQ(c.name, "test");
  EXPECT_EQ(c.file, (dir_ / "world.sdf").string());
}

TEST_F(LoadWorld, MissingFile) {
  const std::string path = (dir_ / "nope.sdf").string();
  try {
    load_world(path);
    FAIL();
  } catch (const InputError &e) {
    EXPECT_EQ(std::string(e.what()), path + ": no such file");
  }
}

// One test per bad input of the contract, checking element and line.

TEST_F(LoadWorld, MalformedXml) {
  const std::string text = world("      <particle_radius>0.01</particle_radius\n" + kFluid);
  // The line is tinyxml2's, as sdformat prints it.
  expect_error(text, "sdf", "<particle_radius>", "XML_ERROR_PARSING_ELEMENT");
}

TEST_F(LoadWorld, MissingParticleRadius) {
  expect_error(world(kFluid), "particle_radius", "<plugin", "missing");
}

TEST_F(LoadWorld, NegativeParticleRadius) {
  expect_error(world("      <particle_radius>-0.1</particle_radius>\n" + kFluid), "particle_radius",
               "<particle_radius>", "must be positive, got -0.1");
}

TEST_F(LoadWorld, UnknownSolver) {
  expect_error(world(kRadius + "      <solver>sph2000</solver>\n" + kFluid), "solver", "<solver>",
               "'sph2000' (expected dfsph, wcsph or iisph)");
}

// Every declared parameter, of the plugin and of <fluid>, is checked as its table says: a
// value of the wrong type, one out of range, and a misspelt name are each refused naming the
// element, its line and (for the misspelling) the parameter meant.
TEST_F(LoadWorld, EveryDeclaredParameterIsChecked) {
  const auto check = [&](const Parameter &p, bool in_fluid) {
    const std::string name(p.name);
    const auto with = [&](const std::string &element) {
      const std::string radius = name == "particle_radius" ? "" : kRadius;
      if (!in_fluid) return world(radius + "      " + element + "\n" + kFluid);
      return world(kRadius + "      <fluid name=\"water\">\n        " + element +
                   "\n        <block><min>0 0 0</min><max>0.1 0.2 0.3</max></block>\n"
                   "      </fluid>\n");
    };
    const std::string bad_type = "<" + name + ">abc</" + name + ">";
    expect_error(with(bad_type), name, bad_type,
                 p.kind == Parameter::Kind::choice ? "unknown value 'abc'" : "abc");
    if (p.kind != Parameter::Kind::choice && std::isfinite(p.range.lo)) {
      const std::string low = "<" + name + ">" + format_number(p.range.lo - 1) + "</" + name + ">";
      expect_error(with(low), name, low, p.range.text());
    }
    const std::string typo = "<" + name + "x>1</" + name + "x>";
    expect_error(with(typo), name + "x", typo, "did you mean <" + name + ">?");
  };
  for (const Parameter &p : sph::plugin_parameters()) check(p, false);
  for (const Parameter &p : sph::kMaterialParameters) check(p, true);
}

TEST_F(LoadWorld, UnknownKernel) {
  expect_error(world(kRadius + "      <kernel>gauss</kernel>\n" + kFluid), "kernel", "<kernel>",
               "expected cubic or wendland");
}

TEST_F(LoadWorld, NonNumericScalars) {
  expect_error(world(kRadius + "      <cfl>abc</cfl>\n" + kFluid), "cfl", "<cfl>", "'abc'");
  expect_error(world(kRadius + "      <cfl>0.1 0.2</cfl>\n" + kFluid), "cfl", "<cfl>",
               "one finite number");
  expect_error(world(kRadius + "      <cfl>nan</cfl>\n" + kFluid), "cfl", "<cfl>", "finite");
  expect_error(world(kRadius + "      <end_time>inf</end_time>\n" + kFluid), "end_time",
               "<end_time>", "finite");
  expect_error(world(kRadius + "      <cfl></cfl>\n" + kFluid), "cfl", "<cfl>", "got ''");
  expect_error(world(kRadius + "      <max_iterations>1.5</max_iterations>\n" + kFluid),
               "max_iterations", "<max_iterations>", "integer");
}

TEST_F(LoadWorld, CflOutOfRange) {
  expect_error(world(kRadius + "      <cfl>1.5</cfl>\n" + kFluid), "cfl", "<cfl>",
               "must be in (0, 1], got 1.5");
  expect_error(world(kRadius + "      <cfl>0</cfl>\n" + kFluid), "cfl", "<cfl>", "(0, 1]");
  EXPECT_NO_THROW(load_world(write(world(kRadius + "      <cfl>1</cfl>\n" + kFluid))));
}

TEST_F(LoadWorld, OtherRanges) {
  expect_error(world(kRadius + "      <xsph>1.1</xsph>\n" + kFluid), "xsph", "<xsph>", "[0, 1]");
  expect_error(world(kRadius + "      <speed_of_sound>-1</speed_of_sound>\n" + kFluid),
               "speed_of_sound", "<speed_of_sound>", ">= 0");
  expect_error(world(kRadius + "      <max_density_error>0</max_density_error>\n" + kFluid),
               "max_density_error", "<max_density_error>", "positive");
  expect_error(world(kRadius + "      <max_time_step>-1</max_time_step>\n" + kFluid),
               "max_time_step", "<max_time_step>", "positive");
}

TEST_F(LoadWorld, MinTimeStepAboveMax) {
  expect_error(world(kRadius +
                     "      <min_time_step>0.01</min_time_step>\n"
                     "      <max_time_step>0.001</max_time_step>\n" +
                     kFluid),
               "min_time_step", "<min_time_step>", "must be <= max_time_step");
  // Only max given: blame max, the element that was written.
  expect_error(world(kRadius + "      <max_time_step>1e-6</max_time_step>\n" + kFluid),
               "max_time_step", "<max_time_step>", "min_time_step");
}

TEST_F(LoadWorld, FluidWithoutBlocks) {
  expect_error(world(kRadius + "      <fluid name=\"water\"><density>1000</density></fluid>\n"),
               "fluid", "<fluid", "at least one <block>");
}

TEST_F(LoadWorld, BlockMinNotBelowMax) {
  expect_error(world(kRadius + "      <fluid name=\"water\">\n"
                               "        <block><min>0 0 0</min><max>1 0 1</max></block>\n"
                               "      </fluid>\n"),
               "block", "<block>", "min must be < max on every axis");
  expect_error(world(kRadius + "      <fluid name=\"water\">\n"
                               "        <block><min>0 0</min><max>1 1 1</max></block>\n"
                               "      </fluid>\n"),
               "min", "<block>", "three finite numbers");
  expect_error(world(kRadius + "      <fluid name=\"water\">\n"
                               "        <block>\n          <min>0 0 0</min>\n        </block>\n"
                               "      </fluid>\n"),
               "max", "<block>", "missing");
}

TEST_F(LoadWorld, ZeroMaxIterations) {
  expect_error(world(kRadius + "      <max_iterations>0</max_iterations>\n" + kFluid),
               "max_iterations", "<max_iterations>", "must be >= 1, got 0");
}

TEST_F(LoadWorld, UnknownPluginElement) {
  expect_error(world("      <particle_radiuss>0.01</particle_radiuss>\n" + kFluid),
               "particle_radiuss", "<particle_radiuss>",
               "unknown element in <plugin> (did you mean <particle_radius>?)");
  expect_error(world(kRadius + kFluid + "      <output><rat>1</rat></output>\n"), "rat", "<output>",
               "unknown element in <output>");
  expect_error(world(kRadius + kFluid + "      <output><format>vtk ply</format></output>\n"),
               "format", "<format>", "unknown format 'ply' (valid: vtk, bgeo)");
  expect_error(world(kRadius + kFluid + "      <output><format> </format></output>\n"), "format",
               "<format>", "names no format");
  expect_error(world(kRadius + kFluid + "      <transport><rate>-1</rate></transport>\n"), "rate",
               "<transport>", "must be positive");
  expect_error(world(kRadius + "      <fluid name=\"w\">\n        <colour>1</colour>\n" +
                     "        <block><min>0 0 0</min><max>1 1 1</max></block>\n      </fluid>\n"),
               "colour", "<colour>", "unknown element in <fluid>");
}

TEST_F(LoadWorld, RepeatedElement) {
  expect_error(world(kRadius + "      <cfl>0.1</cfl>\n      <cfl>0.2</cfl>\n" + kFluid), "cfl",
               "<cfl>0.2", "more than once");
}

TEST_F(LoadWorld, FluidNames) {
  expect_error(world(kRadius + "      <fluid>\n" +
                     "        <block><min>0 0 0</min><max>1 1 1</max></block>\n      </fluid>\n"),
               "fluid", "<fluid", "name attribute is required");
  expect_error(world(kRadius + kFluid + "      <fluid name=\"water\">\n" +
                     "        <block><min>2 0 0</min><max>3 1 1</max></block>\n      </fluid>\n"),
               "fluid", "<fluid name=\"water\">\n        <block><min>2", "duplicate fluid name");
  expect_error(world(kRadius), "fluid", "<plugin", "missing");
}

TEST_F(LoadWorld, MissingPlugin) {
  const std::string text =
      "<?xml version=\"1.0\"?>\n<sdf version=\"1.9\">\n  <world name=\"w\">\n"
      "    <plugin filename=\"hydrolink\" name=\"other::Fluid\"/>\n  </world>\n</sdf>\n";
  expect_error(text, "plugin", "<world", "hydrolink::Fluid");
}

TEST_F(LoadWorld, TwoPlugins) {
  const std::string second = "    <plugin filename=\"x\" name=\"hydrolink::Fluid\">\n" + kRadius +
                             kFluid + "    </plugin>\n";
  expect_error(world(kRadius + kFluid, second), "plugin", "<plugin filename=\"x\"", "exactly one");
}

TEST_F(LoadWorld, TwoWorlds) {
  const std::string text =
      "<?xml version=\"1.0\"?>\n<sdf version=\"1.9\">\n  <world name=\"a\"/>\n"
      "  <world name=\"b\"/>\n</sdf>\n";
  expect_error(text, "world", "<world name=\"b\"", "exactly one world");
}

TEST_F(LoadWorld, MeshCollision) {
  const std::string text =
      world(kRadius + kFluid,
            static_model("tank",
                         "      <link name=\"walls\">\n" +
                             collision("inside", "<mesh><uri>model://x/missing.stl</uri></mesh>") +
                             "      </link>\n"));
  expect_error(text, "mesh", "<mesh>", "mesh 'model://x/missing.stl'");
  const std::string message = error_of(text);
  EXPECT_NE(message.find("collision 'inside'"), std::string::npos) << message;
  EXPECT_NE(message.find("link 'walls'"), std::string::npos) << message;
  EXPECT_NE(message.find("not found"), std::string::npos) << message;
}

TEST_F(LoadWorld, MeshRelativeToTheWorldFileWithScale) {
  fs::copy_file(fs::path(HYDROLINK_SOURCE_DIR) / "tests" / "meshes" / "cube.stl",
                dir_ / "cube.stl");
  const std::string text =
      world(kRadius + kFluid,
            static_model("tank", "      <link name=\"walls\">\n" +
                                     collision("block",
                                               "<mesh><uri>cube.stl</uri><scale>2 3 0.5</scale>"
                                               "</mesh>") +
                                     "      </link>\n"));
  const WorldConfig c = load_world(write(text));
  ASSERT_EQ(c.static_collisions.size(), 1u);
  const auto *mesh = std::get_if<Mesh>(&c.static_collisions[0].shape);
  ASSERT_NE(mesh, nullptr);
  EXPECT_EQ(mesh->file, (dir_ / "cube.stl").string());
  EXPECT_TRUE(mesh->scale.isApprox(Vec3(2, 3, 0.5)));
  Eigen::AlignedBox3d box;
  for (const Vec3 &v : mesh->surface->vertices) box.extend(v);
  EXPECT_TRUE(box.sizes().isApprox(Vec3(2, 3, 0.5))) << box.sizes().transpose();
}

TEST_F(LoadWorld, MeshCollisionInNonStaticModel) {
  const std::string text =
      world(kRadius + kFluid, "    <model name=\"boat\">\n      <link name=\"hull\">\n" +
                                  collision("c", "<mesh><uri>boat.dae</uri></mesh>") +
                                  "      </link>\n    </model>\n");
  expect_error(text, "mesh", "<mesh>", "mesh 'boat.dae'");
}

TEST_F(LoadWorld, UnsupportedStaticGeometry) {
  const auto in_static = [](const std::string &geometry) {
    return world(kRadius + kFluid,
                 static_model("m", "      <link name=\"l\">\n" + collision("odd", geometry) +
                                       "      </link>\n"));
  };
  expect_error(in_static("<heightmap><uri>h.png</uri></heightmap>"), "heightmap", "<heightmap>",
               "collision 'odd'");
  expect_error(in_static("<polyline><point>0 0</point><point>1 0</point><point>0 1</point>"
                         "<height>1</height></polyline>"),
               "polyline", "<polyline>", "collision 'odd'");
  expect_error(in_static("<empty/>"), "empty", "<empty/>", "collision 'odd'");
  expect_error(in_static("<box><size>1 -2 3</size></box>"), "box", "<box>", "positive");
  expect_error(in_static("<plane><normal>0 0 0</normal></plane>"), "plane", "<plane>", "normal");
}

TEST_F(LoadWorld, NegativeDensity) {
  expect_error(world(kRadius + "      <fluid name=\"water\">\n"
                               "        <density>-1000</density>\n"
                               "        <block><min>0 0 0</min><max>1 1 1</max></block>\n"
                               "      </fluid>\n"),
               "density", "<density>", "must be positive, got -1000");
}

TEST_F(LoadWorld, NegativeViscosity) {
  expect_error(world(kRadius + "      <fluid name=\"water\">\n"
                               "        <viscosity>-1e-6</viscosity>\n"
                               "        <block><min>0 0 0</min><max>1 1 1</max></block>\n"
                               "      </fluid>\n"),
               "viscosity", "<viscosity>", "must be >= 0, got -1e-6");
}

TEST_F(LoadWorld, ZeroOutputRate) {
  expect_error(
      world(kRadius + kFluid + "      <output>\n        <rate>0</rate>\n      </output>\n"), "rate",
      "<rate>", "must be positive, got 0");
}

TEST_F(LoadWorld, SdformatErrorsKeepTheirLocation) {
  // sdformat's own checks: a malformed known element and a typo in an SDF element.
  expect_error(world(kRadius + kFluid, "", "    <gravity>a b c</gravity>\n"), "gravity",
               "<gravity>", "sdformat");
  expect_error(world(kRadius + kFluid, static_model("m",
                                                    "      <statc>true</statc>\n"
                                                    "      <link name=\"l\"/>\n")),
               "statc", "<statc>", "statc");
}

TEST(ScanXml, RecoversLinesPastCommentsCdataAndQuotedAttributes) {
  const std::string text =
      "<?xml version=\"1.0\"?>\n"
      "<!-- <fake>\n -->\n"
      "<a x=\"1 > 0\"\n   y='/'>\n"
      "  <![CDATA[ <fake/> \n ]]>\n"
      "  <b/>\n"
      "  <c>text</c>\n"
      "</a>\n";
  const auto root = detail::scan_xml(text);
  ASSERT_TRUE(root.has_value());
  ASSERT_EQ(root->children.size(), 1u);
  const auto &a = root->children[0];
  EXPECT_EQ(a.name, "a");
  EXPECT_EQ(a.line, 4);
  ASSERT_EQ(a.children.size(), 2u);
  EXPECT_EQ(a.children[0].name, "b");
  EXPECT_EQ(a.children[0].line, 8);
  EXPECT_EQ(a.children[1].name, "c");
  EXPECT_EQ(a.children[1].line, 9);
  EXPECT_FALSE(detail::scan_xml("<a><b></a>").has_value());
}

// Every file in tests/worlds/bad must fail naming the element its README line gives, in
// load_world, in the controllers reading their plugin elements, or in build_world filling the
// lattice (a solid's <attach> that holds no particle); build_world does all three.
TEST(BadWorlds, EachFailsNamingItsElement) {
  const fs::path dir = fs::path(HYDROLINK_SOURCE_DIR) / "tests" / "worlds" / "bad";
  std::ifstream readme(dir / "README.md");
  ASSERT_TRUE(readme) << dir;
  const std::regex entry(R"(^(\S+\.sdf): (<\S+>)$)");
  int count = 0;
  for (std::string line; std::getline(readme, line);) {
    std::smatch m;
    if (!std::regex_match(line, m, entry)) continue;
    ++count;
    const std::string path = (dir / m[1].str()).string();
    SCOPED_TRACE(path);
    try {
      driver::build_world(load_world(path));
      ADD_FAILURE() << "no InputError";
    } catch (const InputError &e) {
      const std::string message = e.what();
      // "PATH:LINE: "
      ASSERT_EQ(message.rfind(path + ":", 0), 0u) << message;
      EXPECT_TRUE(std::regex_search(message.substr(path.size()), std::regex("^:[0-9]+: ")))
          << message;
      EXPECT_NE(message.find(m[2].str()), std::string::npos) << message;
      if (m[1] == "missing_mesh.sdf") {
        EXPECT_NE(message.find("mesh 'model://x/missing.stl'"), std::string::npos) << message;
      }
    }
  }
  EXPECT_EQ(count, 50);
  // And the list covers the folder.
  int files = 0;
  for (const auto &f : fs::directory_iterator(dir)) files += f.path().extension() == ".sdf";
  EXPECT_EQ(files, count);
}

}  // namespace
}  // namespace hydrolink::scene
