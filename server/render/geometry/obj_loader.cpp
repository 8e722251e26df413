// Wavefront OBJ loading through tinyobjloader, which does not bounds-check
// face indices: every index is validated here before it is used.

#include <tiny_obj_loader.h>

#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "render/geometry/mesh.h"

namespace paprsek {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw std::runtime_error(path.string() + ": " + what);
}

std::string readFile(const std::filesystem::path& path) {
  std::error_code ec;
  std::ifstream in;
  if (std::filesystem::is_regular_file(path, ec)) in.open(path, std::ios::binary);
  if (!in.is_open() || !in) fail(path, "cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) fail(path, "cannot read file");
  return std::move(text).str();
}

/// Parses from memory with no material text, so .mtl files are never read.
tinyobj::ObjReader parse(const std::filesystem::path& path, const std::string& text,
                         bool triangulate) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = triangulate;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(text, "", config)) {
    const std::string& err = reader.Error();
    fail(path, err.empty() ? "cannot parse" : err.substr(0, err.find('\n')));
  }
  return reader;
}

/// "face F refers to vertex I of N" for the first out-of-range index (F and
/// I 1-based, as written in the file), or nothing. A missing normal or uv
/// (index -1) is allowed.
std::optional<std::string> findBadIndex(const tinyobj::ObjReader& reader) {
  const tinyobj::attrib_t& at = reader.GetAttrib();
  const size_t nv = at.vertices.size() / 3, nn = at.normals.size() / 3,
               nt = at.texcoords.size() / 2;
  auto bad = [](int index, size_t count, bool optional) {
    if (optional && index == -1) return false;
    return index < 0 || static_cast<size_t>(index) >= count;
  };
  size_t face = 0;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    size_t offset = 0;
    for (unsigned char fv : shape.mesh.num_face_vertices) {
      ++face;
      for (size_t k = 0; k < fv; ++k) {
        const tinyobj::index_t& i = shape.mesh.indices[offset + k];
        auto refers = [&](const char* what, int index, size_t count) -> std::string {
          const std::string f = "face " + std::to_string(face);
          // A negative result comes from a relative index reaching before the start.
          if (index < 0) return f + " has a relative " + what + " index before the first " + what;
          return f + " refers to " + what + " " + std::to_string(index + 1) + " of " +
                 std::to_string(count);
        };
        if (bad(i.vertex_index, nv, false)) return refers("vertex", i.vertex_index, nv);
        if (bad(i.normal_index, nn, true)) return refers("normal", i.normal_index, nn);
        if (bad(i.texcoord_index, nt, true)) return refers("texcoord", i.texcoord_index, nt);
      }
      offset += fv;
    }
  }
  return std::nullopt;
}

/// Throws on any bad index. Triangulation renumbers faces and silently drops
/// quads with bad vertex indices, so the message comes from an untriangulated
/// parse, whose face numbers are the file's.
void validateIndices(const std::filesystem::path& path, const std::string& text,
                     const tinyobj::ObjReader& triangulated) {
  const std::optional<std::string> bad = findBadIndex(triangulated);
  if (!bad && triangulated.Warning().find("invalid vertex index") == std::string::npos) return;
  if (std::optional<std::string> exact = findBadIndex(parse(path, text, false))) fail(path, *exact);
  fail(path, bad.value_or("a face refers to a missing vertex"));
}

/// One output vertex per distinct (position, normal, uv) index triple.
struct CornerKey {
  int v, n, t;
  bool operator==(const CornerKey&) const = default;
};
struct CornerHash {
  size_t operator()(const CornerKey& k) const {
    const auto u = [](int i) { return static_cast<size_t>(static_cast<uint32_t>(i)); };
    return (u(k.v) * 0x9E3779B97F4A7C15ull) ^ (u(k.n) * 0xC2B2AE3D27D4EB4Full) ^ u(k.t);
  }
};

class MeshBuilder {
 public:
  MeshBuilder(const std::filesystem::path& path, const tinyobj::ObjReader& reader)
      : path_(path), at_(reader.GetAttrib()) {
    // Normals and uvs are all or nothing: a mesh uses them only when every
    // corner has one.
    useNormals_ = useUvs_ = true;
    for (const tinyobj::shape_t& shape : reader.GetShapes())
      for (const tinyobj::index_t& i : shape.mesh.indices) {
        useNormals_ = useNormals_ && i.normal_index >= 0;
        useUvs_ = useUvs_ && i.texcoord_index >= 0;
      }
  }

  MeshData build(const tinyobj::ObjReader& reader) {
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
      size_t offset = 0;
      for (unsigned char fv : shape.mesh.num_face_vertices) {
        const tinyobj::index_t* face = &shape.mesh.indices[offset];
        for (size_t k = 2; k < fv; ++k)  // a fan; triangulation leaves fv == 3
          mesh_.triangles.push_back({corner(face[0]), corner(face[k - 1]), corner(face[k])});
        offset += fv;
      }
    }
    if (mesh_.triangles.empty()) fail(path_, "no triangles");
    return std::move(mesh_);
  }

 private:
  uint32_t corner(const tinyobj::index_t& i) {
    const CornerKey key{i.vertex_index, useNormals_ ? i.normal_index : -1,
                        useUvs_ ? i.texcoord_index : -1};
    auto [it, added] = index_.try_emplace(key, static_cast<uint32_t>(mesh_.positions.size()));
    if (!added) return it->second;
    mesh_.positions.push_back(finite(vec3(at_.vertices, key.v), "vertex", key.v));
    if (useNormals_) mesh_.normals.push_back(finite(vec3(at_.normals, key.n), "normal", key.n));
    if (useUvs_) {
      const Vec2 uv{at_.texcoords[2 * size_t(key.t)], at_.texcoords[2 * size_t(key.t) + 1]};
      finite(Vec3{uv.x, uv.y, 0}, "texcoord", key.t);
      mesh_.uvs.push_back(uv);
    }
    return it->second;
  }

  static Vec3 vec3(const std::vector<tinyobj::real_t>& a, int i) {
    const size_t k = 3 * static_cast<size_t>(i);
    return {a[k], a[k + 1], a[k + 2]};
  }

  Vec3 finite(Vec3 v, const char* what, int index) const {
    if (!isFinite(v))
      fail(path_, std::string(what) + " " + std::to_string(index + 1) + " is not finite");
    return v;
  }

  const std::filesystem::path& path_;
  const tinyobj::attrib_t& at_;
  bool useNormals_, useUvs_;
  std::unordered_map<CornerKey, uint32_t, CornerHash> index_;
  MeshData mesh_;
};

}  // namespace

MeshData loadObj(const std::filesystem::path& path) {
  const std::string text = readFile(path);
  const tinyobj::ObjReader reader = parse(path, text, true);
  validateIndices(path, text, reader);
  return MeshBuilder(path, reader).build(reader);
}

}  // namespace paprsek
