// Builds a mesh's hierarchy: binned SAH over triangle centroids, then
// median splits past a depth limit so traversal's fixed stack always fits.

#include <algorithm>
#include <limits>

#include "render/geometry/mesh_node.h"

namespace paprsek {

using detail::kMeshMaxLeaf;

class Mesh::Builder {
 public:
  explicit Builder(Mesh& mesh) : order_(mesh.order_), nodes_(mesh.nodes_) {
    const MeshData& data = mesh.data_;
    const size_t n = data.triangles.size();
    boxes_.resize(n);
    centroids_.resize(n);
    order_.resize(n);
    for (size_t i = 0; i < n; ++i) {
      for (uint32_t v : data.triangles[i]) boxes_[i].extend(data.positions[v]);
      centroids_[i] = boxes_[i].center();
      order_[i] = static_cast<uint32_t>(i);
    }
    nodes_.reserve(2 * n / kMeshMaxLeaf + 1);
  }

  void build(uint32_t begin, uint32_t end, int depth) {
    const size_t self = nodes_.size();
    nodes_.emplace_back();
    Aabb box, centres;
    for (uint32_t i = begin; i < end; ++i) {
      box.extend(boxes_[order_[i]]);
      centres.extend(centroids_[order_[i]]);
    }
    nodes_[self].box = box;
    if (end - begin <= kMeshMaxLeaf) {
      nodes_[self].index = begin;
      nodes_[self].count = static_cast<uint16_t>(end - begin);
      return;
    }
    const Vec3 e = centres.extent();
    const int axis = e.x >= e.y && e.x >= e.z ? 0 : (e.y >= e.z ? 1 : 2);
    uint32_t mid =
        depth < detail::kMeshSahDepth && e[axis] > 0 ? sahSplit(begin, end, centres, axis) : begin;
    if (mid <= begin || mid >= end) mid = medianSplit(begin, end, axis);
    nodes_[self].axis = static_cast<uint16_t>(axis);
    build(begin, mid, depth + 1);
    nodes_[self].index = static_cast<uint32_t>(nodes_.size());
    build(mid, end, depth + 1);
  }

 private:
  static constexpr int kBins = 16;

  int binOf(uint32_t tri, const Aabb& centres, int axis) const {
    const float f = (centroids_[tri][axis] - centres.lo[axis]) / centres.extent()[axis];
    return std::clamp(static_cast<int>(f * kBins), 0, kBins - 1);
  }

  /// Partitions at the cheapest bin boundary; returns where the right side
  /// starts (begin when no boundary separates anything).
  uint32_t sahSplit(uint32_t begin, uint32_t end, const Aabb& centres, int axis) {
    Aabb bins[kBins];
    uint32_t counts[kBins] = {};
    for (uint32_t i = begin; i < end; ++i) {
      const int b = binOf(order_[i], centres, axis);
      bins[b].extend(boxes_[order_[i]]);
      ++counts[b];
    }
    float rightCost[kBins] = {};  // surface area * triangles of bins b.. on
    Aabb acc;
    uint32_t n = 0;
    for (int b = kBins - 1; b > 0; --b) {
      acc.extend(bins[b]), n += counts[b];
      rightCost[b] = acc.surfaceArea() * static_cast<float>(n);
    }
    acc = Aabb{}, n = 0;
    int best = -1;
    float bestCost = std::numeric_limits<float>::infinity();
    for (int b = 0; b < kBins - 1; ++b) {  // split after bin b
      acc.extend(bins[b]), n += counts[b];
      if (n == 0 || n == end - begin) continue;
      const float cost = acc.surfaceArea() * static_cast<float>(n) + rightCost[b + 1];
      if (cost < bestCost) bestCost = cost, best = b;
    }
    if (best < 0) return begin;
    auto it = std::partition(order_.begin() + begin, order_.begin() + end,
                             [&](uint32_t t) { return binOf(t, centres, axis) <= best; });
    return static_cast<uint32_t>(it - order_.begin());
  }

  uint32_t medianSplit(uint32_t begin, uint32_t end, int axis) {
    const uint32_t mid = begin + (end - begin) / 2;
    std::nth_element(
        order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
        [&](uint32_t a, uint32_t b) { return centroids_[a][axis] < centroids_[b][axis]; });
    return mid;
  }

  std::vector<Aabb> boxes_;
  std::vector<Vec3> centroids_;
  std::vector<uint32_t>& order_;
  std::vector<Node>& nodes_;
};

void Mesh::buildHierarchy() {
  Builder(*this).build(0, static_cast<uint32_t>(data_.triangles.size()), 0);
}

}  // namespace paprsek
