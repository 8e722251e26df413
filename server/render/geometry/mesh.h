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
/// Normals (uvs) are kept only if every face corner has one; uvs are the
/// file's, unflipped. Materials (.mtl) are ignored: a mesh has one material.
/// Throws std::runtime_error whose message starts with the path, e.g.
/// "<path>: cannot open file", "<path>: face 12 refers to vertex 99 of 40"
/// (face and index 1-based, as in the file), "<path>: no triangles".
MeshData loadObj(const std::filesystem::path& path);

/// Applies a transform to positions and normals (by the inverse transpose,
/// renormalised). A mirroring transform also swaps each triangle's winding
/// so geometric and vertex normals keep agreeing. Throws
/// std::invalid_argument for a singular transform.
void transformMesh(MeshData& mesh, const Transform& objectToWorld);

class Mesh final : public Shape {
 public:
  /// Builds the mesh's hierarchy (binned SAH). Throws std::invalid_argument
  /// for empty data, an index out of range, mismatched array sizes or
  /// non-finite values. Hits are double-sided; the normal is interpolated
  /// from the vertex normals when there are any (else the geometric one),
  /// uv interpolated from the vertex uvs, else the barycentric (u, v) as for
  /// Triangle. Every ray-triangle test counts in intersectionTests.
  Mesh(MeshData data, uint32_t material);
  ~Mesh() override;
  std::optional<Hit> intersect(const Ray& ray, float tMin, float tMax,
                               TraceCounters& counters) const override;
  bool occluded(const Ray& ray, float tMin, float tMax, TraceCounters& counters) const override;
  Aabb bounds() const override;

  const MeshData& data() const { return data_; }
  uint32_t material() const { return material_; }
  /// The surface of a triangle at ray parameter t and barycentrics (u, v).
  Hit surfaceAt(uint32_t triangle, float t, float u, float v) const;

 private:
  struct Node;    // mesh_node.h
  class Builder;  // mesh_bvh.cpp
  void buildHierarchy();
  template <class LeafFn>
  void traverse(const Ray& ray, float tMin, const float& tMax, LeafFn&& leaf) const;

  MeshData data_;
  std::vector<Node> nodes_;
  std::vector<uint32_t> order_;  // triangle indices in leaf order
  uint32_t material_;
};

}  // namespace paprsek
