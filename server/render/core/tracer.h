#pragma once
// The reference (scalar) Whitted tracer: nearest hit, Phong per light with
// hard shadows, recursive reflection and refraction (thesis chapter 2).
// Later fast paths are tested against it.

#include <array>

#include "render/core/settings.h"
#include "render/core/world.h"

namespace paprsek {

/// Offset along the normal that keeps secondary rays off their own surface.
inline constexpr float kRayEpsilon = 1e-4f;

enum class RayKind { Primary, Reflection, Refraction };

/// Colour seen along `ray`; `depth` is the number of bounces already taken.
Color traceRay(const World& world, const Ray& ray, int depth, RayKind kind,
               const RenderSettings& settings, TraceCounters& counters);

/// Local Phong colour at a hit (ambient + per-light diffuse and specular,
/// with shadow rays when settings.shadows): thesis 2.3.1 and 2.3.2.
Color shadeLocal(const World& world, const Ray& ray, const Hit& hit, const RenderSettings& settings,
                 TraceCounters& counters);

/// A ray leaving a hit, with its share of the hit's colour.
struct Bounce {
  Ray ray;
  RayKind kind;
  float weight;
};

/// The reflected and refracted rays that leave `hit` (thesis 2.3.3, 2.4),
/// written to `out`; returns how many (0, 1 or 2). On total internal
/// reflection the transparent share goes to the reflection.
int secondaryRays(const Ray& ray, const Hit& hit, const Material& material,
                  std::array<Bounce, 2>& out);

/// The normal turned towards the side the ray came from.
inline Vec3 facingNormal(const Ray& ray, const Hit& hit) {
  return dot(hit.normal, ray.dir) > 0 ? -hit.normal : hit.normal;
}

/// Refraction direction (thesis 2.3.3) for unit d and unit n facing against
/// d, eta = n1 / n2; nothing on total internal reflection.
std::optional<Vec3> refractDirection(Vec3 d, Vec3 n, float eta);

}  // namespace paprsek
