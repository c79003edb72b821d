// Surface sampling of collision shapes into boundary particles (Akinci et al. 2012,
// "Versatile rigid-fluid coupling for incompressible SPH", Sec. 3: a single layer of particles
// on the surface; their volumes come from boundary_volumes()). Planes are infinite and are
// sampled tile by tile where the fluid reaches them: see PlaneTiles.
#pragma once

#include "hydrolink/boundary/mesh_shape.hpp"
#include "hydrolink/scene/world_config.hpp"
#include "hydrolink/sph/kernel.hpp"

#include <limits>
#include <memory>
#include <vector>

namespace hydrolink::boundary {


// Points on the surface of a finite shape, in its own frame, at most about `spacing` apart.
std::vector<Vec3> sample_surface(const scene::Shape &shape, double spacing);

// The shape shrunk by `depth` on every side (a sphere of radius R becomes one of radius
// R - depth; nothing shrinks below zero; a thin box collapses to a sheet, below). Planes come
// back unchanged: moving one is a change of its pose, done by the caller.
scene::Shape erode(const scene::Shape &shape, double depth);

// A box axis that erosion would leave thinner than `depth` collapses to the box's mid-plane: one
// sheet of particles instead of two layers so close that the fluid beside either face would have
// both within its support and read heavy (docs/reliability.md, "Thin walls"). The sheet lies half
// the wall's thickness below each face instead of `depth`; this is the factor on its particles'
// Akinci volumes that makes the fluid at rest beside it read what it reads beside a thicker wall
// (layer_weight() at the two distances). 1 for shapes that do not collapse.
double sheet_volume_scale(const scene::Shape &shape, double depth, const sph::AnyKernel &kernel,
                          double diameter, double spacing);

// Signed distance from a point in the shape's frame to its surface, negative inside. Exact
// for all shapes but the ellipsoid, where it is a first-order estimate with the right sign.
// Built once per shape: a mesh's bounding-volume hierarchy is made here.
class ShapeDistance {
 public:
  explicit ShapeDistance(const scene::Shape &shape);
  // Beyond max_distance, meshes may return any value >= max_distance (see MeshDistance).
  double operator()(const Vec3 &p,
                    double max_distance = std::numeric_limits<double>::infinity()) const;

 private:
  const scene::Shape *shape_;
  std::shared_ptr<const MeshDistance> mesh_;
};

// One query; build a ShapeDistance for many.
double signed_distance(const scene::Shape &shape, const Vec3 &p);

}  // namespace hydrolink::boundary
