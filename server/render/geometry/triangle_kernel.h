#pragma once
// The Möller–Trumbore ray-triangle test, shared by Triangle and Mesh so both
// agree to the last bit. Internal to the geometry library.

#include "render/math/ray.h"

namespace paprsek::detail {

/// Ray parameter and barycentric coordinates (of b and c) of a hit.
struct TriangleHit {
  float t, u, v;
};

/// Double-sided (no culling): any det != 0 counts. Edges are inclusive so a
/// ray through a shared edge of a closed mesh cannot slip between the two
/// triangles. Works for any non-zero ray direction; t is the ray's own.
inline bool intersectTriangle(const Ray& ray, Vec3 a, Vec3 b, Vec3 c, float tMin, float tMax,
                              TriangleHit& hit) {
  const Vec3 e1 = b - a, e2 = c - a;
  const Vec3 p = cross(ray.dir, e2);
  const float det = dot(e1, p);
  if (det == 0) return false;  // parallel to the plane, or a degenerate triangle
  const float inv = 1.0f / det;
  const Vec3 s = ray.origin - a;
  const float u = dot(s, p) * inv;
  if (!(u >= 0 && u <= 1)) return false;  // negated so NaN misses
  const Vec3 q = cross(s, e1);
  const float v = dot(ray.dir, q) * inv;
  if (!(v >= 0 && u + v <= 1)) return false;
  const float t = dot(e2, q) * inv;
  if (!(t > tMin && t < tMax)) return false;
  hit = {t, u, v};
  return true;
}

}  // namespace paprsek::detail
