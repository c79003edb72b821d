#include "hydrolink/boundary/solid_contact.hpp"

namespace hydrolink::boundary {

WallContact::WallContact(const std::vector<scene::Collision> &walls, double particle_radius)
    : radius_(particle_radius) {
  for (const scene::Collision &c : walls)
    walls_.push_back({ShapeDistance(c.shape), c.pose.inverse()});
}

std::optional<sph::ElasticSolids::WallTouch> WallContact::nearest(const Vec3 &x,
                                                                  double reach) const {
  std::optional<sph::ElasticSolids::WallTouch> best;
  for (const Wall &w : walls_) {
    const Vec3 p = w.to_local * x;
    const double phi = w.distance(p, 2.0 * reach);
    if (!(phi < reach) || (best && phi >= best->distance)) continue;
    // The outward normal: the distance's gradient, by central differences far below the
    // particle's size (the distance is exact, and smooth away from edges and corners).
    const double h = 1e-3 * radius_;
    Vec3 gradient;
    for (int k = 0; k < 3; ++k) {
      const Vec3 step = h * Vec3::Unit(k);
      gradient[k] = w.distance(p + step, 2.0 * reach) - w.distance(p - step, 2.0 * reach);
    }
    if (!(gradient.squaredNorm() > 0.0)) continue;
    best =
        sph::ElasticSolids::WallTouch{phi, w.to_local.linear().transpose() * gradient.normalized()};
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
    const Vec3 &v = solids.v()[i];
    const auto touch = nearest(solids.x()[i], 2.0 * radius_ + v.norm() * dt);
    if (!touch) continue;
    const double approach = -v.dot(touch->normal);
    if (approach * dt > kApproach * radius_) dt = kApproach * radius_ / approach;
  }
  return dt;
}

sph::ElasticSolids::Walls WallContact::walls() const {
  if (walls_.empty()) return {};
  return [this](const Vec3 &x, double reach) { return nearest(x, reach); };
}

}  // namespace hydrolink::boundary
