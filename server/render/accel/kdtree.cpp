// SAH KD-tree build after Wald & Havran (2006): the start, end and planar
// events of every primitive box are sorted once per axis; each node sweeps
// its three sorted lists to find the cheapest plane, then splits them
// stably, so only the boxes straddling the plane get new (clipped) events
// that need sorting. O(N log N) overall.
#include "render/accel/kdtree.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace paprsek {
namespace {

// Order at one position: ends first, so that a box ending at a plane counts
// on the left of it, and starts last, so one starting there counts right.
enum EventType : uint32_t { kEnd = 0, kPlanar = 1, kStart = 2 };

constexpr uint32_t kPrimBits = 30;
constexpr uint32_t kMaxPrims = 1u << kPrimBits;

struct Event {
  float pos;
  uint32_t bits;  // type << 30 | primitive, so ties sort deterministically

  // + 0.0f turns -0 into +0, so equal positions have equal bits (radixSort).
  static Event make(float p, EventType type, uint32_t prim) {
    return {p + 0.0f, uint32_t(type) << kPrimBits | prim};
  }
  uint32_t prim() const { return bits & (kMaxPrims - 1); }
  uint32_t type() const { return bits >> kPrimBits; }
  bool operator<(const Event& o) const { return pos < o.pos || (pos == o.pos && bits < o.bits); }
};

using Events = std::vector<Event>;
using AxisEvents = std::array<Events, 3>;

// Float bits mapped so that unsigned order is numeric order.
uint32_t sortKey(float f) {
  const auto u = std::bit_cast<uint32_t>(f);
  return u & 0x80000000u ? ~u : u | 0x80000000u;
}

// Stable LSD radix sort by (pos, type); with events made in primitive order
// that is the order of Event::operator<, in linear time for the big first sort.
void radixSort(Events& ev) {
  Events tmp(ev.size());
  auto pass = [&](auto digit, uint32_t buckets) {
    std::vector<size_t> start(buckets + 1, 0);
    for (const Event& e : ev) ++start[digit(e) + 1];
    for (uint32_t b = 0; b < buckets; ++b) start[b + 1] += start[b];
    for (const Event& e : ev) tmp[start[digit(e)]++] = e;
    ev.swap(tmp);
  };
  pass([](const Event& e) { return e.type(); }, 3);
  for (int shift = 0; shift < 32; shift += 11)
    pass([shift](const Event& e) { return (sortKey(e.pos) >> shift) & 0x7ffu; }, 0x800);
  assert(std::is_sorted(ev.begin(), ev.end()));
}

Aabb intersect(const Aabb& a, const Aabb& b) { return {max(a.lo, b.lo), min(a.hi, b.hi)}; }

void addEvents(const Aabb& box, uint32_t prim, AxisEvents& out) {
  for (int k = 0; k < 3; ++k) {
    if (box.lo[k] == box.hi[k]) {
      out[k].push_back(Event::make(box.lo[k], kPlanar, prim));
    } else {
      out[k].push_back(Event::make(box.lo[k], kStart, prim));
      out[k].push_back(Event::make(box.hi[k], kEnd, prim));
    }
  }
}

struct Split {
  float cost = std::numeric_limits<float>::infinity();
  float pos = 0;
  int axis = -1;
  bool planarLeft = false;  // where boxes lying in the plane go
};

// The SAH for planes across one axis k of a node: the cost of splitting,
// in the same units as the leaf cost intersectionCost * n.
class AxisSah {
 public:
  AxisSah(const Aabb& box, int k, const KdOptions& o)
      : k_(k),
        lo_(box.lo[k]),
        hi_(box.hi[k]),
        ct_(o.traversalCost),
        ci_(o.intersectionCost),
        emptyScale_(1 - o.emptyBonus) {
    const Vec3 e = box.extent();
    const float scale = 2 / box.surfaceArea();
    cap_ = e[(k + 1) % 3] * e[(k + 2) % 3] * scale;
    rim_ = (e[(k + 1) % 3] + e[(k + 2) % 3]) * scale;
  }

  float cost(float p, size_t nl, size_t nr) const {
    const float pl = cap_ + (p - lo_) * rim_, pr = cap_ + (hi_ - p) * rim_;
    const float bonus = nl == 0 || nr == 0 ? emptyScale_ : 1;
    return ct_ + ci_ * bonus * (pl * float(nl) + pr * float(nr));
  }

  // Planar boxes at p go to whichever side is cheaper.
  void consider(float p, size_t nl, size_t np, size_t nr, Split& best) const {
    if (np == 0) {
      const float c = cost(p, nl, nr);
      if (c < best.cost) best = {c, p, k_, false};
      return;
    }
    const float left = cost(p, nl + np, nr), right = cost(p, nl, nr + np);
    const bool toLeft = left < right;
    const float c = toLeft ? left : right;
    if (c < best.cost) best = {c, p, k_, toLeft};
  }

