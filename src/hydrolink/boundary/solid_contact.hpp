// The static walls as distance queries: the elastic solids' contact with them, and the
// divergence watch's test for particles gone through them (driver/divergence_watch.hpp).
//
// Elastic solids against the static walls and the moving links' collisions. A solid's surface
// lies a particle radius beyond its outer particles (they fill its shapes on the lattice as
// fluid particles do), so the solids' step keeps each free particle a radius from the walls
// (sph::ElasticSolids::Walls): this tells it the nearest wall, its outward normal and its
// velocity there. Static walls take the contacts' impulses without moving; a link takes them as
// a wrench, constant over the exchange as the fluid's (Newton's third law). A solid does not
// touch the links that carry it. Friction acts in the solids' solve (sph/elastic/
// elastic_solids.hpp), against static walls and links alike, with the smaller of the solid's
// <friction> and the collision's <surface><friction><ode><mu> (1 unless given), as DART
// combines two surfaces' coefficients.
#pragma once

#include "hydrolink/boundary/sampling.hpp"
#include "hydrolink/rigid/link_state.hpp"
#include "hydrolink/scene/world_config.hpp"
#include "hydrolink/sph/elastic/elastic_solids.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace hydrolink::boundary {

class WallContact {
 public:
  WallContact() = default;  // no wall
  // `walls`: poses in world coordinates; they must outlive this (ShapeDistance keeps a pointer
  // to each shape).
  WallContact(const std::vector<scene::Collision> &walls, double particle_radius);
  // The static walls and the links' collisions, which move with the links (move()). `carriers`:
  // (solid, link) for each link that carries part of a solid. `links` must outlive this.
  struct Carrier {
    std::uint32_t solid, link;
  };
  WallContact(const std::vector<scene::Collision> &walls, const std::vector<scene::Link> &links,
              std::vector<Carrier> carriers, double particle_radius);

  // Puts the links' collisions where `links` (one per link, in order) has them now.
  void move(const std::vector<rigid::LinkState> &links);
  // The links as the solids' step takes them (sph::ElasticSolids::Mover, one per link): with
  // the masses and inertias of `links` (as the rigid engine has them), where move() put them,
  // under their weight, `wrenches` and `joints` (one per link each, or none) over dt.
  std::vector<sph::ElasticSolids::Mover> movers(const std::vector<scene::Link> &links,
                                                const Vec3 &gravity,
                                                const std::vector<rigid::Wrench> &wrenches,
                                                const std::vector<rigid::Wrench> &joints,
                                                double dt) const;
  // Adds to `wrenches` (one per link) the opposite of what the links' collisions gave the
  // solids' particles over their last step of dt, about each link's centre of mass.
  void add_reactions(const sph::ElasticSolids &solids, double dt,
                     std::vector<rigid::Wrench> &wrenches) const;

  bool empty() const { return walls_.empty(); }
  std::size_t size() const { return walls_.size(); }
  // The wall nearest to x that solid `solid` touches, if one is within `reach` of it.
  std::optional<sph::ElasticSolids::WallTouch> nearest(const Vec3 &x, double reach,
                                                       std::uint32_t solid) const;
  // The first wall (in the order of the collisions given) that x lies more than `depth`
  // inside, or size().
  std::size_t first_holding(const Vec3 &x, double depth) const;
  // How deep x lies inside wall k, m (negative outside).
  double depth(std::size_t k, const Vec3 &x) const;
  // The longest step, at most max_dt, over which no free particle of `solids` approaching a
  // wall (moving or not) comes nearer to it by more than kApproach radii. The solids' step finds
  // contacts at its start (and lands the particles that would end it in a wall): a particle that
  // reaches a wall early in a long step stops there all at once, and in a stiff solid that sudden
  // stop set off vibrations that grew (a 1e8 Pa ball dropped 9 cm bounced higher each time at 2.4
  // ms steps, and landed at 1 ms).
  double approach_time_step(const sph::ElasticSolids &solids, double max_dt) const;
  static constexpr double kApproach = 0.25;
  // nearest() for the solids' step; empty without walls.
  sph::ElasticSolids::Walls walls() const;

 private:
  static constexpr std::uint32_t kStatic = sph::ElasticSolids::kNone;
  struct Wall {
    ShapeDistance distance;
    scene::Pose to_local;  // from the world, now
    double friction;       // the collision's <surface><friction><ode><mu>
    std::uint32_t link = kStatic;
    scene::Pose on_link = scene::Pose::Identity();  // the collision's pose in its link's frame
  };
  bool touches(const Wall &w, std::uint32_t solid) const;
  // A bound on the speed of the links' surfaces within `reach` of x (zero without links).
  double surface_speed(const Vec3 &x, double reach) const;

  std::vector<Wall> walls_;
  std::vector<Carrier> carriers_;
  std::vector<rigid::LinkState> links_;  // now
  double radius_ = 0.0;
};

}  // namespace hydrolink::boundary
