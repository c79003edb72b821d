// `hydrolink render`'s pieces: the camera frames what it is given, spheres and triangles land
// where they project, nearer hides farther whatever the drawing order, geometry behind the eye is
// cut away; the frame reader refuses damaged files; and a rendered run shows water where the
// water is.
#include "body_worlds.hpp"
#include "hydrolink/input_error.hpp"
#include "hydrolink/io/vtk_read.hpp"
#include "hydrolink/render/canvas.hpp"
#include "hydrolink/render/render_run.hpp"
#include "validation_support.hpp"

#include <cairo.h>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace hydrolink {
namespace {

namespace fs = std::filesystem;
using render::Canvas;
using render::Projection;
using render::Rgb;

const Rgb kBackground(1.0f, 1.0f, 1.0f);

bool inside(const Eigen::Vector2d &p, int width, int height) {
  return p.x() >= 0 && p.x() <= width && p.y() >= 0 && p.y() <= height;
}

TEST(Render, FittedCameraShowsEveryCornerOfTheBoundsAndLooksAtTheirCentre) {
  render::Bounds b;
  b.add(Vec3(-0.2, 1.0, 0.0));
  b.add(Vec3(3.0, 1.5, 0.4));  // long and flat, as a pool is
  for (const Vec3 &direction :
       {Vec3(-0.45, 1.0, -0.55), Vec3(0.0, 0.0, -1.0), Vec3(1.0, 0.0, 0.0)}) {
    const render::Camera camera = render::fit_camera(b, direction, 40.0, 16.0 / 9.0);
    const Projection p(camera, 1280, 720);
    const Eigen::Vector2d centre = p.to_pixel(p.to_camera(0.5 * (b.min + b.max)));
    EXPECT_NEAR(centre.x(), 640.0, 1e-6);
    EXPECT_NEAR(centre.y(), 360.0, 1e-6);
    double widest = 0.0;  // the largest share of the half-width or half-height a corner reaches
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 c = p.to_camera(Vec3((corner & 1) ? b.max.x() : b.min.x(),
                                      (corner & 2) ? b.max.y() : b.min.y(),
                                      (corner & 4) ? b.max.z() : b.min.z()));
      ASSERT_GT(c.z(), 0.0);
      const Eigen::Vector2d q = p.to_pixel(c);
      EXPECT_TRUE(inside(q, 1280, 720)) << q.transpose();
      widest = std::max({widest, std::abs(q.x() - 640.0) / 640.0, std::abs(q.y() - 360.0) / 360.0});
    }
    fmt::print("view {:.2f} {:.2f} {:.2f}: widest corner at {:.3f} of the half-size\n",
               direction.x(), direction.y(), direction.z(), widest);
    EXPECT_NEAR(widest, 0.92, 0.01);  // as close as the margin allows
  }
}

TEST(Render, NearerSphereHidesFartherInEitherOrderAndSpheresLandWhereTheyProject) {
  const render::Camera camera{Vec3(0, -2, 0), Vec3(0, 0, 0), 40.0};
  const Projection p(camera, 200, 200);
  const Rgb red(1, 0, 0), green(0, 1, 0);
  for (bool near_first : {true, false}) {
    Canvas c(200, 200, kBackground, kBackground);
    if (near_first) c.sphere(p, Vec3(0, -0.5, 0), 0.1, red);
    c.sphere(p, Vec3(0, 0.5, 0), 0.3, green);
    if (!near_first) c.sphere(p, Vec3(0, -0.5, 0), 0.1, red);
    const Rgb centre = c.at(100, 100);  // the highlight adds to every channel
    EXPECT_GT(centre.x(), centre.y() + 0.3f);
    // Off the red sphere's rim (0.1 m at 1.5 m: 0.067 of the focal length) but on the green one.
    const int x = 100 + int(1.3 * p.focal() * 0.1 / 1.5);
    EXPECT_GT(c.at(x, 100).y(), c.at(x, 100).x() + 0.3f);
    EXPECT_EQ(c.at(5, 5), kBackground);
  }
}

