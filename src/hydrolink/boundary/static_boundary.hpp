// The boundary particles of every static collision: sampled once for finite shapes, tile by
// tile for infinite planes as the fluid reaches new parts of them. Holds positions, Akinci
// volumes and the cell grid the neighbour search queries.
#pragma once

#include "hydrolink/boundary/sampling.hpp"
#include "hydrolink/scene/world_config.hpp"
#include "hydrolink/sph/cell_grid.hpp"
#include "hydrolink/sph/kernel.hpp"

#include <cstdint>
#include <set>
#include <span>
#include <tuple>
#include <vector>

namespace hydrolink::boundary {


class StaticBoundary {
 public:
  // spacing: distance between boundary particles; kernel: the fluid's, whose support is also
  // the grid's cell size. Particles are placed wall_offset() below each collision surface.
  StaticBoundary(const std::vector<scene::Collision> &collisions, double particle_diameter,
                 double spacing, const sph::AnyKernel &kernel);

  // Samples the plane tiles that fluid particles are close to and, if any were added,
  // recomputes volumes and the grid. Returns whether particles were added.
  bool extend_planes(std::span<const Vec3f> fluid_x);

  std::span<const Vec3f> x() const { return x_; }
  std::span<const float> volume() const { return volume_; }
  const sph::CellGrid &grid() const { return grid_; }
  std::size_t size() const { return x_.size(); }
  double spacing() const { return spacing_; }
  double offset() const { return offset_; }
  // Boundary particles of collision k (planes: sampled so far).
  std::size_t count_of(std::size_t collision) const { return count_[collision]; }

  // What plane sampling has changed since construction, in the order the arrays hold it, so
  // that a restored boundary is bit for bit the one saved (checkpoints).
  using Tile = std::pair<std::int64_t, std::int64_t>;
  struct State {
    std::vector<Vec3f> x;
    std::vector<float> volume;
    std::vector<std::size_t> count;
    std::vector<std::vector<Tile>> sampled;  // per plane
  };
  State state() const;
  // Throws std::invalid_argument when the state is not of this boundary's collisions.
  void restore(State state);

 private:
  struct PlaneTiles {
    std::size_t collision;
    Vec3f origin, normal, u, v;  // world frame; u, v span the plane
    std::set<Tile> sampled;
  };
  // The surface a finite collision's particles lie on: the shape eroded by the offset.
  struct Layer {
    std::shared_ptr<const scene::Shape> shape;  // in the collision frame
    ShapeDistance distance;
    Eigen::Isometry3d to_local;
    double volume_scale;  // sheet_volume_scale(): 1 unless the erosion collapsed a thin box
  };
  void add_tile(PlaneTiles &plane, std::int64_t tu, std::int64_t tv);
  void rebuild();  // sorts by cell, recomputes Akinci volumes, indexes the grid
  // Outward unit normal of the layer each particle lies on (zero where it has none).
  std::vector<Vec3f> normals() const;
  // Scales the volumes of the particles on collapsed sheets (Layer::volume_scale).
  void scale_sheet_volumes();

  double spacing_, offset_;
  sph::AnyKernel kernel_;
  sph::CellGrid grid_;
  std::vector<PlaneTiles> planes_;
  std::vector<Layer> layers_;
  std::vector<Vec3f> x_;
  std::vector<float> volume_;
  std::vector<std::size_t> count_;
};

// Akinci et al. 2012, eq. (4): V_b = 1 / sum_k W(x_b - x_k) over the boundary neighbours k of b
// (b included). Points must be indexed in `grid`. With `normals` (one per point, outward), a
// neighbour on a surface facing the other way (n_b . n_k < -1/2: the far side of a wall thinner
// than the kernel support) does not count: it is no boundary the fluid at b's side touches, and
// counting it would leave that side reading light (-4 % for a 2 cm wall at r = 5 mm).
std::vector<float> boundary_volumes(std::span<const Vec3f> x, const sph::CellGrid &grid,
                                    const sph::AnyKernel &kernel,
                                    std::span<const Vec3f> normals = {});

}  // namespace hydrolink::boundary
