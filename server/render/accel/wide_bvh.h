#pragma once
// A wide BVH: the binary SAH BVH collapsed into nodes of up to eight
// children whose boxes lie side by side (structure of arrays), so that one
// SIMD test checks a whole ray packet against every child at once.

#include <cstdint>
#include <span>
#include <vector>

#include "render/accel/bvh.h"

namespace paprsek {

// The boxes stay full floats: quantised to 8 bits on a grid of the node's
// box (two cache lines a node instead of four) they made the 1M-triangle
// knot's single rays about a fifth slower and its packets no faster on the
// development machine; the decoding costs more than the memory saved.
struct alignas(64) WideNode {
  static constexpr int kWidth = 8;
  // Child boxes; unused slots hold an empty box (lo = +inf, hi = -inf).
  float loX[kWidth], loY[kWidth], loZ[kWidth];
  float hiX[kWidth], hiY[kWidth], hiZ[kWidth];
  uint32_t child[kWidth];  // inner child: its node index; leaf: first slot of order()
  uint16_t count[kWidth];  // leaf: number of primitives; 0 for an inner child
  uint32_t used = 0;       // children in use, from slot 0

  Aabb box(int slot) const {  // in the header: the walks call it for every child they enter
    return {{loX[slot], loY[slot], loZ[slot]}, {hiX[slot], hiY[slot], hiZ[slot]}};
  }
};

class WideBvh {
 public:
  WideBvh() = default;
  /// Collapses `bvh`: each wide node takes the binary node's children and
  /// keeps opening the largest inner one until eight children are reached.
  static WideBvh collapse(const Bvh& bvh);

  std::span<const WideNode> nodes() const { return nodes_; }
  /// Primitive index for each leaf slot (the binary BVH's order).
  std::span<const uint32_t> order() const { return order_; }
  bool empty() const { return nodes_.empty(); }
  /// Levels of wide nodes; traversal stacks hold kWidth entries per level.
  int depth() const { return depth_; }

 private:
  uint32_t collapseNode(const Bvh& bvh, uint32_t binary, int depth);

  std::vector<WideNode> nodes_;
  std::vector<uint32_t> order_;
  int depth_ = 0;
};

}  // namespace paprsek
