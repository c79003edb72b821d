// Reading mesh collision shapes (STL, OBJ, COLLADA) with ign-common's MeshManager, the loader
// gz-physics also uses, into the closed, outward-facing TriangleMesh the fluid boundary needs:
// submeshes merged, SDF's <scale> applied, duplicate vertices welded, the surface checked.
#pragma once

#include "hydrolink/scene/world_config.hpp"

#include <memory>
#include <string>

namespace ignition::common {
class Mesh;
}

namespace hydrolink::scene {

// The file as ign-common loaded it: unscaled, owned by the process-wide MeshManager, which
// caches it by absolute path until the process ends. `path` is a plain file path; URIs are
// resolved by the caller. Throws InputError ("PATH: reason") for a missing file, an extension
// ign-common does not read (it reads .stl, .obj and .dae) or a file it fails to parse.
const ignition::common::Mesh &load_common_mesh(const std::string &path);

// The file's triangles, every submesh merged, each vertex scaled per axis (SDF <scale>), with
// vertices at identical coordinates welded into one. Throws InputError ("PATH: reason") as
// load_common_mesh() does, and when the mesh has no triangles or does not enclose a volume:
// an edge not shared by exactly two triangles, triangles oriented inconsistently or a zero
// volume. A mesh that faces inward throughout (as after a negative scale) is turned outward.
std::shared_ptr<const TriangleMesh> read_mesh_file(const std::string &path, const Vec3 &scale);

// The file a mesh <uri> names: file:// and plain paths relative to the SDF file that names them,
// model:// through sdformat's URI paths (SDF_PATH). Empty when not found.
std::string resolve_mesh_uri(const std::string &uri, const std::string &sdf_file);

}  // namespace hydrolink::scene
