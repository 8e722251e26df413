#include <limits>

#include "render/geometry/primitives.h"

namespace paprsek {

Box::Box(Vec3 lo, Vec3 hi, uint32_t material)
    : lo_(min(lo, hi)), hi_(max(lo, hi)), material_(material) {}

Hit Box::faceHit(const Ray& ray, float t, int axis, bool positiveSide) const {
  Vec3 n;
  n[axis] = positiveSide ? 1.0f : -1.0f;
  // The face's (u, v) axes: x faces (z, y), y faces (x, z), z faces (x, y),
  // so v runs up the side faces; u is reversed where that keeps the face's
  // texture unmirrored seen from outside.
  const int ua = axis == 0 ? 2 : 0;
  const int va = axis == 1 ? 2 : 1;
  const bool flipU = positiveSide != (axis == 2);
  const Vec3 p = ray.at(t);
  auto fraction = [&](int a) {
    const float extent = hi_[a] - lo_[a];
    return extent > 0 ? std::clamp((p[a] - lo_[a]) / extent, 0.0f, 1.0f) : 0.0f;
  };
  const float u = fraction(ua);
  return {t, n, {flipU ? 1 - u : u, fraction(va)}, material_, 0};
}

void Box::spans(const Ray& ray, SpanList& out, TraceCounters& counters) const {
  ++counters.intersectionTests;
  // Slab test over the whole line; remember which face bounds each end.
  float tEnter = -std::numeric_limits<float>::infinity();
  float tExit = std::numeric_limits<float>::infinity();
  int enterAxis = 0, exitAxis = 0;
  bool enterPositive = false, exitPositive = false;
  for (int a = 0; a < 3; ++a) {
    const float d = ray.dir[a], o = ray.origin[a];
    if (d == 0) {
      if (o < lo_[a] || o > hi_[a]) return;  // parallel and outside the slab
      continue;
    }
    const float tLo = (lo_[a] - o) / d, tHi = (hi_[a] - o) / d;
    const float tNear = d > 0 ? tLo : tHi, tFar = d > 0 ? tHi : tLo;
    if (tNear > tEnter) tEnter = tNear, enterAxis = a, enterPositive = d < 0;
    if (tFar < tExit) tExit = tFar, exitAxis = a, exitPositive = d > 0;
  }
  if (!(tEnter <= tExit)) return;
  out.push_back({faceHit(ray, tEnter, enterAxis, enterPositive),
                 faceHit(ray, tExit, exitAxis, exitPositive)});
}

}  // namespace paprsek
