#include "hydrolink/boundary/static_boundary.hpp"

#include "hydrolink/boundary/sampling.hpp"
#include "hydrolink/boundary/wall_offset.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

namespace hydrolink::boundary {
namespace {

// A tile is a square of kTilePoints x kTilePoints boundary particles.
constexpr int kTilePoints = 16;

}  // namespace

std::vector<float> boundary_volumes(std::span<const Vec3f> x, const sph::CellGrid &grid,
                                    const sph::AnyKernel &kernel, std::span<const Vec3f> normals) {
  std::vector<float> volume(x.size());
  const bool oriented = !normals.empty();
  std::visit(
      [&](const auto &k) {
        const float h2 = k.support() * k.support();
#pragma omp parallel for schedule(static)
        for (std::size_t b = 0; b < x.size(); ++b) {
          const sph::CellCoord c = grid.cell_of(x[b]);
          float sum = 0.0f;
          for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
              for (int dx = -1; dx <= 1; ++dx) {
                const sph::IndexRange r = grid.find({c.x + dx, c.y + dy, c.z + dz});
                for (std::uint32_t j = r.begin; j < r.end; ++j) {
                  if (oriented && normals[b].dot(normals[j]) < -0.5f) continue;
                  const float d2 = (x[b] - x[j]).squaredNorm();
                  if (d2 < h2) sum += k.value(std::sqrt(d2));
                }
              }
          volume[b] = 1.0f / sum;  // sum >= W(0) > 0: b is its own neighbour
        }
      },
      kernel);
  return volume;
}

StaticBoundary::StaticBoundary(const std::vector<scene::Collision> &collisions,
                               double particle_diameter, double spacing,
                               const sph::AnyKernel &kernel)
    : spacing_(spacing),
      offset_(wall_offset(kernel, particle_diameter, spacing)),
      kernel_(kernel),
      grid_(sph::support(kernel), /*neighbourhoods=*/true),
      count_(collisions.size(), 0) {
  for (std::size_t k = 0; k < collisions.size(); ++k) {
    const scene::Collision &c = collisions[k];
    if (const auto *plane = std::get_if<scene::Plane>(&c.shape)) {
      const Vec3 n = c.pose.linear() * plane->normal.normalized();
      const Vec3 u = n.unitOrthogonal(), v = n.cross(u);
      const Vec3 origin = c.pose.translation() - offset_ * n;
      planes_.push_back(
          {k, origin.cast<float>(), n.cast<float>(), u.cast<float>(), v.cast<float>(), {}});
      continue;
    }
    auto layer = std::make_shared<const scene::Shape>(erode(c.shape, offset_));
    for (const Vec3 &p : sample_surface(*layer, spacing)) {
      x_.push_back((c.pose * p).cast<float>());
      ++count_[k];
    }
    layers_.push_back({layer, ShapeDistance(*layer), c.pose.inverse(),
                       sheet_volume_scale(c.shape, offset_, kernel, particle_diameter, spacing)});
  }
  rebuild();
}

std::vector<Vec3f> StaticBoundary::normals() const {
  std::vector<Vec3f> n(x_.size(), Vec3f::Zero());
  const double h = 1e-3 * spacing_;  // central differences of the layer's signed distance
#pragma omp parallel for schedule(static)
  for (std::size_t b = 0; b < x_.size(); ++b) {
    const Vec3 x = x_[b].cast<double>();
    double nearest = std::numeric_limits<double>::infinity();
    for (const PlaneTiles &plane : planes_) {
      const double d = std::abs(plane.normal.cast<double>().dot(x - plane.origin.cast<double>()));
      if (d < nearest) nearest = d, n[b] = plane.normal;
    }
    for (const Layer &layer : layers_) {
      const Vec3 p = layer.to_local * x;
      const double d = std::abs(layer.distance(p, nearest + h));
      if (!(d < nearest)) continue;
      nearest = d;
      Vec3 g;
      for (int a = 0; a < 3; ++a) {
        const Vec3 e = h * Vec3::Unit(a);
        g[a] = layer.distance(p + e) - layer.distance(p - e);
      }
      // |g| is 2 h on a face; on a sheet (a collapsed wall, both sides at once) it is round-off,
      // and the sheet has no normal.
      const Vec3 world = layer.to_local.linear().transpose() * g;
      n[b] = world.norm() > h ? Vec3f(world.normalized().cast<float>()) : Vec3f::Zero();
    }
  }
  return n;
}

void StaticBoundary::add_tile(PlaneTiles &plane, std::int64_t tu, std::int64_t tv) {
  const auto s = static_cast<float>(spacing_);
  for (int i = 0; i < kTilePoints; ++i)
    for (int j = 0; j < kTilePoints; ++j) {
      const float a = s * static_cast<float>(tu * kTilePoints + i);
      const float b = s * static_cast<float>(tv * kTilePoints + j);
      x_.push_back(plane.origin + a * plane.u + b * plane.v);
    }
  count_[plane.collision] += kTilePoints * kTilePoints;
}

bool StaticBoundary::extend_planes(std::span<const Vec3f> fluid_x) {
  // A particle within `reach` of a plane needs the plane sampled within `reach` around it;
  // two supports leave room for the motion of a step (CFL keeps it under a particle diameter).
  const float reach = 2.0f * grid_.cell_size();
  const float tile = static_cast<float>(spacing_) * kTilePoints;
  bool added = false;
  for (PlaneTiles &plane : planes_) {
    std::set<std::pair<std::int64_t, std::int64_t>> wanted;
    auto tile_of = [&](float a) { return static_cast<std::int64_t>(std::floor(a / tile)); };
    std::array<std::int64_t, 4> last{1, 0, 1, 0};  // empty window
    for (const Vec3f &p : fluid_x) {
      const Vec3f d = p - plane.origin;
      if (!(std::abs(plane.normal.dot(d)) <= reach)) continue;  // far (or not a number)
      const float a = plane.u.dot(d), b = plane.v.dot(d);
      const std::array<std::int64_t, 4> window{tile_of(a - reach), tile_of(a + reach),
                                               tile_of(b - reach), tile_of(b + reach)};
      if (window == last) continue;  // neighbouring particles mostly share their window
      last = window;
      for (std::int64_t tu = window[0]; tu <= window[1]; ++tu)
        for (std::int64_t tv = window[2]; tv <= window[3]; ++tv)
          if (!plane.sampled.contains({tu, tv})) wanted.insert({tu, tv});
    }
    for (const auto &[tu, tv] : wanted) {
      add_tile(plane, tu, tv);
      plane.sampled.insert({tu, tv});
      added = true;
    }
  }
  if (added) rebuild();
  return added;
}

StaticBoundary::State StaticBoundary::state() const {
  State s{x_, volume_, count_, {}};
  for (const PlaneTiles &p : planes_) s.sampled.emplace_back(p.sampled.begin(), p.sampled.end());
  return s;
}

void StaticBoundary::restore(State s) {
  if (s.count.size() != count_.size() || s.sampled.size() != planes_.size() ||
      s.x.size() != s.volume.size())
    throw std::invalid_argument("the saved boundary is not of this world's collisions");
  x_ = std::move(s.x);
  volume_ = std::move(s.volume);
  count_ = std::move(s.count);
  for (std::size_t k = 0; k < planes_.size(); ++k)
    planes_[k].sampled = std::set<Tile>(s.sampled[k].begin(), s.sampled[k].end());
  grid_.index(x_);  // x_ is in the order the grid sorted it into when it was saved
}

void StaticBoundary::rebuild() {
  const std::vector<std::uint32_t> order = grid_.sort_order(x_);
  std::vector<Vec3f> x(x_.size());
  for (std::size_t i = 0; i < order.size(); ++i) x[i] = x_[order[i]];
  x_.swap(x);
  grid_.index(x_);
  volume_ = boundary_volumes(x_, grid_, kernel_, normals());
  scale_sheet_volumes();
}

void StaticBoundary::scale_sheet_volumes() {
  for (const Layer &layer : layers_) {
    if (layer.volume_scale == 1.0) continue;
    const double on = 1e-3 * spacing_;
#pragma omp parallel for schedule(static)
    for (std::size_t b = 0; b < x_.size(); ++b)
      if (std::abs(layer.distance(layer.to_local * x_[b].cast<double>(), on)) < on)
        volume_[b] = static_cast<float>(volume_[b] * layer.volume_scale);
  }
}

}  // namespace hydrolink::boundary
