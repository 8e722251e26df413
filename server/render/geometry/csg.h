#pragma once
// Constructive solid geometry (thesis 2.6): combines two solids' spans.

#include "render/geometry/primitives.h"

namespace paprsek {

enum class CsgOp { Union, Intersection, Difference };

/// a op b. Both operands must be solids (std::invalid_argument otherwise).
/// Boundaries taken from b in a difference get their normals flipped.
class Csg final : public Solid {
 public:
  Csg(CsgOp op, ShapePtr a, ShapePtr b);
  void spans(const Ray& ray, SpanList& out, TraceCounters& counters) const override;
  Aabb bounds() const override;

 private:
  CsgOp op_;
  ShapePtr a_, b_;
  const Solid* sa_;
  const Solid* sb_;
};

/// Combines two span lists (each sorted, disjoint) by a boolean operation.
/// Closed-set semantics, matching the primitives: union and intersection
/// keep touching points (two solids meeting at a point give a zero-length
/// span); a difference is the closure of a minus b, so pieces that shrink to
/// a point at a boundary of b are dropped. Overlapping or touching result
/// spans merge. On ties the boundary of a is kept. Exposed for tests.
SpanList combineSpans(CsgOp op, const SpanList& a, const SpanList& b);

}  // namespace paprsek
