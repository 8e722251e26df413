#pragma once
// BVH traversal of SIMD ray packets, and the slab form of rays and packets
// that the walks share (single rays walk the wide BVH,
// wide_traverse_ray.h). The caller's leaf function tests the primitives and
// narrows tMax.

#include <span>

#include "render/accel/bvh.h"
#include "render/simd/lanes.h"

namespace paprsek {

/// A ray prepared for slab tests: its reciprocal direction.
struct SlabRay {
  Vec3 origin, invDir;

  explicit SlabRay(const Ray& r)
      : origin(r.origin), invDir{1.0f / r.dir.x, 1.0f / r.dir.y, 1.0f / r.dir.z} {}
};

/// A packet prepared for slab tests.
template <int N>
struct SlabPacket {
  vfloat<N> ox, oy, oz, ix, iy, iz;
  std::array<bool, 3> negative;  // of the first active lane: the packet's common order
};

/// The lanes whose rays reach the box [lo, hi] within (tMin, tMax).
template <int N>
PAPRSEK_SIMD_INLINE vmask<N> slabHit(Vec3 lo, Vec3 hi, const SlabPacket<N>& p,
                                     const vfloat<N>& tMin, const vfloat<N>& tMax) {
  vfloat<N> t0x = (lo.x - p.ox) * p.ix, t1x = (hi.x - p.ox) * p.ix;
  vfloat<N> t0y = (lo.y - p.oy) * p.iy, t1y = (hi.y - p.oy) * p.iy;
  vfloat<N> t0z = (lo.z - p.oz) * p.iz, t1z = (hi.z - p.oz) * p.iz;
  vfloat<N> enter = vmax(vmax(vmin(t0x, t1x), vmin(t0y, t1y)), vmax(vmin(t0z, t1z), tMin));
  vfloat<N> exit = vmin(vmin(vmax(t0x, t1x), vmax(t0y, t1y)), vmin(vmax(t0z, t1z), tMax));
  return enter <= exit;
}

template <int N>
PAPRSEK_SIMD_INLINE vmask<N> slabHit(const BvhNode& n, const SlabPacket<N>& p,
                                     const vfloat<N>& tMin, const vfloat<N>& tMax) {
  return slabHit(n.lo, n.hi, p, tMin, tMax);
}

/// Packet traversal: a node is entered when any active lane's ray reaches
/// it (thesis 3.1.6, rays on SIMD lanes sharing one walk of the tree).
/// leaf(slots, active) tests the primitives for the active lanes, may lower
/// tMax (the caller's, passed here by reference) and returns the lanes that
/// are finished (any-hit); traversal ends when no lane is left.
template <int N, class LeafFn>
PAPRSEK_SIMD_FLATTEN void bvhTraversePacket(const Bvh& bvh, const SlabPacket<N>& p,
                                            const vfloat<N>& tMin, const vfloat<N>& tMax,
                                            vmask<N> active, LeafFn&& leaf) {
  if (bvh.empty() || stdx::none_of(active)) return;
  const std::span<const BvhNode> nodes = bvh.nodes();
  uint32_t stack[Bvh::kMaxDepth];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const BvhNode& n = nodes[stack[--top]];
    vmask<N> reach = active && slabHit(n, p, tMin, tMax);
    if (stdx::none_of(reach)) continue;
    if (n.isLeaf()) {
      active = active && !leaf(leafSlots(n.offset, n.count), reach);
      if (stdx::none_of(active)) return;
      continue;
    }
    bool neg = p.negative[n.axis];
    stack[top++] = n.offset + (neg ? 0 : 1);  // far child first on the stack
    stack[top++] = n.offset + (neg ? 1 : 0);
  }
}

}  // namespace paprsek
