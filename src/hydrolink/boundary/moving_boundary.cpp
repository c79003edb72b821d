#include "hydrolink/boundary/moving_boundary.hpp"

#include "hydrolink/boundary/sampling.hpp"
#include "hydrolink/boundary/static_boundary.hpp"
#include "hydrolink/boundary/wall_offset.hpp"

#include <algorithm>

namespace hydrolink::boundary {
namespace {

// Akinci volumes of one link's particles among themselves (the link is rigid, so once).
std::vector<float> link_volumes(std::span<const Vec3f> x, const sph::AnyKernel &kernel) {
  sph::CellGrid grid(sph::support(kernel));
  const std::vector<std::uint32_t> order = grid.sort_order(x);
  std::vector<Vec3f> sorted(x.size());
  for (std::size_t i = 0; i < order.size(); ++i) sorted[i] = x[order[i]];
  grid.index(sorted);
  const std::vector<float> v = boundary_volumes(sorted, grid, kernel);
  std::vector<float> volume(x.size());
  for (std::size_t i = 0; i < order.size(); ++i) volume[order[i]] = v[i];
  return volume;
}

}  // namespace

MovingBoundary::MovingBoundary(const std::vector<scene::Link> &links, double particle_diameter,
                               double spacing, const sph::AnyKernel &kernel)
    : grid_(sph::support(kernel)), count_(links.size(), 0) {
  const double offset = wall_offset(kernel, particle_diameter, spacing);
  for (std::size_t k = 0; k < links.size(); ++k) {
    const std::size_t first = local_x_.size();
    std::vector<double> scale;  // sheet_volume_scale() of each particle's collision
    for (const scene::Collision &c : links[k].collisions) {
      const double s = sheet_volume_scale(c.shape, offset, kernel, particle_diameter, spacing);
      for (const Vec3 &p : sample_surface(erode(c.shape, offset), spacing)) {
        local_x_.push_back((c.pose * p).cast<float>());
        scale.push_back(s);
      }
    }
    count_[k] = local_x_.size() - first;
    local_link_.resize(local_x_.size(), static_cast<std::uint16_t>(k));
    const std::vector<float> v =
        link_volumes(std::span<const Vec3f>(local_x_).subspan(first), kernel);
    for (std::size_t i = 0; i < v.size(); ++i)
      local_volume_.push_back(scale[i] == 1.0 ? v[i] : static_cast<float>(v[i] * scale[i]));
  }
}

void MovingBoundary::place(std::span<const rigid::LinkState> motion,
                           const std::optional<sph::EscapeFloor> &floor) {
  const std::size_t n = local_x_.size();
  const double reach = grid_.cell_size();  // the kernel's support
  world_x_.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    world_x_[i] = (motion[local_link_[i]].pose * local_x_[i].cast<double>()).cast<float>();
  const std::vector<std::uint32_t> &order = grid_.sort_order(world_x_);
  x_.resize(n), velocity_.resize(n), volume_.resize(n), link_.resize(n);
  max_speed_ = 0.0f;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t k = order[i];
    const rigid::LinkState &m = motion[local_link_[k]];
    x_[i] = world_x_[k];
    velocity_[i] = (m.linear_velocity +
                    m.angular_velocity.cross(world_x_[k].cast<double>() - m.center_of_mass))
                       .cast<float>();
    volume_[i] = local_volume_[k];
    link_[i] = local_link_[k];
    const bool gone = floor && floor->up.dot(x_[i].cast<double>()) < floor->height - reach &&
                      floor->up.dot(velocity_[i].cast<double>()) <= 0.0;
    if (!gone) max_speed_ = std::max(max_speed_, velocity_[i].norm());
  }
  grid_.index(x_);
}

}  // namespace hydrolink::boundary