// The colour bar explains the fluid's colours: drawn with fluid particles (the middle of the
// bar, at (300, 74) in a 320 x 240 picture, is not the background), left out without.
TEST(Render, ColourBarOnlyWithFluid) {
  for (const std::size_t particles : {0, 10}) {
    Canvas c(320, 240, kBackground, kBackground);
    render::Picture picture(c);
    picture.draw({0.0, particles, render::ColorBy::speed, 0.0, 1.0});
    const std::vector<std::uint8_t> rgb = picture.rgb24();
    const std::size_t at = 3 * (74 * 320 + 300);
    const Rgb pixel(rgb[at] / 255.0f, rgb[at + 1] / 255.0f, rgb[at + 2] / 255.0f);
    std::printf("  %zu particles: (%.2f %.2f %.2f) where the bar goes\n", particles, pixel.x(),
                pixel.y(), pixel.z());
    EXPECT_EQ((pixel - kBackground).norm() > 0.05f, particles > 0);
  }
}

TEST(Render, GroundReachingBehindTheEyeIsCutAtTheNearPlaneAndFillsBelowTheHorizon) {
  const render::Camera camera{Vec3(0, 0, 1), Vec3(0, 10, 1), 60.0};  // level, 1 m above ground
  const Projection p(camera, 160, 120);
  Canvas c(160, 120, kBackground, kBackground);
  const Rgb grey(0.5f, 0.5f, 0.5f);
  c.triangle(p, {Vec3(-100, -100, 0), Vec3(100, -100, 0), Vec3(0, 100, 0)}, grey);
  int ground_below = 0, ground_above = 0;
  for (int x = 0; x < 160; ++x) {
    ground_below += c.at(x, 119) != kBackground;
    ground_above += c.at(x, 50) != kBackground;  // above the horizon (row 60)
  }
  EXPECT_EQ(ground_below, 160);
  EXPECT_EQ(ground_above, 0);
}

// Runs `config` to `end_time` with its output in `out`.
void run_into(const scene::WorldConfig &config, double end_time, const fs::path &out) {
  auto world = driver::build_world(config);
  driver::RunOptions options;
  options.end_time = end_time;
  options.out = out;
  driver::run(*world, options);
}

TEST(Render, DamagedFramesAreRefusedNamingTheFile) {
  const fs::path dir =
      fs::temp_directory_path() / ("hydrolink_render_bad_" + std::to_string(getpid()));
  fs::create_directories(dir);
  run_into(testing::test_world("tiny_tank.sdf"), 0.0, dir / "run");
  const fs::path good = dir / "run" / "fluid" / "fluid_000000.vtk";
  std::ifstream in(good, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), {}};
  const std::vector<std::pair<std::string, std::string>> damaged{
      {"truncated", bytes.substr(0, bytes.size() / 2)},
      {"not vtk", "hello\n"},
      {"empty", ""},
      {"count too large", [&] {
         std::string s = bytes;
         const std::size_t at = s.find("POINTS ") + 7;
         return s.replace(at, s.find(' ', at) - at, "99999999999");
       }()}};
  for (const auto &[what, content] : damaged) {
    const fs::path file = dir / "damaged.vtk";
    std::ofstream(file, std::ios::binary) << content;
    try {
      io::read_fluid_vtk(file);
      ADD_FAILURE() << what << ": accepted";
    } catch (const InputError &e) {
      fmt::print("{}: {}\n", what, e.what());
      EXPECT_NE(std::string(e.what()).find("damaged.vtk"), std::string::npos);
    }
    EXPECT_THROW(io::read_bodies_vtk(file), InputError) << what;
  }
  EXPECT_EQ(io::read_fluid_vtk(good).x.size(), 2000u);  // tiny_tank's particles
  fs::remove_all(dir);
}

enum class Hue { water, solid };

// The share of `points` whose pixel in a rendered PNG is water-coloured (blue well above red)
// or the first solid's green (green well above red and blue); the background and static models
// are grey, moving links orange.
double share_of(Hue hue, const fs::path &png_file, const render::Camera &camera,
                const std::vector<Vec3> &points) {
  cairo_surface_t *png = cairo_image_surface_create_from_png(png_file.c_str());
  EXPECT_EQ(cairo_surface_status(png), CAIRO_STATUS_SUCCESS);
  const int width = cairo_image_surface_get_width(png),
            height = cairo_image_surface_get_height(png);
  const unsigned char *data = cairo_image_surface_get_data(png);
  const int stride = cairo_image_surface_get_stride(png);
  const Projection p(camera, width, height);
  std::size_t blue = 0;
  for (const Vec3 &point : points) {
    const Eigen::Vector2d q = p.to_pixel(p.to_camera(point));
    EXPECT_TRUE(inside(q, width - 1, height - 1)) << q.transpose();
    if (!inside(q, width - 1, height - 1)) continue;
    std::uint32_t pixel;
    std::memcpy(&pixel, data + int(q.y()) * stride + 4 * int(q.x()), 4);
    const int b = int(pixel & 255), g = int((pixel >> 8) & 255), r = int((pixel >> 16) & 255);
    blue += hue == Hue::water ? b - r > 25 : g - std::max(r, b) > 25;
  }
  cairo_surface_destroy(png);
  return double(blue) / double(points.size());
}

