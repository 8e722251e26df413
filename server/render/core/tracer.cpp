#include "render/core/tracer.h"

#include <cmath>
#include <limits>

namespace paprsek {
namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

void countRay(RayKind kind, TraceCounters& c) {
  switch (kind) {
    case RayKind::Primary: ++c.primaryRays; break;
    case RayKind::Reflection: ++c.reflectionRays; break;
    case RayKind::Refraction: ++c.refractionRays; break;
  }
}

/// The normal turned towards the side the ray came from.
Vec3 facingNormal(const Ray& ray, const Hit& hit) {
  return dot(hit.normal, ray.dir) > 0 ? -hit.normal : hit.normal;
}

}  // namespace

std::optional<Vec3> refractDirection(Vec3 d, Vec3 n, float eta) {
  float c1 = -dot(n, d);
  float radicand = 1 - eta * eta * (1 - c1 * c1);
  if (radicand < 0) return std::nullopt;  // total internal reflection
  return normalize(d * eta + n * (eta * c1 - std::sqrt(radicand)));
}

Color shadeLocal(const World& world, const Ray& ray, const Hit& hit,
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
      if (world.occluded(shadow, 0, distance - kRayEpsilon, counters)) continue;
    }
    c += light.radiance * surface * (m.diffuse * nl);
    if (m.specular > 0) {
      float rv = dot(reflect(-l, n), v);
      if (rv > 0) c += light.radiance * m.specularColor * (m.specular * std::pow(rv, m.shininess));
    }
  }
  return c;
}

int secondaryRays(const Ray& ray, const Hit& hit, const Material& m,
                  std::array<Bounce, 2>& out) {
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

Color traceRay(const World& world, const Ray& ray, int depth, RayKind kind,
               const RenderSettings& settings, TraceCounters& counters) {
  countRay(kind, counters);
  std::optional<Hit> hit = world.intersect(ray, 0, kInfinity, counters);
  if (!hit) return world.scene().background;

  const Material& m = world.material(hit->material);
  Color c = shadeLocal(world, ray, *hit, settings, counters) * (1 - m.reflectivity - m.transparency);
  if (depth >= settings.maxDepth) return c;
  std::array<Bounce, 2> bounces;
  int count = secondaryRays(ray, *hit, m, bounces);
  for (int i = 0; i < count; ++i) {
    const Bounce& b = bounces[size_t(i)];
    c += traceRay(world, b.ray, depth + 1, b.kind, settings, counters) * b.weight;
  }
  return c;
}

}  // namespace paprsek
