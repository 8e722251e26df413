#include <limits>

#include "render/geometry/primitives.h"

namespace paprsek {

Plane::Plane(Vec3 point, Vec3 normal, uint32_t material, std::optional<Vec3> uAxis)
    : point_(point), normal_(normalize(normal)), material_(material) {
  // Project the requested u axis onto the plane; fall back to any tangent
  // when it is missing or (nearly) parallel to the normal.
  Vec3 u = uAxis ? *uAxis - normal_ * dot(*uAxis, normal_) : Vec3{};
  uAxis_ = dot(u, u) > 1e-12f ? normalize(u) : anyPerpendicular(normal_);
  vAxis_ = cross(normal_, uAxis_);
}

Hit Plane::surfaceAt(const Ray& ray, float t) const {
  const Vec3 d = ray.at(t) - point_;
  return {t, normal_, {dot(d, uAxis_), dot(d, vAxis_)}, material_, 0};
}

std::optional<Hit> Plane::intersect(const Ray& ray, float tMin, float tMax,
                                    TraceCounters& counters) const {
  ++counters.intersectionTests;
  const float denom = dot(ray.dir, normal_);
  if (denom == 0) return std::nullopt;
  const float t = dot(point_ - ray.origin, normal_) / denom;
  if (!(t > tMin && t < tMax)) return std::nullopt;
  return surfaceAt(ray, t);
}

void Plane::spans(const Ray& ray, SpanList& out, TraceCounters& counters) const {
  ++counters.intersectionTests;
  constexpr float kInf = std::numeric_limits<float>::infinity();
  const Hit minusInf{-kInf, normal_, {}, material_, 0};
  const Hit plusInf{kInf, normal_, {}, material_, 0};
  const float denom = dot(ray.dir, normal_);
  const float side = dot(ray.origin - point_, normal_);  // < 0: behind, inside
  if (denom == 0) {
    if (side < 0) out.push_back({minusInf, plusInf});
    return;
  }
  const Hit boundary = surfaceAt(ray, -side / denom);
  if (denom > 0)  // moving out through the front: inside before the plane
    out.push_back({minusInf, boundary});
  else
    out.push_back({boundary, plusInf});
}

}  // namespace paprsek
