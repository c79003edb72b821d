#include "hydrolink/coupling/solid_carriage.hpp"

#include <algorithm>
#include <cmath>

namespace hydrolink::coupling {
namespace {

// The links with their carried particles as point masses: mass, centre of mass and inertia
// about it (parallel axes), in each link's frame.
std::vector<scene::Link> load(std::vector<scene::Link> links,
                              const std::vector<SolidCarriage::Carried> &carried,
                              const sph::ElasticSolids &solids) {
  const auto point_inertia = [](double m, const Vec3 &r) -> Eigen::Matrix3d {
    return m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  };
  std::vector<double> mass(links.size(), 0.0);
  std::vector<Vec3> moment(links.size(), Vec3::Zero());
  for (const SolidCarriage::Carried &c : carried) {
    mass[c.link] += solids.mass(c.particle);
    moment[c.link] += solids.mass(c.particle) * c.local;
  }
  for (std::size_t l = 0; l < links.size(); ++l) {
    if (mass[l] == 0.0) continue;
    scene::Link &link = links[l];
    const double total = link.mass + mass[l];
    const Vec3 center = (link.mass * link.center_of_mass + moment[l]) / total;
    link.inertia += point_inertia(link.mass, link.center_of_mass - center);
    for (const SolidCarriage::Carried &c : carried)
      if (c.link == l) link.inertia += point_inertia(solids.mass(c.particle), c.local - center);
    link.mass = total;
    link.center_of_mass = center;
  }
  return links;
}

}  // namespace

SolidCarriage::SolidCarriage(std::vector<Carried> carried, sph::ElasticSolids &solids,
                             const std::vector<scene::Link> &links)
    : carried_(std::move(carried)), loaded_(load(links, carried_, solids)) {
  std::vector<Vec3> u(solids.size());
  for (std::uint32_t l = 0; l < loaded_.size(); ++l) {
    const scene::Link &link = loaded_[l];
    const Eigen::Matrix3d axes = link.pose.linear();
    const Eigen::Matrix3d inertia = axes * link.inertia * axes.transpose();
    const Vec3 center = link.pose * link.center_of_mass;
    // omega^2 = k / m of moving the carried particles with the link by its unit translation
    // (rotation about its centre of mass) along world axis a.
    const auto omega_squared = [&](const Vec3 &a, bool turn) {
      std::fill(u.begin(), u.end(), Vec3::Zero());
      bool any = false;
      for (const Carried &c : carried_)
        if (c.link == l) {
          const Vec3 x = link.pose * c.local;
          u[c.particle] = turn ? Vec3(a.cross(x - center)) : a;
          any = true;
        }
      if (!any) return 0.0;
      return solids.rest_stiffness(u) / (turn ? a.dot(inertia * a) : link.mass);
    };
    double omega2 = 0.0;
    for (int d = 0; d < 3; ++d)
      omega2 = std::max(
          {omega2, omega_squared(Vec3::Unit(d), false), omega_squared(Vec3::Unit(d), true)});
    if (omega2 > 0.0) max_time_step_ = std::min(max_time_step_, 1.0 / std::sqrt(omega2));
  }
}

void SolidCarriage::place(const std::vector<rigid::LinkState> &links,
                          sph::ElasticSolids &solids) const {
  for (const Carried &c : carried_) {
    const rigid::LinkState &l = links[c.link];
    const Vec3 x = l.pose * c.local;
    solids.carry(c.particle, x, l.linear_velocity + l.angular_velocity.cross(x - l.center_of_mass));
  }
}

void SolidCarriage::add_reactions(const sph::ElasticSolids &solids,
                                  const std::vector<rigid::LinkState> &links, double dt,
                                  std::vector<rigid::Wrench> &wrenches) const {
  // About each link's centre of mass, from where the particle was at the step's start (its
  // place on the link).
  for (const Carried &c : carried_) {
    const rigid::LinkState &l = links[c.link];
    const Vec3 impulse = solids.held_impulse()[c.particle];
    wrenches[c.link].force += impulse / dt;
    wrenches[c.link].torque += (l.pose * c.local - l.center_of_mass).cross(impulse) / dt;
  }
}

}  // namespace hydrolink::coupling
