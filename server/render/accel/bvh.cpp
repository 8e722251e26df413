#include "render/accel/bvh.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <future>
#include <numeric>
#include <thread>

namespace paprsek {
namespace {

struct Range {
  uint32_t begin, end;
  uint32_t size() const { return end - begin; }
};

/// A primitive as the builder moves it: its box and centroid travel with
/// its index, so each pass over a node's range reads memory in order.
struct Item {
  Aabb box;
  Vec3 centroid;
  uint32_t index;
};

/// Top-down binned SAH builder (Wald 2007): primitives are binned by
/// centroid along each axis; the cheapest bin boundary wins, or a leaf
/// when no split beats testing every primitive. The two halves of a large
/// node are built on two threads.
class Builder {
  static constexpr int kMaxBins = 32;
  static constexpr uint32_t kMaxLeaf = 64;         // fits BvhNode::count with room to spare
  static constexpr uint32_t kParallelMin = 20000;  // below this a thread costs more than it saves

 public:
  Builder(std::span<const Aabb> boxes, const BvhOptions& options)
      : options_(options), items_(boxes.size()) {
    for (size_t i = 0; i < boxes.size(); ++i)
      items_[i] = {boxes[i], boxes[i].center(), uint32_t(i)};
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    while ((1u << parallelDepth_) < 2 * cores && parallelDepth_ < 6) ++parallelDepth_;
  }

  Bvh::Output run() {
    Bvh::Output out;
    out.nodes.reserve(2 * items_.size());
    out.nodes.emplace_back();
    build(out, 0, {0, uint32_t(items_.size())}, 1);
    out.order.resize(items_.size());
    for (size_t i = 0; i < items_.size(); ++i) out.order[i] = items_[i].index;
    return out;
  }

 private:
  struct Split {
    int axis = -1;
    float position = 0;
    float cost = 0;
  };

  struct Bounds {
    Aabb box, centroids;
  };

  Bounds boundsOf(Range r) const {
    Bounds b;
    for (uint32_t i = r.begin; i < r.end; ++i) {
      b.box.extend(items_[i].box);
      b.centroids.extend(items_[i].centroid);
    }
    return b;
  }

  /// Bins every axis in one pass over the range, then sweeps each axis
  /// for its cheapest boundary (axes and bins in order, first best kept).
  Split bestSplit(Range r, const Aabb& centroidBounds) const {
    const int bins = std::clamp(options_.bins, 2, kMaxBins);
    std::array<std::array<Aabb, kMaxBins>, 3> binBoxes{};
    std::array<std::array<uint32_t, kMaxBins>, 3> binCounts{};
    std::array<float, 3> lo{}, scale{};
    std::array<bool, 3> open{};
    for (int axis = 0; axis < 3; ++axis) {
      lo[axis] = centroidBounds.lo[axis];
      const float extent = centroidBounds.hi[axis] - lo[axis];
      open[axis] = extent > 0;
      scale[axis] = open[axis] ? float(bins) / extent : 0;
    }
    for (uint32_t i = r.begin; i < r.end; ++i) {
      const Item& it = items_[i];
      for (int axis = 0; axis < 3; ++axis) {
        if (!open[axis]) continue;
        const int b = std::min(bins - 1, int((it.centroid[axis] - lo[axis]) * scale[axis]));
        binBoxes[size_t(axis)][size_t(b)].extend(it.box);
        ++binCounts[size_t(axis)][size_t(b)];
      }
    }
    Split best;
    for (int axis = 0; axis < 3; ++axis)
      if (open[axis])
        sweep(axis, bins, binBoxes[size_t(axis)], binCounts[size_t(axis)], lo[axis], scale[axis],
              r.size(), best);
    return best;
  }

  static void sweep(int axis, int bins, const std::array<Aabb, kMaxBins>& boxes,
                    const std::array<uint32_t, kMaxBins>& counts, float lo, float scale,
                    uint32_t total, Split& best) {
    // Sweep from the right to get the area and count above each boundary.
    std::array<float, kMaxBins> rightCost{};
    Aabb acc;
    uint32_t count = 0;
    for (int b = bins - 1; b > 0; --b) {
      acc.extend(boxes[size_t(b)]);
      count += counts[size_t(b)];
      rightCost[size_t(b)] = acc.surfaceArea() * float(count);
    }
    acc = {};
    count = 0;
    for (int b = 0; b < bins - 1; ++b) {
      acc.extend(boxes[size_t(b)]);
      count += counts[size_t(b)];
      float cost = acc.surfaceArea() * float(count) + rightCost[size_t(b) + 1];
      if (count == 0 || count == total) continue;
      if (best.axis < 0 || cost < best.cost) best = {axis, lo + float(b + 1) / scale, cost};
    }
  }

