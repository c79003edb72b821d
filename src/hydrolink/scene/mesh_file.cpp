// Mesh files into boundary surfaces. ign-common's loaders repeat a vertex for every triangle
// (STL) or attribute combination (OBJ, COLLADA), so vertices are welded first; the surface is
// then accepted only if every edge joins exactly two triangles that run along it in opposite
// directions (a closed, consistently oriented surface), and the sign of its volume (divergence
// theorem) tells whether it faces outward.
#include "hydrolink/scene/mesh_file.hpp"

#include "hydrolink/input_error.hpp"

#include <fmt/format.h>
#include <tinyxml2.h>
#include <ignition/common/Mesh.hh>
#include <ignition/common/MeshManager.hh>
#include <ignition/common/SubMesh.hh>
#include <sdf/SDFImpl.hh>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <utility>

namespace hydrolink::scene {
namespace {

using Triangle = std::array<std::uint32_t, 3>;

[[noreturn]] void fail(const std::string &path, const std::string &reason) {
  throw InputError(fmt::format("{}: {}", path, reason));
}

std::string point(const Vec3 &v) { return fmt::format("({:g}, {:g}, {:g})", v.x(), v.y(), v.z()); }

// Welds vertices with identical coordinates only: files repeat a shared vertex bit for bit, and
// a tolerance would merge distinct vertices of small features.
class Welder {
 public:
  explicit Welder(TriangleMesh &mesh) : mesh_(mesh) {}

  std::uint32_t index(const Vec3 &v) {
    const auto [it, added] = indices_.try_emplace(
        {v.x(), v.y(), v.z()}, static_cast<std::uint32_t>(mesh_.vertices.size()));
    if (added) mesh_.vertices.push_back(v);
    return it->second;
  }

