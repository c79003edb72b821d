#include "hydrolink/boundary/solid_contact.hpp"

#include <algorithm>

namespace hydrolink::boundary {

WallContact::WallContact(const std::vector<scene::Collision> &walls, double particle_radius)
    : radius_(particle_radius) {
  for (const scene::Collision &c : walls)
    walls_.push_back({ShapeDistance(c.shape), c.pose.inverse(), c.surface.mu});
}

WallContact::WallContact(const std::vector<scene::Collision> &walls,
                         const std::vector<scene::Link> &links, std::vector<Carrier> carriers,
                         double particle_radius)
    : WallContact(walls, particle_radius) {
  carriers_ = std::move(carriers);
  links_.resize(links.size());
  for (std::uint32_t l = 0; l < links.size(); ++l) {
    links_[l].pose = links[l].pose;
    links_[l].center_of_mass = links[l].pose * links[l].center_of_mass;
    for (const scene::Collision &c : links[l].collisions)
      walls_.push_back(
          {ShapeDistance(c.shape), (links[l].pose * c.pose).inverse(), c.surface.mu, l, c.pose});
  }
}

void WallContact::move(const std::vector<rigid::LinkState> &links) {
  links_ = links;
  for (Wall &w : walls_)
    if (w.link != kStatic) w.to_local = (links_[w.link].pose * w.on_link).inverse();
}

bool WallContact::touches(const Wall &w, std::uint32_t solid) const {
  return w.link == kStatic || std::none_of(carriers_.begin(), carriers_.end(), [&](Carrier c) {
           return c.solid == solid && c.link == w.link;
         });
}

std::optional<sph::ElasticSolids::WallTouch> WallContact::nearest(const Vec3 &x, double reach,
                                                                  std::uint32_t solid) const {
  std::optional<sph::ElasticSolids::WallTouch> best;
  for (std::uint32_t k = 0; k < walls_.size(); ++k) {
    const Wall &w = walls_[k];
    if (!touches(w, solid)) continue;
    const Vec3 p = w.to_local * x;
    const double phi = w.distance(p, 2.0 * reach);
    if (!(phi < reach) || (best && phi >= best->distance)) continue;
    // The outward normal: the distance's gradient, by central differences far below the
    // particle's size (the distance is exact, and smooth away from edges and corners).
    const double h = 1e-3 * radius_;
    Vec3 gradient;
    for (int d = 0; d < 3; ++d) {
      const Vec3 step = h * Vec3::Unit(d);
      gradient[d] = w.distance(p + step, 2.0 * reach) - w.distance(p - step, 2.0 * reach);
    }
    if (!(gradient.squaredNorm() > 0.0)) continue;
    const Vec3 normal = w.to_local.linear().transpose() * gradient.normalized();
    Vec3 velocity = Vec3::Zero();
    if (w.link != kStatic) {
      const rigid::LinkState &l = links_[w.link];
      velocity = l.linear_velocity + l.angular_velocity.cross(x - phi * normal - l.center_of_mass);
    }
    best = sph::ElasticSolids::WallTouch{phi, normal, velocity, k, w.link, w.friction};
  }
  return best;
}

std::size_t WallContact::first_holding(const Vec3 &x, double depth) const {
  std::size_t k = 0;
  while (k < walls_.size() && !(walls_[k].distance(walls_[k].to_local * x, depth) < -depth)) ++k;
  return k;
}

double WallContact::depth(std::size_t k, const Vec3 &x) const {
  return -walls_[k].distance(walls_[k].to_local * x);
}

double WallContact::approach_time_step(const sph::ElasticSolids &solids, double max_dt) const {
  double dt = max_dt;
  if (walls_.empty()) return dt;
  for (std::size_t i = 0; i < solids.size(); ++i) {
    if (solids.held()[i]) continue;
    const Vec3 &x = solids.x()[i], &v = solids.v()[i];
    const double near = 2.0 * radius_;
    const double reach = near + (v.norm() + surface_speed(x, near)) * dt;
    const auto touch = nearest(x, reach, solids.body_of()[i]);
    if (!touch) continue;
    const double approach = -(v - touch->velocity).dot(touch->normal);
    if (approach * dt > kApproach * radius_) dt = kApproach * radius_ / approach;
  }
  return dt;
}

double WallContact::surface_speed(const Vec3 &x, double reach) const {
  double speed = 0.0;
  for (const rigid::LinkState &l : links_)
    speed = std::max(speed, l.linear_velocity.norm() + l.angular_velocity.norm() *
                                                           ((x - l.center_of_mass).norm() + reach));
  return speed;
}

sph::ElasticSolids::Walls WallContact::walls() const {
  if (walls_.empty()) return {};
  return
      [this](const Vec3 &x, double reach, std::uint32_t solid) { return nearest(x, reach, solid); };
}

std::vector<sph::ElasticSolids::Mover> WallContact::movers(
    const std::vector<scene::Link> &links, const Vec3 &gravity,
    const std::vector<rigid::Wrench> &wrenches, const std::vector<rigid::Wrench> &joints,
    double dt) const {
  std::vector<sph::ElasticSolids::Mover> out(links_.size());
  for (std::size_t l = 0; l < links_.size(); ++l) {
    const rigid::LinkState &state = links_[l];
    const Eigen::Matrix3d axes = state.pose.linear();
    rigid::Wrench other = wrenches[l];
    if (!joints.empty()) {
      other.force += joints[l].force;
      other.torque += joints[l].torque;
    }
    out[l] = {links[l].mass,          axes * links[l].inertia * axes.transpose(),
              state.center_of_mass,   state.linear_velocity,
              state.angular_velocity, dt * (links[l].mass * gravity + other.force),
              dt * other.torque};
  }
  return out;
}

void WallContact::add_reactions(const sph::ElasticSolids &solids, double dt,
                                std::vector<rigid::Wrench> &wrenches) const {
  for (const sph::ElasticSolids::WallImpulse &c : solids.wall_impulses()) {
    const std::uint32_t link = walls_[c.wall].link;
    if (link == kStatic) continue;
    const Vec3 force = -c.impulse / dt;
    wrenches[link].force += force;
    wrenches[link].torque += (c.point - links_[link].center_of_mass).cross(force);
  }
}

}  // namespace hydrolink::boundary
