#pragma once
// Bounding volume hierarchy (thesis 3.1.3): binned surface-area-heuristic
// build over primitive boxes, flattened into one aligned node array with
// each node's children side by side.

#include <cstdint>
#include <span>
#include <vector>

#include "render/math/aabb.h"

namespace paprsek {

struct alignas(32) BvhNode {
  Vec3 lo;
  uint32_t offset;  // inner: index of the first child (the second follows); leaf: first slot
  Vec3 hi;
  uint16_t count;  // leaf: number of primitives; 0 for inner nodes
  uint16_t axis;   // inner: the split axis, for near-first traversal order

  bool isLeaf() const { return count != 0; }
};
static_assert(sizeof(BvhNode) == 32);

/// The slots [first, first + count) of one leaf, as a walk hands them to
/// its caller: positions in order(), which are the primitives' own indices
/// once the caller has renumbered the structure into leaf order (so that a
/// walk reads no index array on its way to the primitives).
/// (A plain range: clang before 16 cannot compile libstdc++ 12's
/// iota_view.)
struct LeafSlots {
  struct Iterator {
    uint32_t slot;
    uint32_t operator*() const { return slot; }
    Iterator& operator++() { return ++slot, *this; }
    bool operator==(const Iterator&) const = default;
  };
  uint32_t first = 0, count = 0;
  Iterator begin() const { return {first}; }
  Iterator end() const { return {first + count}; }
};

inline LeafSlots leafSlots(uint32_t first, uint32_t count) { return {first, count}; }

struct BvhOptions {
  int maxLeafSize = 4;
  int bins = 16;
  float traversalCost = 1.0f;  // relative to one primitive test
  float intersectionCost = 1.0f;
};

class Bvh {
 public:
  static constexpr int kMaxDepth = 64;  // traversal stacks hold this many entries

  Bvh() = default;
  /// Builds over primitives with the given bounds (finite, non-empty).
  static Bvh build(std::span<const Aabb> boxes, const BvhOptions& options = {});

  std::span<const BvhNode> nodes() const { return nodes_; }
  /// Primitive index for each leaf slot.
  std::span<const uint32_t> order() const { return order_; }
  bool empty() const { return nodes_.empty(); }
  int depth() const { return depth_; }
  /// For a caller that has put its primitives in leaf order (primitive i
  /// moved to the slot of i in order()): order() becomes the identity, so
  /// each leaf's primitives lie side by side in memory.
  void renumberInLeafOrder();

  /// What a builder produces.
  struct Output {
    std::vector<BvhNode> nodes;
    std::vector<uint32_t> order;
    int depth = 0;
  };

 private:
  std::vector<BvhNode> nodes_;
  std::vector<uint32_t> order_;
  int depth_ = 0;
};

}  // namespace paprsek
