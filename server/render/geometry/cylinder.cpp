#include <limits>
#include <numbers>

#include "render/geometry/primitives.h"
#include "render/geometry/quadratic.h"

namespace paprsek {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

/// The u = 0 direction: +x made perpendicular to the axis (+y when the axis
/// is close to x), so that for a +y axis u runs like the sphere's longitude.
Vec3 referenceAxis(Vec3 axis) {
  const Vec3 ref = std::fabs(axis.x) < 0.9f ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  return normalize(ref - axis * dot(ref, axis));
}

}  // namespace

Cylinder::Cylinder(Vec3 base, Vec3 top, float radius, uint32_t material)
    : base_(base),
      axis_(normalize(top - base)),
      u_(referenceAxis(axis_)),
      v_(cross(axis_, u_)),
      height_(length(top - base)),
      radius_(std::fabs(radius)),
      material_(material) {}

Hit Cylinder::sideHit(const Ray& ray, float t) const {
  const Vec3 q = ray.at(t) - base_;
  const float h = dot(q, axis_);
  const Vec3 radial = q - axis_ * h;
  constexpr float kInvTwoPi = 0.5f * std::numbers::inv_pi_v<float>;
  float u = std::atan2(dot(radial, v_), dot(radial, u_)) * kInvTwoPi;
  if (u < 0) u += 1;
  return {t, normalize(radial), {u, std::clamp(h / height_, 0.0f, 1.0f)}, material_, 0};
}

Hit Cylinder::capHit(const Ray& ray, float t, bool top) const {
  const Vec3 q = ray.at(t) - base_;
  const float scale = 0.5f / radius_;
  const Vec2 uv{0.5f + dot(q, u_) * scale, 0.5f + dot(q, v_) * scale};
  return {t, top ? axis_ : -axis_, uv, material_, 0};
}

void Cylinder::spans(const Ray& ray, SpanList& out, TraceCounters& counters) const {
  ++counters.intersectionTests;
  // In the cylinder's frame: x, y across the axis, z along it.
  const Vec3 o = ray.origin - base_;
  const float ox = dot(o, u_), oy = dot(o, v_), oz = dot(o, axis_);
  const float dx = dot(ray.dir, u_), dy = dot(ray.dir, v_), dz = dot(ray.dir, axis_);

  // The infinite side: (ox + t dx)^2 + (oy + t dy)^2 <= r^2.
  float s0 = -kInf, s1 = kInf;
  const float a = dx * dx + dy * dy;
  const float c = ox * ox + oy * oy - radius_ * radius_;
  if (a == 0) {
    if (c > 0) return;  // parallel to the axis, outside
  } else {
    const float b = ox * dx + oy * dy;
    const float lx = ox - dx * (b / a), ly = oy - dy * (b / a);
    const float disc = a * (radius_ * radius_ - (lx * lx + ly * ly));
    if (!(disc >= 0)) return;
    detail::quadraticRoots(a, b, c, disc, s0, s1);
  }

  // The slab between the caps: 0 <= oz + t dz <= height.
  float c0 = -kInf, c1 = kInf;
  bool enterTop = false;
  if (dz == 0) {
    if (oz < 0 || oz > height_) return;
  } else {
    c0 = -oz / dz, c1 = (height_ - oz) / dz;
    enterTop = dz < 0;
    if (enterTop) std::swap(c0, c1);
  }

  const float tEnter = std::max(s0, c0), tExit = std::min(s1, c1);
  if (!(tEnter <= tExit)) return;
  const Hit enter = c0 >= s0 ? capHit(ray, c0, enterTop) : sideHit(ray, s0);
  const Hit exit = c1 <= s1 ? capHit(ray, c1, !enterTop) : sideHit(ray, s1);
  out.push_back({enter, exit});
}

Aabb Cylinder::bounds() const {
  // A disc of radius r perpendicular to unit axis a reaches r sqrt(1 - a_i^2)
  // along axis i.
  Vec3 e;
  for (int i = 0; i < 3; ++i) e[i] = radius_ * std::sqrt(std::max(0.0f, 1 - axis_[i] * axis_[i]));
  const Vec3 top = base_ + axis_ * height_;
  return {min(base_, top) - e, max(base_, top) + e};
}

}  // namespace paprsek
