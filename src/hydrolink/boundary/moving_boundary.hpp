// Boundary particles of the links of moving models: sampled once on each link's collision
// shapes in the link frame (Akinci volumes computed within the link), then placed rigidly at
// every exchange, each with its link's rigid velocity v + w x (x_b - c).
#pragma once

#include "hydrolink/rigid/link_state.hpp"
#include "hydrolink/scene/world_config.hpp"
#include "hydrolink/sph/cell_grid.hpp"
#include "hydrolink/sph/kernel.hpp"
#include "hydrolink/sph/sink.hpp"

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace hydrolink::boundary {


class MovingBoundary {
 public:
  MovingBoundary(const std::vector<scene::Link> &links, double particle_diameter, double spacing,
                 const sph::AnyKernel &kernel);

  // Moves every link's particles to its pose, sorted by cell and indexed in grid(). Below the
  // escape floor (if any) by more than a kernel support no fluid is within reach, so a particle
  // there that moves down (a link fallen off the world) does not count in max_speed().
  void place(std::span<const rigid::LinkState> motion,
             const std::optional<sph::EscapeFloor> &floor);

  std::span<const Vec3f> x() const { return x_; }
  std::span<const Vec3f> velocity() const { return velocity_; }
  std::span<const float> volume() const { return volume_; }
  std::span<const std::uint16_t> link() const { return link_; }  // index into the links
  const sph::CellGrid &grid() const { return grid_; }
  std::size_t size() const { return local_x_.size(); }
  std::size_t count_of(std::size_t link) const { return count_[link]; }
  std::size_t link_count() const { return count_.size(); }
  float max_speed() const { return max_speed_; }

 private:
  sph::CellGrid grid_;
  std::vector<Vec3f> local_x_;  // link frame, grouped by link
  std::vector<float> local_volume_;
  std::vector<std::uint16_t> local_link_;
  std::vector<std::size_t> count_;
  std::vector<Vec3f> world_x_;  // scratch of place(), in local order
  std::vector<Vec3f> x_, velocity_;
  std::vector<float> volume_;
  std::vector<std::uint16_t> link_;
  float max_speed_ = 0.0f;
};

}  // namespace hydrolink::boundary