// The water of tiny_tank (a 0.1 x 0.2 x 0.1 m block filling the tank's x < 0.1 half) after
// 0.02 s, from the default view and from above: the pixel of every particle's centre is blue; seen
// from above, the floor of the empty half is not.
TEST(Render, RenderedRunShowsWaterWhereTheWaterIs) {
  const fs::path dir = fs::temp_directory_path() / ("hydrolink_render_" + std::to_string(getpid()));
  fs::remove_all(dir);
  run_into(testing::test_world("tiny_tank.sdf"), 0.02, dir / "run");
  const io::FluidFrame water = io::read_fluid_vtk(dir / "run" / "fluid" / "fluid_000002.vtk");
  std::vector<Vec3> particles;
  for (const Vec3f &x : water.x) particles.push_back(x.cast<double>());
  std::vector<Vec3> empty_floor;
  for (double x = 0.13; x < 0.19; x += 0.01)
    for (double y = 0.02; y < 0.19; y += 0.01) empty_floor.emplace_back(x, y, 0.0);

  render::RenderOptions o;
  o.dir = dir / "run";
  o.width = 320;
  o.height = 240;
  o.first = o.last = 2;
  for (const bool above : {false, true}) {
    o.png_dir = dir / (above ? "above" : "default");
    if (above) o.camera = render::Camera{Vec3(0.1, 0.1, 1.0), Vec3(0.1, 0.1, 0.0), 20.0};
    o.fov_degrees = above ? 20.0 : 40.0;
    const render::RenderTotals totals = render::render_run(o);
    EXPECT_EQ(totals.frames, 1);
    const fs::path png = *o.png_dir / "frame_000002.png";
    const double water_share = share_of(Hue::water, png, totals.camera, particles);
    fmt::print(
        "{} view, speed from {:.3g} to {:.3g} m/s: blue at {:.1f} % of the particles' "
        "pixels\n",
        above ? "top" : "default", totals.lo, totals.hi, 100 * water_share);
    EXPECT_GT(water_share, 0.97);
    if (!above) continue;
    const double floor_share = share_of(Hue::water, png, totals.camera, empty_floor);
    fmt::print("top view: blue at {:.1f} % of the empty half's floor\n", 100 * floor_share);
    EXPECT_EQ(floor_share, 0.0);
  }
  fs::remove_all(dir);
}

// worlds/cantilever.sdf (a clamped rubber beam, no fluid, no model) after 0.1 s of sagging:
// the camera frames the solid, drawn at the radius its frames give, and the pixel of every
// particle's centre is the solid's green.
TEST(Render, RenderedRunShowsTheSolidWhereItIs) {
  const fs::path dir =
      fs::temp_directory_path() / ("hydrolink_render_solid_" + std::to_string(getpid()));
  fs::remove_all(dir);
  run_into(scene::load_world(std::string(HYDROLINK_SOURCE_DIR) + "/worlds/cantilever.sdf"), 0.1,
           dir / "run");
  double radius = 0.0;
  const io::SolidParticles beam =
      io::read_solids_vtk(dir / "run" / "solids" / "solid_000005.vtk", &radius);
  std::vector<Vec3> particles;
  for (const Vec3f &x : beam.x) particles.push_back(x.cast<double>());
  render::RenderOptions o;
  o.dir = dir / "run";
  o.width = 320;
  o.height = 240;
  o.first = o.last = 5;
  o.png_dir = dir / "png";
  const render::RenderTotals totals = render::render_run(o);
  const double share =
      share_of(Hue::solid, *o.png_dir / "frame_000005.png", totals.camera, particles);
  fmt::print("{} solid particles (r = {} m): green at {:.1f} % of their pixels\n", particles.size(),
             radius, 100 * share);
  EXPECT_EQ(radius, 0.0025);
  EXPECT_GT(share, 0.97);
  fs::remove_all(dir);
}

