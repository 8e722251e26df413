#pragma once
// Packet traversal of the wide BVH with interval arithmetic (Wald, Boulos
// and Shirley 2007): the packet's rays as one range of origins and of
// reciprocal directions per axis, tested against all eight child boxes of
// a node in one SIMD step. Only at the leaves are the rays tested lane by
// lane, so a coherent packet pays for its walk about as much as one ray.

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#if defined(__AVX__)
#include <immintrin.h>
#endif

#include "render/accel/bvh_traverse.h"
#include "render/accel/wide_bvh.h"

namespace paprsek {

/// The active lanes' rays as intervals. Valid when every direction has the
/// same sign on each axis (no lane parallel to an axis).
struct PacketInterval {
  float oLo[3], oHi[3];  // origins
  float iLo[3], iHi[3];  // reciprocal directions, each range of one sign
  float tMin;            // the smallest tMin of the lanes
  // The packet's width at distance t is about originSpread + t * dirSpread
  // (the largest spread of an axis).
  float originSpread, dirSpread;
  /// Whether a box entered at tNear is worth testing lane by lane as well:
  /// when it is not much wider than the packet there, the interval takes
  /// in lanes that miss it (at the deep levels of incoherent packets, and
  /// near the origins of shadow rays from a surface). Wider boxes are
  /// entered on the interval alone. Either way no lane loses a box.
  bool checkLanes(float tNear, const Aabb& box) const {
    const Vec3 e = box.extent();
    return std::max({e.x, e.y, e.z}) < kLaneCheckRatio * (originSpread + tNear * dirSpread);
  }
  static constexpr float kLaneCheckRatio = 2;  // best of 0.5 to 4 on the mesh benchmark
};

namespace detail {

constexpr float kWideMiss = std::numeric_limits<float>::infinity();

template <int N>
float laneMin(const vfloat<N>& v, vmask<N> active) {
  vfloat<N> x(kWideMiss);
  where(active, x) = v;
  return vhmin(x);
}

template <int N>
float laneMax(const vfloat<N>& v, vmask<N> active) {
  vfloat<N> x(-kWideMiss);
  where(active, x) = v;
  return vhmax(x);
}

using WideLanes = vfloat<WideNode::kWidth>;

inline void prefetchNode(const WideNode& n) {
  const char* p = reinterpret_cast<const char*>(&n);
  for (size_t line = 0; line < sizeof(WideNode); line += 64) __builtin_prefetch(p + line);
}

PAPRSEK_SIMD_INLINE WideLanes wideLoad(const float* p) {
  return WideLanes(p, stdx::element_aligned);
}

/// Entry distance of the interval into each child box within (f.tMin,
/// far), +infinity where it misses. Every lane's own entry is at least the
/// interval's (rounding is monotonic), so no ray loses a box it reaches.
PAPRSEK_SIMD_INLINE WideLanes childEntries(const WideNode& n, const PacketInterval& f, float far) {
  const float* lo[3] = {n.loX, n.loY, n.loZ};
  const float* hi[3] = {n.hiX, n.hiY, n.hiZ};
  WideLanes tNear(f.tMin), tFar(far);
  for (int a = 0; a < 3; ++a) {
    const bool positive = f.iLo[a] > 0;
    const WideLanes nearPlane = wideLoad(positive ? lo[a] : hi[a]);
    const WideLanes farPlane = wideLoad(positive ? hi[a] : lo[a]);
    const WideLanes n0 = nearPlane - f.oHi[a], n1 = nearPlane - f.oLo[a];
    const WideLanes f0 = farPlane - f.oHi[a], f1 = farPlane - f.oLo[a];
    const float i0 = f.iLo[a], i1 = f.iHi[a];
    tNear = vmax(tNear, vmin(vmin(n0 * i0, n0 * i1), vmin(n1 * i0, n1 * i1)));
    tFar = vmin(tFar, vmax(vmax(f0 * i0, f0 * i1), vmax(f1 * i0, f1 * i1)));
  }
  where(!(tNear <= tFar), tNear) = kWideMiss;
  return tNear;
}

/// Bit k set when child k's entry `t[k]` is not a miss: one compare and
/// one move of the sign bits where the eight lanes fill an AVX register.
PAPRSEK_SIMD_INLINE unsigned enteredSlots(const WideLanes& t) {
#if defined(__AVX__)
  const __m256 v = static_cast<__m256>(t);
  return unsigned(_mm256_movemask_ps(_mm256_cmp_ps(v, _mm256_set1_ps(kWideMiss), _CMP_NEQ_OQ)));
#else
  unsigned bits = 0;
  for (int k = 0; k < WideNode::kWidth; ++k) bits |= unsigned(t[k] != kWideMiss) << k;
  return bits;
#endif
}

/// A child waiting on a wide walk's stack: its node, its slot there and
/// where the ray or packet enters it.
struct WideEntry {
  uint32_t node, slot;
  float tNear;
};

/// Pushes `e` among the entries pushed since `first`, by decreasing entry:
/// the nearest child of a node ends on top.
PAPRSEK_SIMD_INLINE void pushByEntry(WideEntry* stack, int first, int& top, WideEntry e) {
  int at = top++;
  while (at > first && stack[at - 1].tNear < e.tNear) stack[at] = stack[at - 1], --at;
  stack[at] = e;
}

}  // namespace detail

/// The interval of the active lanes of `p`; false when their directions
/// differ in sign on some axis (the caller then walks lane by lane).
template <int N>
bool packetInterval(const SlabPacket<N>& p, const vfloat<N>& tMin, vmask<N> active,
                    PacketInterval& f) {
  const vfloat<N>* o[3] = {&p.ox, &p.oy, &p.oz};
  const vfloat<N>* inv[3] = {&p.ix, &p.iy, &p.iz};
  for (int a = 0; a < 3; ++a) {
    f.oLo[a] = detail::laneMin<N>(*o[a], active), f.oHi[a] = detail::laneMax<N>(*o[a], active);
    f.iLo[a] = detail::laneMin<N>(*inv[a], active), f.iHi[a] = detail::laneMax<N>(*inv[a], active);
    const bool oneSign = (f.iLo[a] > 0 && f.iHi[a] < detail::kWideMiss) ||
                         (f.iHi[a] < 0 && f.iLo[a] > -detail::kWideMiss);
    if (!oneSign || !(f.oLo[a] > -detail::kWideMiss && f.oHi[a] < detail::kWideMiss)) return false;
  }
  f.tMin = detail::laneMin<N>(tMin, active);
  f.originSpread = f.dirSpread = 0;
  for (int a = 0; a < 3; ++a) {
    f.originSpread = std::max(f.originSpread, f.oHi[a] - f.oLo[a]);
    f.dirSpread = std::max(f.dirSpread, std::fabs(1 / f.iLo[a] - 1 / f.iHi[a]));
  }
  return true;
}

/// A leaf prefetch that fetches nothing.
struct NoLeafPrefetch {
  void operator()(uint32_t, uint32_t) const {}
};

/// As bvhTraversePacket, over the wide BVH: children nearest first, and a
/// child skipped once its entry lies beyond every active lane's tMax.
/// leaf(slots, reach) gets the lanes that reach the leaf's box and returns
/// the lanes that are finished. Children are prefetched as they are
/// pushed (the walk waits on memory more than on arithmetic on large
/// meshes); prefetchLeaf(firstSlot, count) does it for the caller's leaf data.
template <int N, class LeafFn, class PrefetchFn = NoLeafPrefetch>
PAPRSEK_SIMD_FLATTEN void wideTraversePacket(const WideBvh& bvh, const SlabPacket<N>& p,
                                             const PacketInterval& f, const vfloat<N>& tMin,
                                             const vfloat<N>& tMax, vmask<N> active, LeafFn&& leaf,
                                             PrefetchFn&& prefetchLeaf = {}) {
  if (bvh.empty() || stdx::none_of(active)) return;
  const std::span<const WideNode> nodes = bvh.nodes();
  detail::WideEntry stack[WideNode::kWidth * Bvh::kMaxDepth];
  int top = 0;
  float far = detail::laneMax<N>(tMax, active);
  auto expand = [&](uint32_t index) {
    const WideNode& n = nodes[index];
    const detail::WideLanes entries = detail::childEntries(n, f, far);
    alignas(32) float t[WideNode::kWidth];
    entries.copy_to(t, stdx::element_aligned);
    const int first = top;
    // Only the children entered, without a branch per slot (unused slots
    // hold empty boxes, which every interval misses).
    for (unsigned entered = detail::enteredSlots(entries); entered != 0; entered &= entered - 1) {
      const uint32_t k = uint32_t(std::countr_zero(entered));
      if (n.count[k] == 0)
        detail::prefetchNode(nodes[n.child[k]]);
      else
        prefetchLeaf(n.child[k], n.count[k]);
      detail::pushByEntry(stack, first, top, {index, k, t[k]});
    }
  };
  expand(0);
  while (top > 0) {
    const detail::WideEntry e = stack[--top];
    if (e.tNear > far) continue;
    const WideNode& n = nodes[e.node];
    const bool inner = n.count[e.slot] == 0;
    const Aabb box = n.box(int(e.slot));
    if (inner && !f.checkLanes(e.tNear, box)) {
      expand(n.child[e.slot]);
      continue;
    }
    const vmask<N> reach = active && slabHit(box.lo, box.hi, p, tMin, tMax);
    if (stdx::none_of(reach)) continue;
    if (inner) {
      expand(n.child[e.slot]);
      continue;
    }
    active = active && !leaf(leafSlots(n.child[e.slot], n.count[e.slot]), reach);
    if (stdx::none_of(active)) return;
    far = detail::laneMax<N>(tMax, active);
  }
}

}  // namespace paprsek
