// Triangle surfaces of collision shapes, for drawing bodies next to the fluid (io/bodies_vtk).
// Every finite shape becomes a closed surface in its own frame, triangles counter-clockwise seen
// from outside, vertices on the analytic surface.
#pragma once

#include "hydrolink/scene/world_config.hpp"

namespace hydrolink::boundary {

// At most this many triangles per shape: the edge length is raised until the mesh fits.
inline constexpr long kMaxShapeTriangles = 20000;

// The surface of a finite shape with edges no longer than `max_edge`, unless that would take
// more than kMaxShapeTriangles; circles get at least 12 segments. Throws std::invalid_argument
// for a plane (infinite: see triangulate_plane) and for max_edge <= 0.
scene::TriangleMesh triangulate(const scene::Shape &shape, double max_edge);

// Two triangles: the square of side 2 half_size of the plane, centred on the origin, facing
// along plane.normal. Not closed.
scene::TriangleMesh triangulate_plane(const scene::Plane &plane, double half_size);

}  // namespace hydrolink::boundary
