#pragma once
// Scalar intersection kernels of the fast tracer: the same formulas as the
// reference shapes (render/geometry), so both find the same hits.

#include <cmath>

#include "render/fast/fast_scene_impl.h"
#include "render/geometry/quadratic.h"
#include "render/geometry/triangle_kernel.h"

namespace paprsek::fast {

/// Nearest root of the sphere in (tMin, tMax), or NaN-free false.
inline bool sphereHit(const Ray& ray, Vec3 center, float radius, float tMin, float tMax, float& t) {
  const Vec3 oc = ray.origin - center;
  const float a = dot(ray.dir, ray.dir);
  const float b = dot(oc, ray.dir);
  const Vec3 l = oc - ray.dir * (b / a);
  const float disc = a * (radius * radius - dot(l, l));
  if (!(disc >= 0)) return false;
  float t0, t1;
  detail::quadraticRoots(a, b, dot(oc, oc) - radius * radius, disc, t0, t1);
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
