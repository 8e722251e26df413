#pragma once

#include <limits>
#include <utility>

#include "render/math/ray.h"

namespace paprsek {

/// Axis-aligned bounding box. Default-constructed boxes are empty.
struct Aabb {
  Vec3 lo{std::numeric_limits<float>::infinity()};
  Vec3 hi{-std::numeric_limits<float>::infinity()};

  static Aabb infinite() {
    const float inf = std::numeric_limits<float>::infinity();
    return {Vec3{-inf}, Vec3{inf}};
  }
  bool empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
  bool isFinite() const { return paprsek::isFinite(lo) && paprsek::isFinite(hi); }
  void extend(Vec3 p) { lo = min(lo, p), hi = max(hi, p); }
  void extend(const Aabb& b) { lo = min(lo, b.lo), hi = max(hi, b.hi); }
  Vec3 center() const { return (lo + hi) * 0.5f; }
  Vec3 extent() const { return hi - lo; }
  float surfaceArea() const {
    if (empty()) return 0;
    Vec3 e = extent();
    return 2 * (e.x * e.y + e.y * e.z + e.z * e.x);
  }
  bool contains(Vec3 p) const {
    return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z &&
           p.z <= hi.z;
  }
};

/// Slab test: the parameter interval in which the ray's line is inside the box,
/// clipped to [tMin, tMax]. Returns false when it is empty.
inline bool clipToBox(const Aabb& box, const Ray& ray, float& tMin, float& tMax) {
  for (int a = 0; a < 3; ++a) {
    float inv = 1.0f / ray.dir[a];
    float t0 = (box.lo[a] - ray.origin[a]) * inv;
    float t1 = (box.hi[a] - ray.origin[a]) * inv;
    if (inv < 0) std::swap(t0, t1);
    // NaN (0 * inf, origin on a slab with a parallel ray) keeps the old bound.
    tMin = t0 > tMin ? t0 : tMin;
    tMax = t1 < tMax ? t1 : tMax;
    if (tMin > tMax) return false;
  }
  return true;
}

}  // namespace paprsek
