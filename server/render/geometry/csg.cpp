#include "render/geometry/csg.h"

#include <stdexcept>

namespace paprsek {
namespace {

const Solid* requireSolid(const ShapePtr& shape, const char* which) {
  const Solid* solid = shape ? shape->asSolid() : nullptr;
  if (!solid) throw std::invalid_argument(std::string("csg: operand ") + which + " is not a solid");
  return solid;
}

Hit flipped(Hit h) {
  h.normal = -h.normal;
  return h;
}

/// Appends [enter, exit], merging it into the last span when they overlap or
/// touch, so results stay disjoint.
void emit(SpanList& out, const Hit& enter, const Hit& exit) {
  if (!out.empty() && out.back().exit.t >= enter.t) {
    if (exit.t > out.back().exit.t) out.back().exit = exit;
    return;
  }
  out.push_back({enter, exit});
}

SpanList unite(const SpanList& a, const SpanList& b) {
  SpanList out;
  size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    const bool takeA = j == b.size() || (i < a.size() && a[i].enter.t <= b[j].enter.t);
    const Span& s = takeA ? a[i++] : b[j++];
    emit(out, s.enter, s.exit);
  }
  return out;
}

SpanList intersect(const SpanList& a, const SpanList& b) {
  SpanList out;
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const Hit& enter = a[i].enter.t >= b[j].enter.t ? a[i].enter : b[j].enter;
    const Hit& exit = a[i].exit.t <= b[j].exit.t ? a[i].exit : b[j].exit;
    if (enter.t <= exit.t) emit(out, enter, exit);
    // Drop whichever span ends first; the other may meet the next one.
    const float ta = a[i].exit.t, tb = b[j].exit.t;
    if (ta <= tb) ++i;
    if (tb <= ta) ++j;
  }
  return out;
}

/// The closure of a minus b: b's boundaries cut a open, so a piece that
/// shrinks to a point at a b boundary is dropped. A zero-length span of a (a
/// tangent) survives only where no span of b covers it.
SpanList subtract(const SpanList& a, const SpanList& b) {
  SpanList out;
  size_t first = 0;  // b spans before `first` end before every remaining a span
  for (const Span& s : a) {
    while (first < b.size() && b[first].exit.t < s.enter.t) ++first;
    if (s.enter.t == s.exit.t) {
      if (first == b.size() || b[first].enter.t > s.enter.t) emit(out, s.enter, s.exit);
      continue;
    }
    Hit cur = s.enter;
    for (size_t k = first; k < b.size() && b[k].enter.t < s.exit.t; ++k) {
      if (b[k].exit.t <= cur.t) continue;
      if (b[k].enter.t > cur.t) emit(out, cur, flipped(b[k].enter));
      cur = flipped(b[k].exit);
      if (cur.t >= s.exit.t) break;
    }
    if (cur.t < s.exit.t) emit(out, cur, s.exit);
  }
  return out;
}

}  // namespace

SpanList combineSpans(CsgOp op, const SpanList& a, const SpanList& b) {
  switch (op) {
    case CsgOp::Union:
      return unite(a, b);
    case CsgOp::Intersection:
      return intersect(a, b);
    case CsgOp::Difference:
      return subtract(a, b);
  }
  return {};
}

Csg::Csg(CsgOp op, ShapePtr a, ShapePtr b)
    : op_(op),
      a_(std::move(a)),
      b_(std::move(b)),
      sa_(requireSolid(a_, "a")),
      sb_(requireSolid(b_, "b")) {}

void Csg::spans(const Ray& ray, SpanList& out, TraceCounters& counters) const {
  SpanList sa, sb;
  sa_->spans(ray, sa, counters);
  // Without a there is nothing to intersect with or subtract from.
  if (sa.empty() && op_ != CsgOp::Union) return;
  sb_->spans(ray, sb, counters);
  for (const Span& s : combineSpans(op_, sa, sb)) out.push_back(s);
}

Aabb Csg::bounds() const {
  const Aabb a = a_->bounds(), b = b_->bounds();
  switch (op_) {
    case CsgOp::Union: {
      Aabb r = a;
      r.extend(b);
      return r;
    }
    case CsgOp::Intersection: {
      Aabb r{max(a.lo, b.lo), min(a.hi, b.hi)};
      return r.empty() ? Aabb{} : r;
    }
    case CsgOp::Difference:
      return a;
  }
  return a;
}

}  // namespace paprsek
