#pragma once
// The analytic primitives of thesis chapter 2: sphere, plane (a half-space),
// triangle, box and capped cylinder.
//
// Solids are closed sets: a line that only touches one (a tangent to a
// sphere or cylinder, a line through a box's edge or along its face) gets a
// span there, of zero length for a single point, and intersect reports it.
// Every formula accepts non-unit ray directions; t is the ray's own.

#include <array>
#include <memory>
#include <optional>

#include "render/geometry/shape.h"

namespace paprsek {

using ShapePtr = std::shared_ptr<const Shape>;

/// Sphere (thesis 2.2.1). uv: u = longitude (0 at +x, growing towards -z),
/// v = latitude from the south pole (v = 0 at -y, 1 at +y). intersect is the
/// direct quadratic: the nearer root in range, else the farther (origin inside).
class Sphere final : public Solid {
 public:
  Sphere(Vec3 center, float radius, uint32_t material);
  std::optional<Hit> intersect(const Ray& ray, float tMin, float tMax,
                               TraceCounters& counters) const override;
  bool occluded(const Ray& ray, float tMin, float tMax, TraceCounters& counters) const override;
  void spans(const Ray& ray, SpanList& out, TraceCounters& counters) const override;
  Aabb bounds() const override;

  Vec3 center() const { return center_; }
  float radius() const { return radius_; }
  uint32_t material() const { return material_; }
  /// The surface where `ray` meets the sphere at t (for the fast tracer,
  /// which finds t with its own kernels).
  Hit surfaceAt(const Ray& ray, float t) const;

 private:
  Vec3 center_;
  float radius_;
  uint32_t material_;
};

/// The plane dot(p - point, normal) = 0. As a solid it is the half-space
/// behind the normal. uv: world-space distances along two tangent axes
/// (uAxis = the given one projected onto the plane, vAxis = normal x uAxis),
/// measured from `point`. A line crossing the plane has one span, (-inf, t]
/// or [t, +inf); the infinite end's Hit has t = -inf or +inf and the plane's
/// normal. A parallel line has (-inf, +inf) if strictly behind, else none.
class Plane final : public Solid {
 public:
  Plane(Vec3 point, Vec3 normal, uint32_t material, std::optional<Vec3> uAxis = std::nullopt);
  std::optional<Hit> intersect(const Ray& ray, float tMin, float tMax,
                               TraceCounters& counters) const override;
  void spans(const Ray& ray, SpanList& out, TraceCounters& counters) const override;
  Aabb bounds() const override { return Aabb::infinite(); }
  bool planarMapping() const override { return true; }

  Vec3 point() const { return point_; }
  Vec3 normal() const { return normal_; }
  uint32_t material() const { return material_; }
  /// The surface where `ray` meets the plane at t.
  Hit surfaceAt(const Ray& ray, float t) const;

 private:
  Vec3 point_, normal_, uAxis_, vAxis_;
  uint32_t material_;
};

/// A single triangle (an open surface; normal = (b - a) x (c - a), unit).
/// Optional per-vertex texture coordinates, else (0,0), (1,0), (0,1).
/// Möller–Trumbore, hit from both sides, edges inclusive; a degenerate
/// (zero-area) triangle is never hit.
class Triangle final : public Shape {
 public:
  Triangle(std::array<Vec3, 3> vertices, uint32_t material,
           std::optional<std::array<Vec2, 3>> uvs = std::nullopt);
  std::optional<Hit> intersect(const Ray& ray, float tMin, float tMax,
                               TraceCounters& counters) const override;
  Aabb bounds() const override;
  bool planarMapping() const override { return true; }  // uv: the vertices' blended

  const std::array<Vec3, 3>& vertices() const { return v_; }
  uint32_t material() const { return material_; }
  /// The surface at ray parameter t and barycentrics (u, v) of vertices 1, 2.
  Hit surfaceAt(float t, float u, float v) const;

 private:
  std::array<Vec3, 3> v_;
  std::array<Vec2, 3> uv_;
  Vec3 normal_;
  uint32_t material_;
};

/// Axis-aligned box [lo, hi] (rotate it with a transform). uv: per face, the
/// face's two other axes mapped to [0, 1]: x faces (z, y), y faces (x, z),
/// z faces (x, y), with u reversed on the +x, +y and -z faces so that no face
/// is mirrored seen from outside (v runs up the side faces).
class Box final : public Solid {
 public:
  Box(Vec3 lo, Vec3 hi, uint32_t material);
  void spans(const Ray& ray, SpanList& out, TraceCounters& counters) const override;
  Aabb bounds() const override { return {lo_, hi_}; }

 private:
  Hit faceHit(const Ray& ray, float t, int axis, bool positiveSide) const;
  Vec3 lo_, hi_;
  uint32_t material_;
};

/// Capped cylinder from `base` to `top` (they must differ, radius > 0). uv on
/// the side: u = angle around the axis / 2 pi, right-handed about the axis
/// from +x made perpendicular to it (+y if the axis is within ~25 degrees of
/// x), so a +y cylinder's u runs like the sphere's; v = height fraction from
/// base (0) to top (1). On the caps: planar in the same frame, centred at 0.5,
/// radius 0.5.
class Cylinder final : public Solid {
 public:
  Cylinder(Vec3 base, Vec3 top, float radius, uint32_t material);
  void spans(const Ray& ray, SpanList& out, TraceCounters& counters) const override;
  Aabb bounds() const override;

 private:
  Hit sideHit(const Ray& ray, float t) const;
  Hit capHit(const Ray& ray, float t, bool top) const;
  Vec3 base_, axis_, u_, v_;  // axis_ unit; u_, v_ complete the frame
  float height_, radius_;
  uint32_t material_;
};

}  // namespace paprsek
