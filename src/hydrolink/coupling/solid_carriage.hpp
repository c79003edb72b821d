// Solid particles carried by moving links (a solid's <attach><link>): each keeps its place in
// its link's frame and moves with the link over a step. They become part of the link for the
// rigid engine (their masses join the link's mass, centre of mass and inertia, so the engine
// moves them with their inertia and weight), and what the solid's elastic forces and the fluid
// do to them goes to the link's wrench: the link feels the solid it wears (Newton's third law).
//
// The rigid engine takes that reaction as a force constant over the exchange: explicitly. To the
// link, the solid is a spring: the stiffness u^T K u of the solid against moving the carried
// particles by u, the link's unit translation or rotation (free particles held, which bounds
// what the implicit solve lets them yield). An explicit step of a mass m on a spring k is stable
// for sqrt(k / m) dt < 2; carried at 4 ms steps (sqrt(k / m) dt about 3), a rubber cube hanging
// from a 0.2 kg link flung it about at 1 m/s. So the step is bounded to sqrt(k / m) dt <= 1,
// with m the loaded link's mass for translations and its inertia about the axis for rotations.
#pragma once

#include "hydrolink/rigid/link_state.hpp"
#include "hydrolink/scene/world_config.hpp"
#include "hydrolink/sph/elastic/elastic_solids.hpp"

#include <cstdint>
#include <limits>
#include <vector>

namespace hydrolink::coupling {

class SolidCarriage {
 public:
  struct Carried {
    std::uint32_t particle;  // in the solids
    std::uint32_t link;      // into the links
    Vec3 local;              // its position in the link's frame
  };

  SolidCarriage() = default;  // nothing carried
  // `solids` before their first step, `links` at their initial poses.
  SolidCarriage(std::vector<Carried> carried, sph::ElasticSolids &solids,
                const std::vector<scene::Link> &links);

  // The links as the rigid engine must build them: with the carried particles' masses.
  const std::vector<scene::Link> &loaded_links() const { return loaded_; }

  bool empty() const { return carried_.empty(); }
  std::size_t size() const { return carried_.size(); }
  // The longest exchange the links take the reaction explicitly over, stably (s; infinite when
  // nothing is carried).
  double max_time_step() const { return max_time_step_; }

  // Puts each carried particle where its link (at `links`, the step's start) has it, moving with
  // the link's velocity there.
  void place(const std::vector<rigid::LinkState> &links, sph::ElasticSolids &solids) const;

  // Adds to `wrenches` (one per link) what the carried particles gave their links over the
  // solids' last step of dt (sph::ElasticSolids::held_impulse), as constant wrenches about each
  // link's centre of mass.
  void add_reactions(const sph::ElasticSolids &solids, const std::vector<rigid::LinkState> &links,
                     double dt, std::vector<rigid::Wrench> &wrenches) const;

 private:
  std::vector<Carried> carried_;  // in particle order
  std::vector<scene::Link> loaded_;
  double max_time_step_ = std::numeric_limits<double>::infinity();
};

}  // namespace hydrolink::coupling
