#include <numbers>

#include "render/geometry/primitives.h"
#include "render/geometry/quadratic.h"

namespace paprsek {

using detail::sphereRoots;

Sphere::Sphere(Vec3 center, float radius, uint32_t material)
    : center_(center), radius_(radius), material_(material) {}

Hit Sphere::surfaceAt(const Ray& ray, float t) const {
  const Vec3 n = normalize(ray.at(t) - center_);
  constexpr float kInvTwoPi = 0.5f * std::numbers::inv_pi_v<float>;
  float u = std::atan2(-n.z, n.x) * kInvTwoPi;
  if (u < 0) u += 1;
  const float v = std::acos(std::clamp(-n.y, -1.0f, 1.0f)) * std::numbers::inv_pi_v<float>;
  return {t, n, {u, v}, material_, 0};
}

std::optional<Hit> Sphere::intersect(const Ray& ray, float tMin, float tMax,
                                     TraceCounters& counters) const {
  ++counters.intersectionTests;
  float t0, t1;
  if (!sphereRoots(ray, center_, radius_, t0, t1)) return std::nullopt;
  if (t0 > tMin && t0 < tMax) return surfaceAt(ray, t0);
  if (t1 > tMin && t1 < tMax) return surfaceAt(ray, t1);  // the origin is inside
  return std::nullopt;
}

bool Sphere::occluded(const Ray& ray, float tMin, float tMax, TraceCounters& counters) const {
  ++counters.intersectionTests;
  float t0, t1;
  if (!sphereRoots(ray, center_, radius_, t0, t1)) return false;
  return (t0 > tMin && t0 < tMax) || (t1 > tMin && t1 < tMax);
}

void Sphere::spans(const Ray& ray, SpanList& out, TraceCounters& counters) const {
  ++counters.intersectionTests;
  float t0, t1;
  if (!sphereRoots(ray, center_, radius_, t0, t1)) return;
  out.push_back({surfaceAt(ray, t0), surfaceAt(ray, t1)});
}

Aabb Sphere::bounds() const {
  const Vec3 r{std::fabs(radius_)};
  return {center_ - r, center_ + r};
}

}  // namespace paprsek
