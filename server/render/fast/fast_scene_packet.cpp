// FastScene's packet queries: unbounded primitives against the whole
// packet, then one shared walk of each acceleration structure.

#include "render/accel/bvh_traverse.h"
#include "render/fast/fast_scene_impl.h"
#include "render/fast/packet_kernels.h"

namespace paprsek {
namespace {

using fast::Part;

template <int N>
SlabPacket<N> slabPacket(const RayPacket<N>& r, vmask<N> active) {
  SlabPacket<N> p{r.ox, r.oy, r.oz, 1.0f / r.dx, 1.0f / r.dy, 1.0f / r.dz, {}};
  int lead = stdx::find_first_set(active);
  p.negative = {r.dx[lead] < 0, r.dy[lead] < 0, r.dz[lead] < 0};
  return p;
}

int32_t idOf(int partIndex, bool unbounded, uint32_t index) {
  return (partIndex ? fast::kPartBit : 0) | (unbounded ? fast::kUnboundedBit : 0) | int32_t(index);
}

/// Runs `leaf(slots, reach)` over the leaves the active lanes reach. The
/// KD-tree has no packet walk: its lanes go one by one.
template <int N, class LeafFn>
void forEachLeaf(const Part& part, RayPacket<N>& r, vmask<N> active, LeafFn&& leaf) {
  bvhTraversePacket(part.bvh, slabPacket(r, active), r.tMin, r.tMax, active, leaf);
}

}  // namespace

template <int N>
void FastScene::intersect(RayPacket<N>& r, vmask<N> active, TraceCounters& c) const {
  if (stdx::none_of(active)) return;
  for (int pi = 0; pi < 2; ++pi) {
    const Part& part = *impl_->parts[pi];
    for (uint32_t i = 0; i < part.unbounded.size(); ++i)
      fast::testPacket(part.unbounded[i], idOf(pi, true, i), r, active, c);
  }
  for (int pi = 0; pi < 2; ++pi) {
    const Part& part = *impl_->parts[pi];
    if (part.accel != AccelKind::Bvh) {
      intersectLanes(r, active, pi, c);
      continue;
    }
    forEachLeaf(part, r, active, [&](std::span<const uint32_t> prims, vmask<N> reach) {
      for (uint32_t index : prims)
        fast::testPacket(part.bounded[index], idOf(pi, false, index), r, reach, c);
      return vmask<N>(false);
    });
  }
}

template <int N>
vmask<N> FastScene::occluded(const RayPacket<N>& packet, vmask<N> active, TraceCounters& c) const {
  vmask<N> blocked(false);
  if (stdx::none_of(active)) return blocked;
  RayPacket<N> r = packet;  // hits shorten its tMax; the caller's stays as given
  for (const auto& part : impl_->parts)
    for (const fast::Primitive& p : part->unbounded) {
      blocked = blocked || fast::testPacket(p, 0, r, active && !blocked, c);
      if (stdx::all_of(blocked || !active)) return blocked;
    }
  for (int pi = 0; pi < 2; ++pi) {
    const Part& part = *impl_->parts[pi];
    vmask<N> open = active && !blocked;
    if (stdx::none_of(open)) break;
    if (part.accel != AccelKind::Bvh) {
      blocked = blocked || occludedLanes(r, open, pi, c);
      continue;
    }
    forEachLeaf(part, r, open, [&](std::span<const uint32_t> prims, vmask<N> reach) {
      for (uint32_t index : prims) {
        blocked = blocked || fast::testPacket(part.bounded[index], 0, r, reach && !blocked, c);
        if (stdx::all_of(blocked || !reach)) break;
      }
      return blocked;
    });
  }
  return blocked;
}

template <int N>
void FastScene::intersectLanes(RayPacket<N>& r, vmask<N> active, int part, TraceCounters& c) const {
  for (int lane = 0; lane < N; ++lane) {
    if (!active[lane]) continue;
    PrimHit h{r.tMax[lane], r.prim[lane], r.u[lane], r.v[lane]};
    if (!intersectPart(part, r.ray(lane), r.tMin[lane], h, c)) continue;
    r.tMax[lane] = h.t, r.prim[lane] = h.prim, r.u[lane] = h.u, r.v[lane] = h.v;
  }
}

template <int N>
vmask<N> FastScene::occludedLanes(const RayPacket<N>& r, vmask<N> active, int part,
                                  TraceCounters& c) const {
  vmask<N> blocked(false);
  for (int lane = 0; lane < N; ++lane)
    if (active[lane]) blocked[lane] = occludedPart(part, r.ray(lane), r.tMin[lane], r.tMax[lane], c);
  return blocked;
}

#define PAPRSEK_PACKET_WIDTH(N)                                                              \
  template void FastScene::intersect<N>(RayPacket<N>&, vmask<N>, TraceCounters&) const;     \
  template vmask<N> FastScene::occluded<N>(const RayPacket<N>&, vmask<N>, TraceCounters&)   \
      const;
PAPRSEK_PACKET_WIDTH(4)
PAPRSEK_PACKET_WIDTH(8)
PAPRSEK_PACKET_WIDTH(16)
#undef PAPRSEK_PACKET_WIDTH

}  // namespace paprsek
