// Self-propelled swimming of the amphibot in worlds/amphibot_*.sdf: the robot is moved only by
// the fluid forces hydrolink computes, its joints driven by hydrolink::TravellingWave.
// Each test measures three swimming cycles after the controller's start-up (start_time +
// ramp_time) and writes the head's trajectory (amphibot_<case>_trajectory.csv) for
// docs/plot_amphibot.sh.
#include "body_worlds.hpp"

#include "hydrolink/scene/sdf_element.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>

namespace hydrolink::testing {
namespace {

constexpr int kCycles = 3;

struct Sample {
  double t;
  Eigen::Vector2d head;  // centre of mass of the head link, m
  Eigen::Vector2d tail;  // ... of the last link
  double yaw;            // of the head link, rad, unwrapped
};

struct Swim {
  std::vector<Sample> samples;
  double body_length = 0.0;     // m, nose to tail along the initial heading
  double period = 0.0;          // s
  double steady = 0.0;          // s, end of the controller's start-up
  double speed = 0.0;           // body lengths per cycle along the initial heading
  double course = 0.0;          // degrees between the displacement and the initial heading
  double turn_rate = 0.0;       // degrees per second, cycle-mean heading, + counter-clockwise
  double tail_amplitude = 0.0;  // m, peak to peak across the heading, mean over the cycles
};

double parameter(const scene::WorldConfig &config, const char *name) {
  const auto e = config.controllers.at(0).element->child(name);
  if (!e) throw std::runtime_error(std::string("the test world sets no <") + name + ">");
  return e->to_double();
}

// Nose-to-tail extent of the links' boxes along x at their initial poses (the worlds start the
// robot straight along +x).
double body_length(const scene::WorldConfig &config) {
  double lo = 1e9, hi = -1e9;
  for (const scene::Link &l : config.links)
    for (const scene::Collision &c : l.collisions) {
      const double half = std::get<scene::Box>(c.shape).size.x() / 2;
      const double x = (l.pose * c.pose).translation().x();
      lo = std::min(lo, x - half);
      hi = std::max(hi, x + half);
    }
  return hi - lo;
}

const Sample &at(const std::vector<Sample> &s, double t) {
  for (const Sample &x : s)
    if (std::abs(x.t - t) < 1e-9) return x;
  throw std::runtime_error(fmt::format("no sample at t = {}", t));
}

// Time-mean of the head yaw over [t0, t0 + T): the heading without the swimming oscillation.
double mean_yaw(const std::vector<Sample> &s, double t0, double T) {
  double sum = 0.0;
  for (std::size_t i = 1; i < s.size(); ++i)
    if (s[i - 1].t >= t0 - 1e-9 && s[i].t <= t0 + T + 1e-9)
      sum += 0.5 * (s[i].yaw + s[i - 1].yaw) * (s[i].t - s[i - 1].t);
  return sum / T;
}

// Peak-to-peak sideways excursion of the tail in each cycle, measured from the straight line
// between its positions at the cycle's start and end, averaged over the cycles.
double tail_amplitude(const std::vector<Sample> &s, double t0, double T,
                      const Eigen::Vector2d &heading) {
  const Eigen::Vector2d across(-heading.y(), heading.x());
  double sum = 0.0;
  for (int c = 0; c < kCycles; ++c) {
    const double a = t0 + c * T, b = a + T;
    const Eigen::Vector2d pa = at(s, a).tail, pb = at(s, b).tail;
    double lo = 1e9, hi = -1e9;
    for (const Sample &x : s) {
      if (x.t < a - 1e-9 || x.t > b + 1e-9) continue;
      const Eigen::Vector2d line = pa + (pb - pa) * (x.t - a) / T;
      const double off = (x.tail - line).dot(across);
      lo = std::min(lo, off);
      hi = std::max(hi, off);
    }
    sum += hi - lo;
  }
  return sum / kCycles;
}

Swim swim(const scene::WorldConfig &config, const std::string &name) {
  Swim out;
  out.period = 1.0 / parameter(config, "frequency");
  out.steady = parameter(config, "start_time") + parameter(config, "ramp_time");
  out.body_length = body_length(config);
  auto world = driver::build_world(config);
  if (world->config.links.front().name != "head")
    throw std::runtime_error("the first link is not the head");
  std::vector<rigid::LinkState> links;
  std::vector<rigid::JointState> joints;
  std::ofstream joint_csv("amphibot_" + name + "_joints.csv");
  joint_csv << "time,joint,position,command\n";
  const auto on_frame = [](double t) { return std::abs(t * 50 - std::round(t * 50)) < 1e-6; };
  const auto record = [&](const driver::World &w) {
    w.rigid->read_links(links);
    w.rigid->read_joints(joints);
    if (on_frame(w.fluid.time()))
      for (std::size_t j = 0; j < joints.size() && j < w.exchange.commands.size(); ++j)
        joint_csv << fmt::format("{:.3f},{},{:.5f},{:.5f}\n", w.fluid.time(), j, joints[j].position,
                                 w.exchange.commands[j].setpoint);
    const rigid::LinkState &head = links.front();
    double yaw = std::atan2(head.pose.linear()(1, 0), head.pose.linear()(0, 0));
    if (!out.samples.empty()) {
      const double prev = out.samples.back().yaw;
      yaw = prev + std::remainder(yaw - prev, 2.0 * std::numbers::pi);
    }
    out.samples.push_back({w.fluid.time(), head.center_of_mass.head<2>(),
                           links.back().center_of_mass.head<2>(), yaw});
  };
  record(*world);
  const double end = out.steady + kCycles * out.period;
  run_in_memory(*world, end, [&](const driver::World &w, const sph::StepStats &) { record(w); });

  const Sample &a = at(out.samples, out.steady), &b = at(out.samples, end);
  const Eigen::Vector2d heading(std::cos(out.samples.front().yaw),
                                std::sin(out.samples.front().yaw));
  const Eigen::Vector2d d = b.head - a.head;
  out.speed = d.dot(heading) / out.body_length / kCycles;
  out.course =
      std::acos(std::clamp(d.normalized().dot(heading), -1.0, 1.0)) * 180 / std::numbers::pi;
  const double first = mean_yaw(out.samples, out.steady, out.period);
  const double last = mean_yaw(out.samples, end - out.period, out.period);
  out.turn_rate = (last - first) / ((kCycles - 1) * out.period) * 180 / std::numbers::pi;
  out.tail_amplitude = tail_amplitude(out.samples, out.steady, out.period, heading);

  std::ofstream csv("amphibot_" + name + "_trajectory.csv");
  csv << "time,x,y,yaw_deg,tail_x,tail_y\n";
  for (const Sample &s : out.samples)
    if (on_frame(s.t))
      csv << fmt::format("{:.3f},{:.6f},{:.6f},{:.3f},{:.6f},{:.6f}\n", s.t, s.head.x(), s.head.y(),
                         s.yaw * 180 / std::numbers::pi, s.tail.x(), s.tail.y());
  const double speed = out.speed * out.body_length / out.period;  // m/s
  std::cout << fmt::format(
      "{}: body {:.3f} m, cycles {:.1f}-{:.1f} s: displacement ({:.4f}, {:.4f}) m, {:.3f} body "
      "lengths per cycle along the heading ({:.3f} m/s, {:.3f} body lengths/s), course {:.1f} "
      "deg off the heading, turn rate {:+.2f} deg/s, tail {:.4f} m peak to peak, Strouhal "
      "number {:.2f}\n",
      name, out.body_length, out.steady, end, d.x(), d.y(), out.speed, speed,
      speed / out.body_length, out.course, out.turn_rate, out.tail_amplitude,
      std::abs(out.tail_amplitude / out.period / speed));
  return out;
}

std::string world_path(const std::string &name) {
  return std::string(HYDROLINK_SOURCE_DIR) + "/worlds/" + name + ".sdf";
}

// The turning world mirrored: bias negated and the start moved to the other side.
scene::WorldConfig mirrored_turn_world() {
  std::ifstream in(world_path("amphibot_turn"));
  std::stringstream text;
  text << in.rdbuf();
  std::string s =
      std::regex_replace(text.str(), std::regex("<bias>([0-9.]+)</bias>"), "<bias>-$1</bias>");
  // Mirrored about y = 0 too, so that both turns have the same room to the side walls.
  const std::regex start(
      R"((<uri>\.\./models/amphibot</uri>\s*(<!--[^>]*-->\s*)?<pose>)(\S+) (\S+))");
  std::smatch m;
  if (!std::regex_search(s, m, start)) throw std::runtime_error("no amphibot <pose> in the world");
  s = m.prefix().str() + m[1].str() + m[3].str() + " " + fmt::format("{}", -std::stod(m[4].str())) +
      m.suffix().str();
  s = std::regex_replace(s, std::regex(R"(<uri>\.\./models/)"),
                         "<uri>" + std::string(HYDROLINK_SOURCE_DIR) + "/models/");
  return load_text_world(s, "amphibot_turn_negative_bias");
}

TEST(Swimming, ForwardWaveSwimsAlongTheHeading) {
  const Swim s = swim(scene::load_world(world_path("amphibot_forward")), "forward");
  EXPECT_GE(s.speed, 0.05);
  EXPECT_LE(s.course, 30.0);
  // Without a bias the heading drifts far less than the 5 deg/s of the turning runs.
  EXPECT_LE(std::abs(s.turn_rate), 1.5);
}

// The same wave with a soft silicone fin worn by the last module (a solid the link carries):
// the robot still swims forward along its heading, the fin's reaction on the module included.
TEST(Swimming, SoftFinSwimsAlongTheHeading) {
  const Swim s = swim(scene::load_world(world_path("amphibot_soft_fin")), "soft_fin");
  EXPECT_GE(s.speed, 0.05);
  EXPECT_LE(s.course, 30.0);
  EXPECT_LE(std::abs(s.turn_rate), 1.5);
}

TEST(Swimming, PositiveBiasTurnsClockwise) {
  const scene::WorldConfig config = scene::load_world(world_path("amphibot_turn"));
  ASSERT_GT(parameter(config, "bias"), 0.0);
  const Swim s = swim(config, "turn_positive");
  EXPECT_LE(s.turn_rate, -5.0);
}

TEST(Swimming, NegativeBiasTurnsCounterClockwise) {
  const scene::WorldConfig config = mirrored_turn_world();
  ASSERT_LT(parameter(config, "bias"), 0.0);
  const Swim s = swim(config, "turn_negative");
  EXPECT_GE(s.turn_rate, 5.0);
}

TEST(Swimming, ReversedWaveSwimsBackward) {
  const scene::WorldConfig config = scene::load_world(world_path("amphibot_reverse"));
  ASSERT_LT(parameter(config, "wave_number"), 0.0);
  const Swim s = swim(config, "reverse");
  EXPECT_LE(s.speed, -0.05);
}

}  // namespace
}  // namespace hydrolink::testing
