#pragma once
// One ray through the wide BVH: the eight child boxes of a node in one SIMD
// slab test, the children entered nearest first.

#include <bit>
#include <cmath>
#include <limits>

#include "render/accel/wide_traverse.h"

namespace paprsek {

namespace detail {

/// Entry distance of the ray into each child box within (tMin, tMax),
/// +infinity where it misses. The planes are picked by the sign of the
/// reciprocal direction (so -0 counts as negative, and empty slots, with lo
/// above hi, miss); the new value goes first into vmax/vmin, which return
/// their second operand for a NaN, so that 0 * inf (a ray parallel to a
/// slab, on its plane) leaves that axis out rather than losing the box.
PAPRSEK_SIMD_INLINE WideLanes rayChildEntries(const WideNode& n, const SlabRay& r, float tMin,
                                              float tMax) {
  const float* lo[3] = {n.loX, n.loY, n.loZ};
  const float* hi[3] = {n.hiX, n.hiY, n.hiZ};
  const float origin[3] = {r.origin.x, r.origin.y, r.origin.z};
  const float inv[3] = {r.invDir.x, r.invDir.y, r.invDir.z};
  WideLanes tNear(tMin), tFar(tMax);
  for (int a = 0; a < 3; ++a) {
    const bool negative = std::signbit(inv[a]);
    const WideLanes nearPlane = wideLoad(negative ? hi[a] : lo[a]);
    const WideLanes farPlane = wideLoad(negative ? lo[a] : hi[a]);
    tNear = vmax((nearPlane - origin[a]) * inv[a], tNear);
    tFar = vmin((farPlane - origin[a]) * inv[a], tFar);
  }
  where(!(tNear <= tFar), tNear) = std::numeric_limits<float>::infinity();
  return tNear;
}

}  // namespace detail

/// As bvhTraverse over the wide BVH: leaf(slots, tMax) tests the primitives
/// of bvh.order()[slots], may lower tMax and returns true to stop (any-hit
/// queries). A child whose entry lies beyond tMax once it is popped is
/// skipped.
template <class LeafFn>
PAPRSEK_SIMD_FLATTEN void wideTraverseRay(const WideBvh& bvh, const Ray& ray, float tMin,
                                          float& tMax, LeafFn&& leaf) {
  if (bvh.empty()) return;
  const SlabRay r(ray);
  const std::span<const WideNode> nodes = bvh.nodes();
  detail::WideEntry stack[WideNode::kWidth * Bvh::kMaxDepth];
  int top = 0;
  auto expand = [&](uint32_t index) {
    const WideNode& n = nodes[index];
    const detail::WideLanes entries = detail::rayChildEntries(n, r, tMin, tMax);
    alignas(32) float t[WideNode::kWidth];
    entries.copy_to(t, stdx::element_aligned);
    const int first = top;
    for (unsigned entered = detail::enteredSlots(entries); entered != 0; entered &= entered - 1) {
      const uint32_t k = uint32_t(std::countr_zero(entered));
      detail::pushByEntry(stack, first, top, {index, k, t[k]});
    }
  };
  expand(0);
  while (top > 0) {
    const detail::WideEntry e = stack[--top];
    if (e.tNear > tMax) continue;
    const WideNode& n = nodes[e.node];
    if (n.count[e.slot] == 0) {
      expand(n.child[e.slot]);
    } else if (leaf(leafSlots(n.child[e.slot], n.count[e.slot]), tMax)) {
      return;
    }
  }
}

}  // namespace paprsek