// A block of water on a ground plane (drawn as a square far wider than the water, and flat): the
// default camera looks at the water's centre, the plane cutting the picture only below.
TEST(Render, GroundPlaneDoesNotFlattenTheFraming) {
  const fs::path dir = fs::temp_directory_path() / ("hydrolink_plane_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const std::string world = R"(<?xml version="1.0"?>
<sdf version="1.9">
  <world name="puddle">
    <model name="ground"><static>true</static><link name="link">
      <collision name="plane"><geometry><plane><normal>0 0 1</normal></plane></geometry></collision>
    </link></model>
    <plugin filename="hydrolink" name="hydrolink::Fluid">
      <particle_radius>0.01</particle_radius>
      <fluid name="water"><block><min>0 0 0</min><max>0.2 0.2 0.3</max></block></fluid>
    </plugin>
  </world>
</sdf>
)";
  run_into(testing::load_text_world(world, "puddle"), 0.0, dir / "run");
  render::RenderOptions o;
  o.dir = dir / "run";
  o.png_dir = dir / "png";
  o.width = 160;
  o.height = 120;
  const render::RenderTotals t = render::render_run(o);
  fmt::print("camera target ({:.3f}, {:.3f}, {:.3f})\n", t.camera.target.x(), t.camera.target.y(),
             t.camera.target.z());
  EXPECT_NEAR(t.camera.target.x(), 0.1, 0.01);
  EXPECT_NEAR(t.camera.target.y(), 0.1, 0.01);
  EXPECT_NEAR(t.camera.target.z(), 0.15, 0.01);
  fs::remove_all(dir);
}

// The last row of DIR/bodies.csv: the link's centre of mass at the last frame.
Vec3 last_position(const fs::path &bodies_csv) {
  std::ifstream in(bodies_csv);
  std::string line, last;
  while (std::getline(in, line)) last = line;
  std::istringstream row(last);
  std::vector<std::string> cells;
  for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
  return {std::stod(cells.at(3)), std::stod(cells.at(4)), std::stod(cells.at(5))};
}

// --follow: a box dropped into the tank; the camera looks at its centre of mass in the first and
// the last frame, from the same offset. An unknown link is refused, naming the known ones.
TEST(Render, FollowedLinkStaysInTheMiddleOfEveryFrame) {
  const fs::path dir = fs::temp_directory_path() / ("hydrolink_follow_" + std::to_string(getpid()));
  fs::remove_all(dir);
  run_into(testing::load_text_world(
               testing::tank_world({}, testing::box_model("box", "0.1 0.1 0.14 0.3 0.2 0",
                                                          {0.06, 0.06, 0.04}, 500.0)),
               "follow"),
           0.12, dir / "run");
  const Vec3 end = last_position(dir / "run" / "bodies.csv");

  render::RenderOptions o;
  o.dir = dir / "run";
  o.png_dir = dir / "png";
  o.width = 160;
  o.height = 120;
  o.follow = "box::link";
  const render::RenderTotals all = render::render_run(o);
  o.last = 0;
  const render::RenderTotals first = render::render_run(o);
  const Vec3 start(0.1, 0.1, 0.14);
  fmt::print("{} frames; the box moved {:.1f} mm; camera offset {:.3f} {:.3f} {:.3f}\n", all.frames,
             1e3 * (end - start).norm(), all.camera.eye.x() - all.camera.target.x(),
             all.camera.eye.y() - all.camera.target.y(),
             all.camera.eye.z() - all.camera.target.z());
  EXPECT_GT((end - start).norm(), 0.005);
  EXPECT_LT((all.camera.target - end).norm(), 1e-9);
  EXPECT_LT((first.camera.target - start).norm(), 1e-9);
  EXPECT_LT(
      ((all.camera.eye - all.camera.target) - (first.camera.eye - first.camera.target)).norm(),
      1e-9);

  o.follow = "box::hull";
  try {
    render::render_run(o);
    ADD_FAILURE() << "an unknown link was accepted";
  } catch (const InputError &e) {
    fmt::print("{}\n", e.what());
    EXPECT_NE(std::string(e.what()).find("(links: box::link)"), std::string::npos);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hydrolink