 private:
  using Key = std::array<double, 3>;
  struct Hash {
    std::size_t operator()(const Key &k) const {  // std::hash<double> equates 0 and -0
      const std::hash<double> h;
      return h(k[0]) ^ (h(k[1]) * 0x9e3779b97f4a7c15u) ^ (h(k[2]) * 0xc2b2ae3d27d4eb4fu);
    }
  };
  TriangleMesh &mesh_;
  std::unordered_map<Key, std::uint32_t, Hash> indices_;
};

Vec3 scaled_vertex(const ignition::common::SubMesh &sub, unsigned i, const Vec3 &scale,
                   const std::string &path) {
  const int index = sub.Index(i);
  if (index < 0 || static_cast<unsigned>(index) >= sub.VertexCount())
    fail(path, "a triangle refers to a vertex the file does not have");
  const auto v = sub.Vertex(static_cast<unsigned>(index));
  return Vec3(v.X(), v.Y(), v.Z()).cwiseProduct(scale);
}

TriangleMesh merge_submeshes(const ignition::common::Mesh &mesh, const Vec3 &scale,
                             const std::string &path) {
  TriangleMesh out;
  Welder welder(out);
  for (unsigned s = 0; s < mesh.SubMeshCount(); ++s) {
    const auto sub = mesh.SubMeshByIndex(s).lock();
    // Points and lines bound no volume; ign-common's loaders make no strips or fans.
    if (!sub || sub->SubMeshPrimitiveType() != ignition::common::SubMesh::TRIANGLES) continue;
    for (unsigned i = 0; i + 2 < sub->IndexCount(); i += 3) {
      Triangle t;
      for (unsigned k = 0; k < 3; ++k) t[k] = welder.index(scaled_vertex(*sub, i + k, scale, path));
      // A triangle welding collapsed has no area, and its edges would count as edges of their own.
      if (t[0] != t[1] && t[1] != t[2] && t[2] != t[0]) out.triangles.push_back(t);
    }
  }
  return out;
}

std::uint64_t edge_key(std::uint32_t from, std::uint32_t to) {
  return (static_cast<std::uint64_t>(from) << 32) | to;
}

// A closed, consistently oriented surface runs along each edge once in each direction.
void check_closed(const TriangleMesh &mesh, const std::string &path) {
  std::unordered_set<std::uint64_t> directed;
  for (const Triangle &t : mesh.triangles)
    for (int k = 0; k < 3; ++k)
      if (!directed.insert(edge_key(t[k], t[(k + 1) % 3])).second)
        fail(path,
             fmt::format("the edge {} - {} belongs to more than two triangles, or to two that "
                         "face opposite ways; a boundary must be one closed surface, "
                         "consistently oriented",
                         point(mesh.vertices[t[k]]), point(mesh.vertices[t[(k + 1) % 3]])));
  std::size_t open = 0;
  std::pair<std::uint32_t, std::uint32_t> example;
  for (const Triangle &t : mesh.triangles)
    for (int k = 0; k < 3; ++k)
      if (!directed.contains(edge_key(t[(k + 1) % 3], t[k])) && open++ == 0)
        example = {t[k], t[(k + 1) % 3]};
  if (open > 0)
    fail(path, fmt::format("not closed (watertight): {} edges belong to one triangle only, e.g. "
                           "{} - {}; a boundary must enclose a volume (vertices are welded only "
                           "where their coordinates are identical)",
                           open, point(mesh.vertices[example.first]),
                           point(mesh.vertices[example.second])));
}

// Divergence theorem, about the first vertex to keep the products small far from the origin.
double signed_volume(const TriangleMesh &mesh) {
  const Vec3 &o = mesh.vertices.front();
  double six_volume = 0.0;
  for (const Triangle &t : mesh.triangles)
    six_volume +=
        (mesh.vertices[t[0]] - o).dot((mesh.vertices[t[1]] - o).cross(mesh.vertices[t[2]] - o));
  return six_volume / 6.0;
}

// Turns an inward-facing surface (a negative scale, or a file written that way) outward.
void orient_outward(TriangleMesh &mesh, const std::string &path) {
  Eigen::AlignedBox3d box;
  for (const Vec3 &v : mesh.vertices) box.extend(v);
  const double volume = signed_volume(mesh);
  if (!(std::abs(volume) > 1e-12 * std::pow(box.diagonal().norm(), 3)))
    fail(path, "the surface encloses no volume");
  if (volume < 0.0)
    for (Triangle &t : mesh.triangles) std::swap(t[1], t[2]);
}

// ign-common's COLLADA loader goes on after a failed XML parse and reads what it expects
// without checking that it is there: a file that is not XML, or lacks the <COLLADA version>
// root or the <scene><instance_visual_scene url> it starts from, crashes it. Checked first.
// (Deeper in a well-formed file it still trusts elements, attributes and indices to be there:
// docs/reliability.md#fuzzing.)
void check_collada(const std::string &path) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS)
    fail(path, fmt::format("not a readable COLLADA (XML) file: {}", doc.ErrorStr()));
  const tinyxml2::XMLElement *root = doc.FirstChildElement("COLLADA");
  if (root == nullptr || root->Attribute("version") == nullptr)
    fail(path, "not a COLLADA file: no <COLLADA version=\"...\"> root element");
  const tinyxml2::XMLElement *scene = root->FirstChildElement("scene");
  const tinyxml2::XMLElement *instance =
      scene ? scene->FirstChildElement("instance_visual_scene") : nullptr;
  if (instance == nullptr || instance->Attribute("url") == nullptr)
    fail(path, "COLLADA file without <scene><instance_visual_scene url=\"...\">");
}

