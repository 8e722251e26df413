#pragma once
// The interface every drawable entity implements (thesis chapter 4: an
// abstract entity with intersection, normal and texture coordinates).

#include <optional>

#include "render/core/counters.h"
#include "render/geometry/hit.h"
#include "render/math/aabb.h"

namespace paprsek {

class Solid;

class Shape {
 public:
  virtual ~Shape() = default;

  /// The nearest hit with tMin < t < tMax, or nothing.
  virtual std::optional<Hit> intersect(const Ray& ray, float tMin, float tMax,
                                       TraceCounters& counters) const = 0;

  /// Whether any hit lies in tMin < t < tMax (shadow rays: any-hit, no
  /// nearest search, no surface details).
  virtual bool occluded(const Ray& ray, float tMin, float tMax, TraceCounters& counters) const {
    return intersect(ray, tMin, tMax, counters).has_value();
  }

  /// World-space bounds; infinite for unbounded shapes such as planes.
  virtual Aabb bounds() const = 0;

  /// Non-null when this shape is a closed solid that CSG can combine.
  virtual const Solid* asSolid() const { return nullptr; }

  /// Whether the whole surface is one plane whose texture coordinates are an
  /// affine function of the point, with no seam: interpolated
  /// perspective-correct they are exact between any two of its points.
  virtual bool planarMapping() const { return false; }
};

/// A closed solid: it can tell where a ray's whole line is inside it, which
/// is what CSG combines (thesis 2.6).
class Solid : public Shape {
 public:
  /// Appends, in increasing t and disjoint, the intervals of the line
  /// origin + t * dir (every real t, not only t > 0) that lie inside.
  virtual void spans(const Ray& ray, SpanList& out, TraceCounters& counters) const = 0;

  /// The first span boundary in (tMin, tMax). Primitives may override with
  /// a faster equivalent.
  std::optional<Hit> intersect(const Ray& ray, float tMin, float tMax,
                               TraceCounters& counters) const override;

  const Solid* asSolid() const override { return this; }
};

}  // namespace paprsek
