#pragma once
// Triangle meshes (Wavefront OBJ through tinyobjloader). A mesh is an open
// surface; it keeps its own bounding volume hierarchy over its triangles.

#include <filesystem>
#include <memory>
#include <vector>

#include "render/geometry/primitives.h"
#include "render/math/transform.h"

namespace paprsek {

struct MeshData {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;       // empty, or one per position
  std::vector<Vec2> uvs;           // empty, or one per position
  std::vector<std::array<uint32_t, 3>> triangles;  // indices into the arrays above
};

/// Reads an OBJ file, triangulating polygons and validating every index.
/// Vertices that share a position but differ in normal or uv are split.
/// Throws std::runtime_error naming the path and what was wrong.
MeshData loadObj(const std::filesystem::path& path);

/// Applies a transform to positions and normals.
void transformMesh(MeshData& mesh, const Transform& objectToWorld);

class Mesh final : public Shape {
 public:
  /// Builds the mesh's hierarchy; the data must be non-empty and valid.
  Mesh(MeshData data, uint32_t material);
  ~Mesh() override;
  std::optional<Hit> intersect(const Ray& ray, float tMin, float tMax,
                               TraceCounters& counters) const override;
  bool occluded(const Ray& ray, float tMin, float tMax, TraceCounters& counters) const override;
  Aabb bounds() const override;

  const MeshData& data() const { return data_; }
  uint32_t material() const { return material_; }

 private:
  struct Node;
  MeshData data_;
  std::vector<Node> nodes_;
  std::vector<uint32_t> order_;  // triangle indices in leaf order
  uint32_t material_;
};

}  // namespace paprsek
