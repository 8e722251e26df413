#pragma once
// Scalar intersection kernels of the fast tracer: the same formulas as the
// reference shapes (render/geometry), so both find the same hits.

#include <cmath>

#include "render/fast/fast_scene_impl.h"
#include "render/geometry/quadratic.h"
#include "render/geometry/triangle_kernel.h"

namespace paprsek::fast {

/// Nearest root of the sphere in (tMin, tMax) (Sphere::intersect's rule).
inline bool sphereHit(const Ray& ray, Vec3 center, float radius, float tMin, float tMax, float& t) {
  float t0, t1;
  if (!detail::sphereRoots(ray, center, radius, t0, t1)) return false;
  if (t0 > tMin && t0 < tMax) return t = t0, true;
  if (t1 > tMin && t1 < tMax) return t = t1, true;
  return false;
}

inline bool planeHit(const Ray& ray, Vec3 point, Vec3 normal, float tMin, float tMax, float& t) {
  const float denom = dot(ray.dir, normal);
  if (denom == 0) return false;
  const float tt = dot(point - ray.origin, normal) / denom;
  if (!(tt > tMin && tt < tMax)) return false;
  t = tt;
  return true;
}

/// Tests one primitive; on a nearer hit updates hit (t, prim id, u, v).
inline bool testPrimitive(const Primitive& p, int32_t id, const Ray& ray, float tMin, PrimHit& hit,
                          TraceCounters& c) {
  float t;
  switch (p.kind) {
    case Kind::Sphere:
      ++c.intersectionTests;
      if (!sphereHit(ray, p.a, p.b.x, tMin, hit.t, t)) return false;
      hit = {t, id, 0, 0};
      return true;
    case Kind::Triangle:
    case Kind::MeshTriangle: {
      ++c.intersectionTests;
      detail::TriangleHit h;
      if (!detail::intersectTriangle(ray, p.a, p.b, p.c, tMin, hit.t, h)) return false;
      hit = {h.t, id, h.u, h.v};
      return true;
    }
    case Kind::Plane:
      ++c.intersectionTests;
      if (!planeHit(ray, p.a, p.b, tMin, hit.t, t)) return false;
      hit = {t, id, 0, 0};
      return true;
    case Kind::Generic:
      if (auto h = p.shape->intersect(ray, tMin, hit.t, c)) {
        hit = {h->t, id, 0, 0};
        return true;
      }
      return false;
  }
  return false;
}

inline bool occludesPrimitive(const Primitive& p, const Ray& ray, float tMin, float tMax,
                              TraceCounters& c) {
  if (p.kind == Kind::Generic) return p.shape->occluded(ray, tMin, tMax, c);
  PrimHit h;
  h.t = tMax;
  return testPrimitive(p, 0, ray, tMin, h, c);
}

}  // namespace paprsek::fast
