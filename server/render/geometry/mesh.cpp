// Mesh validation, traversal of its hierarchy and surface details at hits.

#include "render/geometry/mesh.h"

#include <limits>
#include <stdexcept>
#include <string>

#include "render/geometry/mesh_node.h"
#include "render/geometry/triangle_kernel.h"

namespace paprsek {
namespace {

void requireValid(const MeshData& d) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("mesh: " + what); };
  if (d.positions.empty() || d.triangles.empty()) fail("no triangles");
  if (d.triangles.size() > std::numeric_limits<uint32_t>::max()) fail("too many triangles");
  if (!d.normals.empty() && d.normals.size() != d.positions.size())
    fail("normal count differs from position count");
  if (!d.uvs.empty() && d.uvs.size() != d.positions.size())
    fail("uv count differs from position count");
  for (const Vec3& p : d.positions)
    if (!isFinite(p)) fail("non-finite position");
  for (const Vec3& n : d.normals)
    if (!isFinite(n)) fail("non-finite normal");
  for (const Vec2& uv : d.uvs)
    if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) fail("non-finite uv");
  for (size_t i = 0; i < d.triangles.size(); ++i)
    for (uint32_t v : d.triangles[i])
      if (v >= d.positions.size())
        fail("triangle " + std::to_string(i) + " refers to vertex " + std::to_string(v) + " of " +
             std::to_string(d.positions.size()));
}

/// Slab test with a precomputed reciprocal direction, clipped to (tMin, tMax).
bool hitsBox(const Aabb& box, const Ray& ray, Vec3 invDir, float tMin, float tMax) {
  for (int a = 0; a < 3; ++a) {
    float t0 = (box.lo[a] - ray.origin[a]) * invDir[a];
    float t1 = (box.hi[a] - ray.origin[a]) * invDir[a];
    if (invDir[a] < 0) std::swap(t0, t1);
    // NaN (0 * inf: the origin on a slab plane of a parallel ray) keeps the bound.
    tMin = t0 > tMin ? t0 : tMin;
    tMax = t1 < tMax ? t1 : tMax;
    if (tMin > tMax) return false;
  }
  return true;
}

}  // namespace

Mesh::Mesh(MeshData data, uint32_t material) : data_(std::move(data)), material_(material) {
  requireValid(data_);
  buildHierarchy();
}

Mesh::~Mesh() = default;

Aabb Mesh::bounds() const { return nodes_.front().box; }

/// Visits the leaves whose boxes the ray reaches within (tMin, tMax), near
/// child first. `leaf(first, count)` may lower tMax (it is read by
/// reference) and returns false to stop.
template <class LeafFn>
void Mesh::traverse(const Ray& ray, float tMin, const float& tMax, LeafFn&& leaf) const {
  const Vec3 invDir{1 / ray.dir.x, 1 / ray.dir.y, 1 / ray.dir.z};
  uint32_t stack[detail::kMeshStackSize];
  int sp = 0;
  uint32_t current = 0;
  for (;;) {
    const Node& node = nodes_[current];
    if (hitsBox(node.box, ray, invDir, tMin, tMax)) {
      if (node.count == 0) {
        const bool negative = ray.dir[node.axis] < 0;
        stack[sp++] = negative ? current + 1 : node.index;
        current = negative ? node.index : current + 1;
        continue;
      }
      if (!leaf(node.index, node.count)) return;
    }
    if (sp == 0) return;
    current = stack[--sp];
  }
}

Hit Mesh::surfaceAt(uint32_t triangle, float t, float u, float v) const {
  const auto [i0, i1, i2] = data_.triangles[triangle];
  const float w = 1 - u - v;
  const Vec3& a = data_.positions[i0];
  Vec3 n = normalize(cross(data_.positions[i1] - a, data_.positions[i2] - a));
  if (!data_.normals.empty()) {
    const Vec3 s = data_.normals[i0] * w + data_.normals[i1] * u + data_.normals[i2] * v;
    const float len = length(s);
    if (len > 0) n = s / len;  // opposed or zero vertex normals keep the geometric one
  }
  const Vec2 uv =
      data_.uvs.empty() ? Vec2{u, v} : data_.uvs[i0] * w + data_.uvs[i1] * u + data_.uvs[i2] * v;
  return {t, n, uv, material_, 0};
}

std::optional<Hit> Mesh::intersect(const Ray& ray, float tMin, float tMax,
                                   TraceCounters& counters) const {
  float nearest = tMax;
  uint32_t best = 0;
  detail::TriangleHit bestHit{}, h;
  bool found = false;
  traverse(ray, tMin, nearest, [&](uint32_t first, uint32_t count) {
    for (uint32_t i = first; i < first + count; ++i) {
      const auto& tri = data_.triangles[order_[i]];
      ++counters.intersectionTests;
      if (detail::intersectTriangle(ray, data_.positions[tri[0]], data_.positions[tri[1]],
                                    data_.positions[tri[2]], tMin, nearest, h)) {
        nearest = h.t, bestHit = h, best = order_[i], found = true;
      }
    }
    return true;
  });
  if (!found) return std::nullopt;
  return surfaceAt(best, bestHit.t, bestHit.u, bestHit.v);
}

bool Mesh::occluded(const Ray& ray, float tMin, float tMax, TraceCounters& counters) const {
  bool hit = false;
  traverse(ray, tMin, tMax, [&](uint32_t first, uint32_t count) {
    detail::TriangleHit h;
    for (uint32_t i = first; i < first + count && !hit; ++i) {
      const auto& tri = data_.triangles[order_[i]];
      ++counters.intersectionTests;
      hit = detail::intersectTriangle(ray, data_.positions[tri[0]], data_.positions[tri[1]],
                                      data_.positions[tri[2]], tMin, tMax, h);
    }
    return !hit;
  });
  return hit;
}

}  // namespace paprsek