 private:
  int k_;
  float lo_, hi_, ct_, ci_, emptyScale_, cap_, rim_;
};

// Sweeps one axis's sorted events; only planes strictly inside the node
// count, since one on its border would leave a child equal to the node.
void sweep(const Events& ev, int k, const Aabb& box, size_t n, const KdOptions& o, Split& best) {
  const AxisSah sah(box, k, o);
  size_t nl = 0, nr = n;
  for (size_t i = 0; i < ev.size();) {
    const float p = ev[i].pos;
    size_t ends = 0, planars = 0, starts = 0;
    for (; i < ev.size() && ev[i].pos == p; ++i) {
      const uint32_t t = ev[i].type();
      ends += t == kEnd, planars += t == kPlanar, starts += t == kStart;
    }
    nr -= ends + planars;
    if (p > box.lo[k] && p < box.hi[k]) sah.consider(p, nl, planars, nr, best);
    nl += starts + planars;
  }
}

enum Side : uint8_t { kBoth = 0, kLeft = 1, kRight = 2 };

class Builder {
 public:
  Builder(std::span<const Aabb> boxes, const KdOptions& options, int maxDepth,
          std::vector<KdNode>& nodes, std::vector<uint32_t>& refs)
      : boxes_(boxes),
        o_(options),
        maxDepth_(maxDepth),
        nodes_(nodes),
        refs_(refs),
        side_(boxes.size(), kBoth) {}

  void build(uint32_t node, AxisEvents ev, const Aabb& box, size_t n, int depth);
  int depth() const { return depth_; }

 private:
  struct Children {
    AxisEvents below, above;
    size_t nBelow = 0, nAbove = 0;
  };

  Split findSplit(const AxisEvents& ev, const Aabb& box, size_t n) const;
  void makeLeaf(uint32_t node, const Events& ev, size_t n, int depth);
  Children split(const AxisEvents& ev, const Split& s, const Aabb& below, const Aabb& above);
  std::vector<uint32_t> classify(const Events& ev, const Split& s, Children& c);
  void filter(const Events& ev, size_t extra, Events& below, Events& above) const;
  void addStraddlers(const std::vector<uint32_t>& both, const Aabb& box, AxisEvents& out) const;

