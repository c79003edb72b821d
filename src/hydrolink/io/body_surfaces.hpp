// The collision surfaces of every model, triangulated once and placed where the models are: the
// bodies of the output frames (io/frame_writer) and of the live viewer (view/live_view).
#pragma once

#include "hydrolink/io/frames.hpp"
#include "hydrolink/rigid/link_state.hpp"
#include "hydrolink/scene/world_config.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace hydrolink::io {

// One surface: `mesh` (in its own frame, not owned) placed at `pose` in the world.
struct SurfacePart {
  const scene::TriangleMesh *mesh;
  scene::Pose pose;
  std::int32_t body;  // given to each of the part's triangles
};

// All parts in one frame, their vertices numbered part after part.
SurfaceFrame place_surfaces(std::span<const SurfacePart> parts, double time);

class BodySurfaces {
 public:
  // Triangles a few per particle diameter: enough to see the shapes, small next to the fluid.
  // Planes are infinite: drawn as a square reaching well past the fluid.
  explicit BodySurfaces(const scene::WorldConfig &config);

  bool empty() const { return surfaces_.empty(); }
  // `links`: the moving links' states, in WorldConfig::links order. Body 0 is every static
  // model, k + 1 moving link k.
  SurfaceFrame place(std::span<const rigid::LinkState> links, double time) const;

 private:
  struct Surface {
    scene::TriangleMesh mesh;
    scene::Pose pose;  // in the world (static) or in its link's frame
    int link;          // -1: static
  };
  std::vector<Surface> surfaces_;
};

}  // namespace hydrolink::io
