#include "render/accel/bvh.h"

#include <algorithm>
#include <array>
#include <cassert>

namespace paprsek {
namespace {

struct Range {
  uint32_t begin, end;
  uint32_t size() const { return end - begin; }
};

/// Top-down binned SAH builder (Wald 2007): primitives are binned by
/// centroid along the widest centroid axis; the cheapest bin boundary wins,
/// or a leaf when no split beats testing every primitive.
class Builder {
 public:
  Builder(std::span<const Aabb> boxes, const BvhOptions& options)
      : boxes_(boxes), options_(options), centroids_(boxes.size()), order_(boxes.size()) {
    for (size_t i = 0; i < boxes.size(); ++i) {
      centroids_[i] = boxes[i].center();
      order_[i] = uint32_t(i);
    }
  }

  Bvh::Output run() {
    Bvh::Output out;
    out.nodes.reserve(2 * boxes_.size());
    out.nodes.emplace_back();
    build(out, 0, {0, uint32_t(boxes_.size())}, 1);
    out.order = std::move(order_);
    return out;
  }

 private:
  struct Split {
    int axis = -1;
    float position = 0;
    float cost = 0;
  };

  Aabb boundsOf(Range r) const {
    Aabb b;
    for (uint32_t i = r.begin; i < r.end; ++i) b.extend(boxes_[order_[i]]);
    return b;
  }

  Aabb centroidBoundsOf(Range r) const {
    Aabb b;
    for (uint32_t i = r.begin; i < r.end; ++i) b.extend(centroids_[order_[i]]);
    return b;
  }

  Split bestSplit(Range r, const Aabb& centroidBounds) const {
    Split best;
    int bins = std::clamp(options_.bins, 2, kMaxBins);
    for (int axis = 0; axis < 3; ++axis) {
      float lo = centroidBounds.lo[axis], extent = centroidBounds.hi[axis] - lo;
      if (!(extent > 0)) continue;
      std::array<Aabb, kMaxBins> binBoxes{};
      std::array<uint32_t, kMaxBins> binCounts{};
      float scale = float(bins) / extent;
      for (uint32_t i = r.begin; i < r.end; ++i) {
        uint32_t p = order_[i];
        int b = std::min(bins - 1, int((centroids_[p][axis] - lo) * scale));
        binBoxes[size_t(b)].extend(boxes_[p]);
        ++binCounts[size_t(b)];
      }
      // Sweep from the right to get the area and count above each boundary.
      std::array<float, kMaxBins> rightCost{};
      Aabb acc;
      uint32_t count = 0;
      for (int b = bins - 1; b > 0; --b) {
        acc.extend(binBoxes[size_t(b)]);
        count += binCounts[size_t(b)];
        rightCost[size_t(b)] = acc.surfaceArea() * float(count);
      }
      acc = {};
      count = 0;
      for (int b = 0; b < bins - 1; ++b) {
        acc.extend(binBoxes[size_t(b)]);
        count += binCounts[size_t(b)];
        float cost = acc.surfaceArea() * float(count) + rightCost[size_t(b) + 1];
        if (count == 0 || count == r.size()) continue;
        if (best.axis < 0 || cost < best.cost) best = {axis, lo + float(b + 1) / scale, cost};
      }
    }
    return best;
  }

  uint32_t partition(Range r, const Split& split) {
    auto mid = std::partition(order_.begin() + r.begin, order_.begin() + r.end, [&](uint32_t p) {
      return centroids_[p][split.axis] < split.position;
    });
    return uint32_t(mid - order_.begin());
  }

  /// Median split on the widest centroid axis: for coincident centroids
  /// and for the depth limit, where SAH binning cannot separate.
  uint32_t medianSplit(Range r, int& axis) {
    Aabb cb = centroidBoundsOf(r);
    Vec3 e = cb.extent();
    axis = e.x >= e.y && e.x >= e.z ? 0 : (e.y >= e.z ? 1 : 2);
    uint32_t mid = r.begin + r.size() / 2;
    std::nth_element(
        order_.begin() + r.begin, order_.begin() + mid, order_.begin() + r.end,
        [&](uint32_t a, uint32_t b) { return centroids_[a][axis] < centroids_[b][axis]; });
    return mid;
  }

  void makeLeaf(BvhNode& node, Range r) {
    node.offset = r.begin;
    node.count = uint16_t(r.size());
    node.axis = 0;
  }

  void build(Bvh::Output& out, size_t index, Range r, int depth) {
    out.depth = std::max(out.depth, depth);
    Aabb bounds = boundsOf(r);
    out.nodes[index].lo = bounds.lo;
    out.nodes[index].hi = bounds.hi;
    if (r.size() <= uint32_t(std::max(1, options_.maxLeafSize)) && r.size() < kMaxLeaf) {
      makeLeaf(out.nodes[index], r);
      return;
    }
    int axis = 0;
    uint32_t mid = 0;
    bool forced = depth >= Bvh::kMaxDepth - 2;
    Split split = forced ? Split{} : bestSplit(r, centroidBoundsOf(r));
    if (split.axis >= 0) {
      float leafCost = options_.intersectionCost * float(r.size()) * bounds.surfaceArea();
      float splitCost =
          options_.traversalCost * bounds.surfaceArea() + options_.intersectionCost * split.cost;
      if (splitCost >= leafCost && r.size() < kMaxLeaf) {
        makeLeaf(out.nodes[index], r);
        return;
      }
      axis = split.axis;
      mid = partition(r, split);
    } else {
      mid = medianSplit(r, axis);
    }
    uint32_t left = uint32_t(out.nodes.size());
    out.nodes[index].offset = left;
    out.nodes[index].count = 0;
    out.nodes[index].axis = uint16_t(axis);
    out.nodes.emplace_back();
    out.nodes.emplace_back();
    build(out, left, {r.begin, mid}, depth + 1);
    build(out, left + 1, {mid, r.end}, depth + 1);
  }

  static constexpr int kMaxBins = 32;
  static constexpr uint32_t kMaxLeaf = 64;  // fits BvhNode::count with room to spare

  std::span<const Aabb> boxes_;
  BvhOptions options_;
  std::vector<Vec3> centroids_;
  std::vector<uint32_t> order_;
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

}  // namespace paprsek
