#pragma once
// The scalar Whitted tracer written over its scene queries, so the
// reference (World: every object in turn) and the fast tracer's single-ray
// path (FastScene: one acceleration structure) share one algorithm.
// Queries provide intersect(ray, tMin, tMax, counters) -> optional<Hit> and
// occluded(ray, tMin, tMax, counters) -> bool.

#include <cmath>
#include <limits>

#include "render/core/camera.h"
#include "render/core/tracer.h"

namespace paprsek::detail {

inline void countRay(RayKind kind, TraceCounters& c) {
  switch (kind) {
    case RayKind::Primary:
      ++c.primaryRays;
      break;
    case RayKind::Reflection:
      ++c.reflectionRays;
      break;
    case RayKind::Refraction:
      ++c.refractionRays;
      break;
  }
}

template <class Queries>
Color shadeLocalWith(const Queries& q, const World& world, const Ray& ray, const Hit& hit,
                     const RenderSettings& settings, TraceCounters& counters) {
  const Material& m = world.material(hit.material);
  Vec3 p = ray.at(hit.t);
  Vec3 n = facingNormal(ray, hit);
  Vec3 v = -ray.dir;
  Color surface = m.surfaceColor(hit.uv, settings.textures);
  Color c = world.scene().ambient * surface * m.ambient;
  for (const LightAt& light : world.lights()) {
    Vec3 toLight = light.position - p;
    float distance = length(toLight);
    Vec3 l = toLight / distance;
    float nl = dot(n, l);
    if (nl <= 0) continue;  // the light is behind the surface: no shadow ray needed
    if (settings.shadows) {
      ++counters.shadowRays;
      Ray shadow{p + n * kRayEpsilon, l};
      if (q.occluded(shadow, 0, distance - kRayEpsilon, counters)) continue;
    }
    c += light.radiance * surface * (m.diffuse * nl);
    if (m.specular > 0) {
      float rv = dot(reflect(-l, n), v);
      if (rv > 0) c += light.radiance * m.specularColor * (m.specular * std::pow(rv, m.shininess));
    }
  }
  return c;
}

template <class Queries>
Color traceRayWith(const Queries& q, const World& world, const Ray& ray, int depth, RayKind kind,
                   const RenderSettings& settings, TraceCounters& counters) {
  countRay(kind, counters);
  std::optional<Hit> hit = q.intersect(ray, 0, std::numeric_limits<float>::infinity(), counters);
  if (!hit) return world.scene().background;

  const Material& m = world.material(hit->material);
  Color c = shadeLocalWith(q, world, ray, *hit, settings, counters) *
            (1 - m.reflectivity - m.transparency);
  if (depth >= settings.maxDepth) return c;
  std::array<Bounce, 2> bounces;
  int count = secondaryRays(ray, *hit, m, bounces);
  for (int i = 0; i < count; ++i) {
    const Bounce& b = bounces[size_t(i)];
    c += traceRayWith(q, world, b.ray, depth + 1, b.kind, settings, counters) * b.weight;
  }
  return c;
}

/// One pixel: the mean of N x N regularly placed primary rays.
template <class Queries>
Color renderPixelWith(const Queries& q, const World& world, const Camera& camera,
                      const RenderSettings& s, int x, int y, TraceCounters& counters) {
  const int n = s.samplesPerAxis;
  Color sum;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      float px = float(x) + (float(i) + 0.5f) / float(n);
      float py = float(y) + (float(j) + 0.5f) / float(n);
      sum += traceRayWith(q, world, camera.ray(px, py, s.width, s.height), 0, RayKind::Primary, s,
                          counters);
    }
  return sum / float(n * n);
}

}  // namespace paprsek::detail
