#pragma once
// The scalar Whitted tracer written once over a tracing policy, so the
// reference (World: every object in turn), the fast tracer's single-ray
// path (FastScene: one acceleration structure) and the adaptive grid's
// recording and pinned tracers share one algorithm.
//
// A policy provides
//   nearest(ray, counters) -> optional<Hit>      the hit this ray shades
//   visible(light, shadowRay, distance, counters) -> bool
//   miss()                                       the ray left the scene
//   shaded(depth, surface, local, weight, bounced) after a hit is shaded
// QueryPolicy adapts plain scene queries (intersect and occluded).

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

/// The local Phong terms at a hit, split so that
/// local = surface * diffuse + specular (the grid's modulate and add).
struct LocalLight {
  Color diffuse;   // ambient plus diffuse light, before the surface colour
  Color specular;  // highlights, which the surface colour does not tint
};

template <class Policy>
LocalLight lightLocalWith(Policy& p, const World& world, const Ray& ray, const Hit& hit,
                          const Material& m, const RenderSettings& settings,
                          TraceCounters& counters) {
  Vec3 point = ray.at(hit.t);
  Vec3 n = facingNormal(ray, hit);
  Vec3 v = -ray.dir;
  LocalLight out{world.scene().ambient * m.ambient, {}};
  const std::vector<LightAt>& lights = world.lights();
  for (size_t i = 0; i < lights.size(); ++i) {
    const LightAt& light = lights[i];
    Vec3 toLight = light.position - point;
    float distance = length(toLight);
    Vec3 l = toLight / distance;
    float nl = dot(n, l);
    if (nl <= 0) continue;  // the light is behind the surface: no shadow ray needed
    if (settings.shadows) {
      Ray shadow{point + n * kRayEpsilon, l};
      if (!p.visible(i, shadow, distance - kRayEpsilon, counters)) continue;
    }
    out.diffuse += light.radiance * (m.diffuse * nl);
    if (m.specular > 0) {
      float rv = dot(reflect(-l, n), v);
      if (rv > 0)
        out.specular += light.radiance * m.specularColor * (m.specular * std::pow(rv, m.shininess));
    }
  }
  return out;
}

template <class Policy>
Color traceRayWith(Policy& p, const World& world, const Ray& ray, int depth, RayKind kind,
                   const RenderSettings& settings, TraceCounters& counters) {
  countRay(kind, counters);
  std::optional<Hit> hit = p.nearest(ray, counters);
  if (!hit) {
    p.miss();
    return world.scene().background;
  }
  const Material& m = world.material(hit->material);
  Color surface = m.surfaceColor(hit->uv, settings.textures);
  LocalLight local = lightLocalWith(p, world, ray, *hit, m, settings, counters);
  float weight = 1 - m.reflectivity - m.transparency;
  Color bounced;
  if (depth < settings.maxDepth) {
    std::array<Bounce, 2> bounces;
    int count = secondaryRays(ray, *hit, m, bounces);
    for (int i = 0; i < count; ++i) {
      const Bounce& b = bounces[size_t(i)];
      bounced += traceRayWith(p, world, b.ray, depth + 1, b.kind, settings, counters) * b.weight;
    }
  }
  p.shaded(depth, *hit, surface, local, weight, bounced);
  return (surface * local.diffuse + local.specular) * weight + bounced;
}

/// Plain scene queries as a tracing policy: nearest hit, shadow rays.
template <class Queries>
struct QueryPolicy {
  const Queries& q;

  std::optional<Hit> nearest(const Ray& ray, TraceCounters& c) const {
    return q.intersect(ray, 0, std::numeric_limits<float>::infinity(), c);
  }
  bool visible(size_t, const Ray& shadow, float distance, TraceCounters& c) const {
    ++c.shadowRays;
    return !q.occluded(shadow, 0, distance, c);
  }
  void miss() const {}
  void shaded(int, const Hit&, Color, const LocalLight&, float, Color) const {}
};

template <class Queries>
Color traceQueriesWith(const Queries& q, const World& world, const Ray& ray, int depth,
                       RayKind kind, const RenderSettings& settings, TraceCounters& counters) {
  QueryPolicy<Queries> policy{q};
  return traceRayWith(policy, world, ray, depth, kind, settings, counters);
}

template <class Queries>
Color shadeLocalWith(const Queries& q, const World& world, const Ray& ray, const Hit& hit,
                     const RenderSettings& settings, TraceCounters& counters) {
  QueryPolicy<Queries> policy{q};
  const Material& m = world.material(hit.material);
  LocalLight local = lightLocalWith(policy, world, ray, hit, m, settings, counters);
  return m.surfaceColor(hit.uv, settings.textures) * local.diffuse + local.specular;
}

/// One pixel: the mean of N x N regularly placed primary rays, each traced
/// by `trace(ray)`.
template <class TraceFn>
Color averageOverPixel(const Camera& camera, const RenderSettings& s, int x, int y,
                       TraceFn&& trace) {
  const int n = s.samplesPerAxis;
  Color sum;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      float px = float(x) + (float(i) + 0.5f) / float(n);
      float py = float(y) + (float(j) + 0.5f) / float(n);
      sum += trace(camera.ray(px, py, s.width, s.height));
    }
  return sum / float(n * n);
}

template <class Queries>
Color renderPixelWith(const Queries& q, const World& world, const Camera& camera,
                      const RenderSettings& s, int x, int y, TraceCounters& counters) {
  return averageOverPixel(camera, s, x, y, [&](const Ray& ray) {
    return traceQueriesWith(q, world, ray, 0, RayKind::Primary, s, counters);
  });
}

}  // namespace paprsek::detail
