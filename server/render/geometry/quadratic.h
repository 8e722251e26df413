#pragma once
// Root finding shared by the quadric primitives. Internal to the geometry
// library.

#include <cmath>
#include <utility>

#include "render/math/ray.h"

namespace paprsek::detail {

/// Roots t0 <= t1 of a t^2 + 2 b t + c = 0 (note the halved b) for a > 0
/// and disc = b^2 - a c >= 0. Uses the cancellation-free form; an exactly
/// zero discriminant gives the double root -b / a (the tangent point).
inline void quadraticRoots(float a, float b, float c, float disc, float& t0, float& t1) {
  if (disc == 0) {
    t0 = t1 = -b / a;
    return;
  }
  const float sq = std::sqrt(disc);
  const float q = b > 0 ? -(b + sq) : sq - b;  // never 0 since sq > 0
  t0 = q / a;
  t1 = c / q;
  if (t0 > t1) std::swap(t0, t1);
}

/// The line's parameters where it meets the sphere (thesis 2.2.1 with the
/// halved B). False when it misses; t0 == t1 when it is tangent. Shared by
/// Sphere and the fast tracer's kernel so both find the same hits.
inline bool sphereRoots(const Ray& ray, Vec3 center, float radius, float& t0, float& t1) {
  const Vec3 oc = ray.origin - center;
  const float a = dot(ray.dir, ray.dir);
  const float b = dot(oc, ray.dir);
  // b^2 - a c written through the closest approach l, which loses far less
  // precision than the textbook form for distant spheres.
  const Vec3 l = oc - ray.dir * (b / a);
  const float disc = a * (radius * radius - dot(l, l));
  if (!(disc >= 0)) return false;
  quadraticRoots(a, b, dot(oc, oc) - radius * radius, disc, t0, t1);
  return true;
}

}  // namespace paprsek::detail
