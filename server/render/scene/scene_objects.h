#pragma once
// The "objects" section of a scene file: primitives, meshes and CSG trees.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>

#include "render/geometry/mesh.h"
#include "render/scene/scene.h"
#include "render/scene/scene_fields.h"

namespace paprsek {

class ObjectReader {
 public:
  static constexpr int kMaxCsgDepth = 64;

  ObjectReader(std::filesystem::path baseDir, const NameTable& materials)
      : baseDir_(std::move(baseDir)), materials_(materials) {}

  /// One entry of "objects".
  SceneObject read(const JsonValue& v);

 private:
  /// `material`: the enclosing csg's default; `csgDepth`: enclosing csg nodes.
  ShapePtr shape(const JsonValue& v, std::optional<uint32_t> material, int csgDepth);
  ShapePtr csg(const JsonValue& v, std::optional<uint32_t> material, int csgDepth);
  ShapePtr mesh(const JsonValue& v, uint32_t material, const Transform& transform);
  const MeshData& meshData(const JsonValue& file);

  std::filesystem::path baseDir_;
  const NameTable& materials_;
  std::map<std::filesystem::path, MeshData> meshes_;  // each file read once
};

}  // namespace paprsek
