#pragma once
// KD-tree (thesis 3.1.3): axis-aligned split planes chosen by the surface
// area heuristic; primitives that straddle a plane are referenced from
// both sides. An option beside the BVH so the thesis's claim that the
// KD-tree is the best structure for ray tracing can be measured.

#include <cstdint>
#include <span>
#include <vector>

#include "render/math/aabb.h"

namespace paprsek {

/// 8 bytes: inner nodes keep the split and the index of their two children
/// (side by side); leaves keep a range of primitive references.
struct KdNode {
  uint32_t bits;  // low 2 bits: axis 0..2 for inner nodes, 3 for leaves; the rest: index or count
  union {
    float split;      // inner
    uint32_t offset;  // leaf: first entry of KdTree::refs()
  };

  bool isLeaf() const { return (bits & 3u) == 3u; }
  int axis() const { return int(bits & 3u); }
  uint32_t children() const { return bits >> 2; }  // inner: below = children(), above = +1
  uint32_t count() const { return bits >> 2; }     // leaf
};
static_assert(sizeof(KdNode) == 8);

struct KdOptions {
  float traversalCost = 1.0f;
  float intersectionCost = 1.5f;
  float emptyBonus = 0.2f;  // SAH discount for cutting off empty space
  int maxLeafSize = 4;      // nodes with at most this many primitives are leaves
  int maxDepth = 0;         // 0: 8 + 1.3 log2(N), the usual bound; capped at kMaxDepth
};

class KdTree {
 public:
  static constexpr int kMaxDepth = 64;  // traversal stacks hold this many entries

  KdTree() = default;
  /// Builds over primitives with the given bounds (finite; empty or NaN
  /// boxes are skipped, as nothing can hit them). None left: an empty tree.
  static KdTree build(std::span<const Aabb> boxes, const KdOptions& options = {});

  std::span<const KdNode> nodes() const { return nodes_; }
  std::span<const uint32_t> refs() const { return refs_; }
  /// The union of the boxes; traversal clips rays to it.
  const Aabb& bounds() const { return bounds_; }
  bool empty() const { return nodes_.empty(); }
  /// Depth of the deepest leaf (root: 0); at most kMaxDepth.
  int depth() const { return depth_; }

 private:
  std::vector<KdNode> nodes_;
  std::vector<uint32_t> refs_;
  Aabb bounds_;
  int depth_ = 0;
};

}  // namespace paprsek
