// From ground to water (label long; 4.3 minutes with OMP_NUM_THREADS=2, ctest gives it one):
// worlds/amphibot_beach.sdf at its defaults. The amphibot starts on the dry shore of
// models/beach, crawls to the crest, down the 1:6 ramp into the water and swims on, under the
// one TravellingWave it starts with. Measured: the head's speed on land, through the surf zone
// and in open water, the fluid's force on the head as it enters, and how far up the ramp the
// water ever reaches. It writes the head's path (amphibot_beach_trajectory.csv) for
// docs/plot_amphibot.sh.
#include "validation_support.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

namespace hydrolink::testing {
namespace {

// models/beach, along x.
constexpr double kCrest = -0.72;      // m: the shore's edge, top of the ramp
constexpr double kWaterLine = -0.54;  // m: where the still water meets the ramp
constexpr double kShore = 0.12;       // m: height of the shore
constexpr double kSlope = 1.0 / 6.0;  // of the ramp, falling towards +x
constexpr double kHalfWidth = 0.6;    // m: the side walls' inner faces at y = +-0.6
constexpr double kFront = 1.2;        // m: the far wall's inner face
constexpr double kBodyLength = 0.552, kPeriod = 1.0, kSteady = 1.0;  // models/amphibot, the wave
// The robot floats (40 mm draft) where the water is 45 mm deep, at x = -0.27: with the head at
// x = kAfloat the tail is past it and the whole body swims.
constexpr double kAfloat = -0.27 + kBodyLength;

// Height of the ground under x: shore, ramp, floor.
double ground(double x) { return std::clamp(-kSlope * x, 0.0, kShore); }

struct Sample {
  double t;
  Vec3 head;   // centre of mass, m
  Vec3 force;  // the fluid's on the head, N
};

// Mean speed of the head between the times it first passed x = a and x = b (or the end), in
// body lengths per cycle along its displacement.
struct Zone {
  double t0 = 0, t1 = 0, speed = 0, course = 0;  // s, s, BL/cycle, degrees off +x
};
Zone zone(const std::vector<Sample> &s, double t_from, double a, double b) {
  const auto first = [&](double x) {
    for (const Sample &p : s)
      if (p.t >= t_from && p.head.x() >= x) return &p;
    return &s.back();
  };
  const Sample &from = *first(a), &to = *first(b);
  Zone z{from.t, to.t};
  const Eigen::Vector2d d = (to.head - from.head).head<2>();
  z.speed = d.norm() / kBodyLength / ((to.t - from.t) / kPeriod);
  z.course = std::atan2(d.y(), d.x()) * 180 / std::numbers::pi;
  return z;
}

TEST(Beach, CrawlsDownTheRampIntoTheWaterAndSwimsOn) {
  auto world = driver::build_world(
      scene::load_world(std::string(HYDROLINK_SOURCE_DIR) + "/worlds/amphibot_beach.sdf"));
  const double r = world->config.particle_radius();
  std::vector<Sample> samples;
  // How far up the ramp the water reaches: the kSpray-th most uphill particle, so that a few
  // drops the robot throws (spray) do not count as the water; and the most drops ever at once
  // on the shore.
  constexpr std::size_t kSpray = 10;
  double run_up = kWaterLine, run_up_height = 0;  // least x, and the height there, m
  std::size_t spray_on_shore = 0, in_ground = 0, outside = 0;
  std::vector<rigid::LinkState> links;
  std::vector<double> uphill;
  const auto observe = [&](const driver::World &w, const sph::StepStats &) {
    w.rigid->read_links(links);
    samples.push_back(
        {w.fluid.time(), links.front().center_of_mass, w.exchange.wrenches.front().force});
    uphill.clear();
    std::size_t on_shore = 0;
    for (const Vec3f &xf : w.fluid.particles().x) {
      const Vec3 x = xf.cast<double>();
      if (x.x() < 0) uphill.push_back(x.x());
      if (x.x() < kCrest) ++on_shore;
      if (x.z() < ground(x.x()) - r) ++in_ground;
      if (std::abs(x.y()) > kHalfWidth + r || x.x() > kFront + r) ++outside;
    }
    spray_on_shore = std::max(spray_on_shore, on_shore);
    if (uphill.size() > kSpray) {
      std::nth_element(uphill.begin(), uphill.begin() + kSpray, uphill.end());
      if (uphill[kSpray] < run_up) run_up = uphill[kSpray], run_up_height = ground(run_up);
    }
  };
  const driver::RunTotals totals = run_in_memory(*world, world->config.end_time, observe);

  const Zone land = zone(samples, kSteady, -10, kWaterLine);
  const Zone shore = zone(samples, kSteady, -10, kCrest);
  const Zone surf = zone(samples, 0, kWaterLine, kAfloat);
  const Zone open = zone(samples, 0, kAfloat, 1e9);
  // The entry: from the first step the fluid touches the head until the robot is afloat.
  double touch = -1, peak = 0, peak_t = 0;
  Vec3 impulse = Vec3::Zero();  // N s, from the touch until afloat
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const Sample &s = samples[i];
    if (touch < 0 && s.force.norm() > 0) touch = samples[i - 1].t;
    if (touch < 0 || s.t > surf.t1) continue;
    if (s.force.norm() > peak) peak = s.force.norm(), peak_t = s.t;
    impulse += s.force * (s.t - samples[i - 1].t);
  }
  const Vec3 mean_force = impulse / (surf.t1 - touch);
  // At the frames (20 per second, which the steps land on), with the speed of the head over
  // the cycle centred on each.
  std::vector<Sample> frames;
  for (const Sample &s : samples)
    if (std::abs(s.t * 20 - std::round(s.t * 20)) < 1e-6) frames.push_back(s);
  std::ofstream csv("amphibot_beach_trajectory.csv");
  csv << "time,x,y,z,fx,fy,fz,cycle_speed\n";
  const auto half = static_cast<std::size_t>(std::lround(kPeriod * 20 / 2));  // frames
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Sample &s = frames[i];
    const double speed = i >= half && i + half < frames.size()
                             ? (frames[i + half].head - frames[i - half].head).head<2>().norm() /
                                   (frames[i + half].t - frames[i - half].t)
                             : std::nan("");
    csv << fmt::format("{:.3f},{:.6f},{:.6f},{:.6f},{:.5f},{:.5f},{:.5f},{:.5f}\n", s.t, s.head.x(),
                       s.head.y(), s.head.z(), s.force.x(), s.force.y(), s.force.z(), speed);
  }
  const auto print = [](const char *name, const Zone &z) {
    fmt::print(
        "  {}: {:.2f} - {:.2f} s, {:.3f} body lengths per cycle ({:.3f} m/s), course {:+.1f} "
        "deg\n",
        name, z.t0, z.t1, z.speed, z.speed * kBodyLength / kPeriod, z.course);
  };
  print("dry shore (start-up to the crest)", shore);
  print("land (start-up to the water line)", land);
  print("surf zone (water line to afloat)", surf);
  print("open water (afloat to the end)", open);
  fmt::print(
      "  the fluid first touches the head at t = {:.3f} s; until afloat ({:.2f} s) its "
      "mean force on the head is ({:.3f}, {:.3f}, {:.3f}) N, the largest in one step "
      "{:.3f} N at t = {:.3f} s (the head weighs {:.3f} N)\n",
      touch, surf.t1, mean_force.x(), mean_force.y(), mean_force.z(), peak, peak_t,
      world->config.links.front().mass * 9.81);
  fmt::print(
      "  the water reached x = {:.3f} m up the ramp, {:.3f} m high (still: x = {:.2f}, "
      "0.09 m); at most {} drops at once on the shore; particle-steps in the ground {}, "
      "outside {}; escaped {}; {} steps\n",
      run_up, run_up_height, kWaterLine, spray_on_shore, in_ground, outside,
      world->flow.state().escaped, totals.steps);

  EXPECT_GE(shore.speed, 0.3);
  EXPECT_GT(surf.speed, 0.05);
  EXPECT_LT(open.t0, world->config.end_time - 3 * kPeriod) << "afloat too late to measure";
  EXPECT_GE(open.speed, 0.05);
  EXPECT_GT(touch, shore.t1);
  // The water stays in the pool: below the crest but for a few drops, never in the ground or
  // past the walls.
  EXPECT_GT(run_up, kCrest);
  EXPECT_LE(spray_on_shore, kSpray);
  EXPECT_EQ(in_ground, 0u);
  EXPECT_EQ(outside, 0u);
  EXPECT_EQ(world->flow.state().escaped, 0u);
}

}  // namespace
}  // namespace hydrolink::testing