// ign-common's OBJ loader indexes the vertex, normal and texture coordinate arrays with a face's
// indices unchecked, and reads a normal (texture coordinate) for every face vertex once the file
// has any: a face naming a vertex the file does not have crashes it. Checked first, the way its
// tinyobjloader reads faces ("f v", "f v/t", "f v//n", "f v/t/n"; 1-based, negative: relative).
void check_obj(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  const std::string text{std::istreambuf_iterator<char>(in), {}};
  std::vector<std::string_view> lines;
  for (std::size_t at = 0; at <= text.size();) {
    const std::size_t end = std::min(text.find_first_of("\r\n", at), text.size());
    std::string_view line(text.data() + at, end - at);
    line = line.substr(0, line.find('\0'));  // where a C string ends
    const std::size_t start = line.find_first_not_of(" \t");
    lines.push_back(start == std::string_view::npos ? std::string_view() : line.substr(start));
    at = end + 1;
  }
  const auto kind = [](std::string_view line) {  // 0: v, 1: vt, 2: vn, 3: f, -1: other
    const auto is_space = [&](std::size_t k) {
      return line.size() > k && (line[k] == ' ' || line[k] == '\t');
    };
    if (line.starts_with("f") && is_space(1)) return 3;
    if (line.starts_with("vt") && is_space(2)) return 1;
    if (line.starts_with("vn") && is_space(2)) return 2;
    if (line.starts_with("v") && is_space(1)) return 0;
    return -1;
  };
  std::array<long, 3> total{}, so_far{};
  for (std::string_view line : lines)
    if (const int k = kind(line); k >= 0 && k < 3) ++total[k];
  static constexpr std::array<const char *, 3> names{"vertex", "texture coordinate", "normal"};
  static constexpr std::array<const char *, 3> plurals{"vertices", "texture coordinates",
                                                       "normals"};
  int number = 0;
  for (std::string_view line : lines) {
    ++number;
    const int k = kind(line);
    if (k >= 0 && k < 3) ++so_far[k];
    if (k != 3) continue;
    std::istringstream words{std::string(line.substr(2))};
    for (std::string word; words >> word;) {
      for (std::size_t a = 0; a < 3; ++a) {
        std::string_view field = word;
        for (std::size_t skip = 0; skip < a && !field.empty(); ++skip) {
          const std::size_t slash = field.find('/');
          field = slash == std::string_view::npos ? std::string_view() : field.substr(slash + 1);
        }
        field = field.substr(0, field.find('/'));
        const auto bad = [&](const std::string &why) {
          fail(path, fmt::format("line {}: face vertex '{}': {}", number, word, why));
        };
        if (field.empty()) {
          if (a == 0 || total[a] > 0)
            bad(fmt::format("no {} index (the file has {} {})", names[a], total[a], plurals[a]));
          continue;
        }
        long index = 0;
        const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), index);
        if (ec != std::errc() || end != field.data() + field.size() || index == 0 ||
            (index > 0 && index > total[a]) || (index < 0 && so_far[a] + index < 0))
          bad(fmt::format("{} index '{}' names none of the file's {} {}", names[a], field, total[a],
                          plurals[a]));
      }
    }
  }
}

}  // namespace

const ignition::common::Mesh &load_common_mesh(const std::string &path) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::is_regular_file(path, error)) fail(path, "no mesh file at this path");
  auto &manager = *ignition::common::MeshManager::Instance();
  if (!manager.IsValidFilename(path))
    fail(path, fmt::format("unsupported mesh format '{}' (ign-common reads .stl, .obj and .dae)",
                           fs::path(path).extension().string()));
  std::string extension = fs::path(path).extension().string();
  for (char &c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension == ".dae") check_collada(path);
  if (extension == ".obj") check_obj(path);
  // An absolute path keeps ign-common from searching its own resource paths, and gives each file
  // one cache entry however it is named.
  const ignition::common::Mesh *mesh = nullptr;
  try {
    mesh = manager.Load(fs::absolute(path).lexically_normal().string());
  } catch (const std::exception &e) {  // e.g. the COLLADA loader reading a missing attribute
    fail(path, fmt::format("ign-common could not read the mesh: {}", e.what()));
  }
  if (mesh == nullptr) fail(path, "ign-common could not read the mesh");
  return *mesh;
}

std::shared_ptr<const TriangleMesh> read_mesh_file(const std::string &path, const Vec3 &scale) {
  if (!scale.allFinite() || !(scale.array() != 0.0).all())
    fail(path, fmt::format("the scale {} must be finite and non-zero on every axis", point(scale)));
  auto mesh = std::make_shared<TriangleMesh>(merge_submeshes(load_common_mesh(path), scale, path));
  if (mesh->triangles.empty())
    fail(path, "no triangles (an empty mesh, or a file the loader could not parse)");
  check_closed(*mesh, path);
  orient_outward(*mesh, path);
  return mesh;
}

std::string resolve_mesh_uri(const std::string &uri, const std::string &sdf_file) {
  namespace fs = std::filesystem;
  if (uri.starts_with("model://")) return sdf::findFile(uri, false, false);
  const std::string path = uri.starts_with("file://") ? uri.substr(7) : uri;
  const fs::path p =
      fs::path(path).is_absolute() ? fs::path(path) : fs::path(sdf_file).parent_path() / path;
  return fs::exists(p) ? p.lexically_normal().string() : std::string();
}

}  // namespace hydrolink::scene
