// The boundary operations of sampling.hpp for triangle meshes, in the mesh's own frame:
// surface sampling into boundary particles (Akinci et al. 2012), erosion (each vertex placed on
// its triangles' moved planes, as dual contouring places vertices) and signed distances
// (closest triangle from a bounding-volume hierarchy; sign from angle-weighted pseudonormals,
// Baerentzen and Aanaes 2005, "Signed distance computation using the angle weighted
// pseudonormal", exact for closed meshes however close the point is to an edge or corner).
#pragma once

#include "hydrolink/scene/world_config.hpp"

#include <Eigen/Geometry>

#include <cstdint>
#include <limits>
#include <vector>

namespace hydrolink::boundary {


// Points on the surface about `spacing` apart: each vertex once, each edge's interior once
// (ceil(length / spacing) intervals), and in each triangle rows parallel to its longest edge,
// at most `spacing` apart, with points at most `spacing` apart. Points closer than half a
// spacing to one already placed, in that order, are left out: rows meet edges, and triangles
// may be smaller than the spacing. Where they are, the vertices left set the density, up to
// about 3 points per spacing^2 instead of 1.
std::vector<Vec3> sample_mesh_surface(const scene::TriangleMesh &mesh, double spacing);

// The surface moved inward by `depth`, vertex by vertex, with the triangles kept: each vertex
// goes to the point nearest to all its triangles' planes moved inward by depth (least squares,
// weighted by the triangles' angles at the vertex). That is exact for flat faces and wherever
// at most three planes meet at a vertex: box-like edges and corners, convex or concave, come
// out as the polyhedron offset face by face. Elsewhere (curved regions, other corners) it is
// approximate, and no vertex moves more than 4 depth. Parts thinner than 2 depth turn inside
// out: nothing clamps them as erode() clamps the other shapes at zero.
scene::TriangleMesh erode_mesh(const scene::TriangleMesh &mesh, double depth);

// Signed distances to a closed, outward-oriented mesh (see TriangleMesh). Construction copies
// the triangles into a bounding-volume hierarchy, O(T log T); a query then costs about
// O(log T), so build one per mesh and query it for every particle (queries are const and may
// run in parallel).
class MeshDistance {
 public:
  // Throws std::invalid_argument if the mesh has no triangle with an area.
  explicit MeshDistance(const scene::TriangleMesh &mesh);

  // Distance from p to the nearest triangle (exact point-triangle distance), negative inside.
  // A point farther than max_distance from the mesh's bounding box gets its distance to the
  // box instead: at least max_distance, found without looking at any triangle.
  double operator()(const Vec3 &p,
                    double max_distance = std::numeric_limits<double>::infinity()) const;

  const Eigen::AlignedBox3d &bounding_box() const { return nodes_.front().box; }

 private:
  struct Triangle {
    Vec3 corner[3];
    // Pseudonormals of its features: the face, edges k -> k+1 (sum of the normals of the
    // triangles on it) and corners (angle-weighted sum over the triangles around them).
    Vec3 face_normal;
    Vec3 edge_normal[3];
    Vec3 corner_normal[3];
  };
  struct Node {
    Eigen::AlignedBox3d box;
    std::uint32_t begin, end;  // triangles_ range
    std::uint32_t right;       // second child; 0 for a leaf (the first child is the next node)
  };
  struct Closest {
    double squared_distance;
    Vec3 point, normal;
  };

  std::uint32_t build(std::uint32_t begin, std::uint32_t end);
  Closest closest(const Vec3 &p) const;
  void visit(const Triangle &t, const Vec3 &p, Closest &best) const;

  std::vector<Triangle> triangles_;
  std::vector<Node> nodes_;
};

}  // namespace hydrolink::boundary
