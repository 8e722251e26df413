#include "render/geometry/primitives.h"
#include "render/geometry/triangle_kernel.h"

namespace paprsek {

Triangle::Triangle(std::array<Vec3, 3> vertices, uint32_t material,
                   std::optional<std::array<Vec2, 3>> uvs)
    : v_(vertices),
      uv_(uvs.value_or(std::array<Vec2, 3>{Vec2{0, 0}, Vec2{1, 0}, Vec2{0, 1}})),
      normal_(normalize(cross(v_[1] - v_[0], v_[2] - v_[0]))),
      material_(material) {}

std::optional<Hit> Triangle::intersect(const Ray& ray, float tMin, float tMax,
                                       TraceCounters& counters) const {
  ++counters.intersectionTests;
  detail::TriangleHit h;
  if (!detail::intersectTriangle(ray, v_[0], v_[1], v_[2], tMin, tMax, h)) return std::nullopt;
  return surfaceAt(h.t, h.u, h.v);
}

Hit Triangle::surfaceAt(float t, float u, float v) const {
  const Vec2 uv = uv_[0] * (1 - u - v) + uv_[1] * u + uv_[2] * v;
  return Hit{t, normal_, uv, material_, 0};
}

Aabb Triangle::bounds() const {
  Aabb b;
  for (const Vec3& p : v_) b.extend(p);
  return b;
}

}  // namespace paprsek
