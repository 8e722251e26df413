#include "render/core/tracer.h"

#include <cmath>

#include "render/core/tracer_impl.h"

namespace paprsek {

std::optional<Vec3> refractDirection(Vec3 d, Vec3 n, float eta) {
  float c1 = -dot(n, d);
  float radicand = 1 - eta * eta * (1 - c1 * c1);
  if (radicand < 0) return std::nullopt;  // total internal reflection
  return normalize(d * eta + n * (eta * c1 - std::sqrt(radicand)));
}

int secondaryRays(const Ray& ray, const Hit& hit, const Material& m, std::array<Bounce, 2>& out) {
  float kr = m.reflectivity, kt = m.transparency;
  Vec3 p = ray.at(hit.t);
  Vec3 n = facingNormal(ray, hit);
  int count = 0;
  if (kt > 0) {
    bool entering = dot(hit.normal, ray.dir) < 0;
    float eta = entering ? 1 / m.ior : m.ior;
    if (auto t = refractDirection(ray.dir, n, eta))
      out[count++] = {{p - n * kRayEpsilon, *t}, RayKind::Refraction, kt};
    else
      kr += kt;
  }
  if (kr > 0) out[count++] = {{p + n * kRayEpsilon, reflect(ray.dir, n)}, RayKind::Reflection, kr};
  return count;
}

Color shadeLocal(const World& world, const Ray& ray, const Hit& hit, const RenderSettings& settings,
                 TraceCounters& counters) {
  return detail::shadeLocalWith(world, world, ray, hit, settings, counters);
}

Color traceRay(const World& world, const Ray& ray, int depth, RayKind kind,
               const RenderSettings& settings, TraceCounters& counters) {
  return detail::traceQueriesWith(world, world, ray, depth, kind, settings, counters);
}

}  // namespace paprsek
