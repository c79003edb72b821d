#include "hydrolink/sph/emitter.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hydrolink::sph {
namespace {

// Points of the lattice of spacing s across `width`, centred on 0: round(width / s) of them, at
// least one.
std::vector<double> across(double width, double s) {
  const int n = std::max(1, static_cast<int>(std::lround(width / s)));
  std::vector<double> out;
  for (int i = 0; i < n; ++i) out.push_back((i - 0.5 * (n - 1)) * s);
  return out;
}

}  // namespace

EmitterModel make_emitter(EmitterModel::Opening opening, const Eigen::Vector2d &size, double s,
                          float mass, float rest_density) {
  EmitterModel e;
  if (opening == EmitterModel::Opening::box) {
    for (double x : across(size.x(), s))
      for (double y : across(size.y(), s)) e.points.emplace_back(x, y);
    e.area = size.x() * size.y();
  } else {
    // The square of points across the diameter, less those whose centre lies outside the circle.
    const double radius = 0.5 * size.x();
    for (double x : across(size.x(), s))
      for (double y : across(size.x(), s))
        if (std::hypot(x, y) <= radius * (1.0 + 1e-9)) e.points.emplace_back(x, y);
    e.area = std::numbers::pi * radius * radius;
  }
  e.layer_spacing = static_cast<double>(e.points.size()) * (mass / rest_density) / e.area;
  e.mass = mass;
  e.rest_density = rest_density;
  e.drive_length = e.layer_spacing;
  return e;
}

std::uint64_t EmitterModel::layers_due(double time) const {
  if (time < start_time) return 0;
  const double travelled = (std::min(time, end_time) - start_time) * speed;
  return static_cast<std::uint64_t>(std::floor(travelled / layer_spacing)) + 1;
}

double EmitterModel::offset(std::uint64_t k, double time) const {
  const double left_at = start_time + static_cast<double>(k) * layer_spacing / speed;
  return (time - left_at) * speed;
}

void EmitterModel::place(const Eigen::Vector2d &q, double along, const EmitterMotion &motion,
                         Vec3 &x, Vec3 &v) const {
  const Eigen::Isometry3d &pose = motion.pose;
  x = pose * Vec3(q.x(), q.y(), along);
  v = speed * pose.linear().col(2) + motion.velocity +
      motion.angular_velocity.cross(x - pose.translation());
}

void EmitterModel::emit(std::uint64_t first, std::uint64_t last, double time,
                        const EmitterMotion &motion, FluidParticles &out) const {
  Vec3 x, v;
  for (std::uint64_t k = first; k < last; ++k)
    for (const Eigen::Vector2d &q : points) {
      place(q, offset(k, time), motion, x, v);
      out.add(x.cast<float>(), mass, rest_density, viscosity, phase);
      out.v.back() = v.cast<float>();
    }
}

}  // namespace hydrolink::sph