  std::span<const Aabb> boxes_;
  const KdOptions& o_;
  int maxDepth_;
  std::vector<KdNode>& nodes_;
  std::vector<uint32_t>& refs_;
  std::vector<uint8_t> side_;  // per primitive, valid while splitting one node
  int depth_ = 0;
};

Split Builder::findSplit(const AxisEvents& ev, const Aabb& box, size_t n) const {
  Split best;
  if (!(box.surfaceArea() > 0)) return best;  // a point or a line: no ray probabilities
  for (int k = 0; k < 3; ++k)
    if (box.lo[k] < box.hi[k]) sweep(ev[k], k, box, n, o_, best);
  return best;
}

void Builder::build(uint32_t node, AxisEvents ev, const Aabb& box, size_t n, int depth) {
  if (n <= size_t(std::max(o_.maxLeafSize, 0)) || depth >= maxDepth_)
    return makeLeaf(node, ev[0], n, depth);
  const Split s = findSplit(ev, box, n);
  if (!(s.cost < o_.intersectionCost * float(n))) return makeLeaf(node, ev[0], n, depth);

  Aabb below = box, above = box;
  below.hi[s.axis] = above.lo[s.axis] = s.pos;
  Children c = split(ev, s, below, above);
  ev = {};  // the children own copies now; free before going deeper

  if (nodes_.size() + 2 >= kMaxPrims) throw std::length_error("KdTree: too many nodes");
  const auto first = uint32_t(nodes_.size());
  nodes_.resize(first + 2);
  nodes_[node].bits = first << 2 | uint32_t(s.axis);
  nodes_[node].split = s.pos;
  build(first, std::move(c.below), below, c.nBelow, depth + 1);
  build(first + 1, std::move(c.above), above, c.nAbove, depth + 1);
}

// Every primitive has exactly one start or planar event per axis.
void Builder::makeLeaf(uint32_t node, const Events& ev, size_t n, int depth) {
  if (refs_.size() + n > std::numeric_limits<uint32_t>::max())
    throw std::length_error("KdTree: too many references");
  nodes_[node].bits = uint32_t(n) << 2 | 3u;
  nodes_[node].offset = uint32_t(refs_.size());
  for (const Event& e : ev)
    if (e.type() != kEnd) refs_.push_back(e.prim());
  depth_ = std::max(depth_, depth);
}

// Marks the primitives that lie on one side only of the plane and returns
// those that straddle it.
std::vector<uint32_t> Builder::classify(const Events& ev, const Split& s, Children& c) {
  std::vector<uint32_t> both;
  for (const Event& e : ev) {
    const uint32_t t = e.type();
    const bool inPlaneLeft = e.pos < s.pos || (e.pos == s.pos && s.planarLeft);
    if ((t == kEnd && e.pos <= s.pos) || (t == kPlanar && inPlaneLeft)) {
      side_[e.prim()] = kLeft, ++c.nBelow;
    } else if ((t == kStart && e.pos >= s.pos) || t == kPlanar) {
      side_[e.prim()] = kRight, ++c.nAbove;
    }
  }
  for (const Event& e : ev)
    if (e.type() == kStart && side_[e.prim()] == kBoth) both.push_back(e.prim());
  c.nBelow += both.size(), c.nAbove += both.size();
  return both;
}

// Merges sorted `fresh` into sorted `out` from the back, in place, without
// branching on the comparison.
void mergeInto(Events& out, const Events& fresh) {
  size_t i = out.size(), j = fresh.size(), w = i + j;
  out.resize(w);
  while (j > 0) {
    const bool fromOut = i > 0 && fresh[j - 1] < out[i - 1];
    out[--w] = fromOut ? out[i - 1] : fresh[j - 1];
    i -= fromOut, j -= !fromOut;
  }
}

// Events of the boxes straddling the plane, clipped to the child's box.
void Builder::addStraddlers(const std::vector<uint32_t>& both, const Aabb& box,
                            AxisEvents& out) const {
  AxisEvents fresh;
  for (auto& list : fresh) list.reserve(2 * both.size());
  for (uint32_t prim : both) addEvents(intersect(boxes_[prim], box), prim, fresh);
  for (int k = 0; k < 3; ++k) {
    std::sort(fresh[k].begin(), fresh[k].end());
    mergeInto(out[k], fresh[k]);
  }
}

// Stable, so both children's lists stay sorted. Branch-free: each event is
// written to both sides and kept where it belongs (one slot of slack each).
void Builder::filter(const Events& ev, size_t extra, Events& below, Events& above) const {
  size_t nb = 0, na = 0;  // counters in registers, not an array: no store-load chain
  for (const Event& e : ev) {
    const uint8_t side = side_[e.prim()];
    nb += side == kLeft, na += side == kRight;
  }
  below.reserve(nb + extra), above.reserve(na + extra);
  below.resize(nb + 1), above.resize(na + 1);
  nb = na = 0;
  for (const Event& e : ev) {
    const uint8_t side = side_[e.prim()];
    below[nb] = e, above[na] = e;
    nb += side == kLeft, na += side == kRight;
  }
  below.pop_back(), above.pop_back();
}

Builder::Children Builder::split(const AxisEvents& ev, const Split& s, const Aabb& below,
                                 const Aabb& above) {
  Children c;
  const std::vector<uint32_t> both = classify(ev[s.axis], s, c);
  for (int k = 0; k < 3; ++k) filter(ev[k], 2 * both.size(), c.below[k], c.above[k]);
  for (const Event& e : ev[s.axis]) side_[e.prim()] = kBoth;
  addStraddlers(both, below, c.below);
  addStraddlers(both, above, c.above);
  return c;
}

int depthLimit(const KdOptions& options, size_t n) {
  if (options.maxDepth > 0) return std::min(options.maxDepth, KdTree::kMaxDepth);
  const int d = int(std::lround(8 + 1.3 * std::log2(double(std::max<size_t>(n, 1)))));
  return std::min(d, KdTree::kMaxDepth);
}

}  // namespace

KdTree KdTree::build(std::span<const Aabb> boxes, const KdOptions& options) {
  if (boxes.size() >= kMaxPrims) throw std::length_error("KdTree: too many primitives");
  KdTree tree;
  AxisEvents ev;
  for (auto& list : ev) list.reserve(2 * boxes.size());
  size_t n = 0;
  for (size_t i = 0; i < boxes.size(); ++i) {
    const Aabb& b = boxes[i];
    if (!(b.lo.x <= b.hi.x && b.lo.y <= b.hi.y && b.lo.z <= b.hi.z)) continue;  // empty or NaN
    assert(b.isFinite());
    addEvents(b, uint32_t(i), ev);
    tree.bounds_.extend(b);
    ++n;
  }
  if (n == 0) return tree;
  for (auto& list : ev) radixSort(list);
  tree.nodes_.resize(1);
  tree.refs_.reserve(2 * n);
  Builder builder(boxes, options, depthLimit(options, n), tree.nodes_, tree.refs_);
  builder.build(0, std::move(ev), tree.bounds_, n, 0);
  tree.depth_ = builder.depth();
  return tree;
}

}  // namespace paprsek
