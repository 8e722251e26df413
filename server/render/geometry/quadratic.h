#pragma once
// Root finding shared by the quadric primitives. Internal to the geometry
// library.

#include <cmath>
#include <utility>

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

}  // namespace paprsek::detail