  uint32_t partition(Range r, const Split& split) {
    auto mid =
        std::partition(items_.begin() + r.begin, items_.begin() + r.end,
                       [&](const Item& it) { return it.centroid[split.axis] < split.position; });
    return uint32_t(mid - items_.begin());
  }

  /// Median split on the widest centroid axis: for coincident centroids
  /// and for the depth limit, where SAH binning cannot separate.
  uint32_t medianSplit(Range r, const Aabb& centroidBounds, int& axis) {
    Vec3 e = centroidBounds.extent();
    axis = e.x >= e.y && e.x >= e.z ? 0 : (e.y >= e.z ? 1 : 2);
    uint32_t mid = r.begin + r.size() / 2;
    std::nth_element(
        items_.begin() + r.begin, items_.begin() + mid, items_.begin() + r.end,
        [&](const Item& a, const Item& b) { return a.centroid[axis] < b.centroid[axis]; });
    return mid;
  }

  void makeLeaf(BvhNode& node, Range r) {
    node.offset = r.begin;
    node.count = uint16_t(r.size());
    node.axis = 0;
  }

  void build(Bvh::Output& out, size_t index, Range r, int depth) {
    out.depth = std::max(out.depth, depth);
    const Bounds bounds = boundsOf(r);
    out.nodes[index].lo = bounds.box.lo;
    out.nodes[index].hi = bounds.box.hi;
    if (r.size() <= uint32_t(std::max(1, options_.maxLeafSize)) && r.size() < kMaxLeaf) {
      makeLeaf(out.nodes[index], r);
      return;
    }
    int axis = 0;
    uint32_t mid = 0;
    bool forced = depth >= Bvh::kMaxDepth - 2;
    Split split = forced ? Split{} : bestSplit(r, bounds.centroids);
    if (split.axis >= 0) {
      const float area = bounds.box.surfaceArea();
      float leafCost = options_.intersectionCost * float(r.size()) * area;
      float splitCost = options_.traversalCost * area + options_.intersectionCost * split.cost;
      if (splitCost >= leafCost && r.size() < kMaxLeaf) {
        makeLeaf(out.nodes[index], r);
        return;
      }
      axis = split.axis;
      mid = partition(r, split);
    } else {
      mid = medianSplit(r, bounds.centroids, axis);
    }
    uint32_t left = uint32_t(out.nodes.size());
    out.nodes[index].offset = left;
    out.nodes[index].count = 0;
    out.nodes[index].axis = uint16_t(axis);
    out.nodes.emplace_back();
    out.nodes.emplace_back();
    if (depth <= parallelDepth_ && r.size() >= kParallelMin) {
      buildInParallel(out, left, {r.begin, mid}, {mid, r.end}, depth + 1);
      return;
    }
    build(out, left, {r.begin, mid}, depth + 1);
    build(out, left + 1, {mid, r.end}, depth + 1);
  }

  /// The left half on another thread into its own nodes, spliced in after.
  void buildInParallel(Bvh::Output& out, uint32_t left, Range l, Range r, int depth) {
    Bvh::Output sub;
    sub.nodes.reserve(2 * l.size());
    sub.nodes.emplace_back();
    auto task = std::async(std::launch::async, [&] { build(sub, 0, l, depth); });
    build(out, left + 1, r, depth);
    task.get();
    splice(out, left, sub);
  }

  /// Puts sub's root at `at` and the rest of sub after out's nodes.
  static void splice(Bvh::Output& out, uint32_t at, const Bvh::Output& sub) {
    const uint32_t base = uint32_t(out.nodes.size()) - 1;  // sub index i >= 1 goes to base + i
    auto moved = [&](BvhNode n) {
      if (!n.isLeaf()) n.offset += base;
      return n;
    };
    out.nodes[at] = moved(sub.nodes[0]);
    for (size_t i = 1; i < sub.nodes.size(); ++i) out.nodes.push_back(moved(sub.nodes[i]));
    out.depth = std::max(out.depth, sub.depth);
  }

  BvhOptions options_;
  std::vector<Item> items_;
  int parallelDepth_ = 0;
};

}  // namespace

Bvh Bvh::build(std::span<const Aabb> boxes, const BvhOptions& options) {
  Bvh bvh;
  if (boxes.empty()) return bvh;
  Output out = Builder(boxes, options).run();
  bvh.nodes_ = std::move(out.nodes);
  bvh.order_ = std::move(out.order);
  bvh.depth_ = out.depth;
  return bvh;
}

void Bvh::renumberInLeafOrder() { std::iota(order_.begin(), order_.end(), 0u); }

}  // namespace paprsek
