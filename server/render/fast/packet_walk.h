#pragma once
// The packet walk shared by FastScene's packet queries: the leaves of one
// part that a packet's active lanes reach.

#include "render/accel/bvh_traverse.h"
#include "render/accel/wide_traverse.h"
#include "render/fast/fast_scene_impl.h"

namespace paprsek::fast {

/// The packet for slab tests, in the first active lane's order.
template <int N>
SlabPacket<N> slabPacket(const RayPacket<N>& r, vmask<N> active) {
  SlabPacket<N> p{r.ox, r.oy, r.oz, 1.0f / r.dx, 1.0f / r.dy, 1.0f / r.dz, {}};
  int lead = stdx::find_first_set(active);
  p.negative = {r.dx[lead] < 0, r.dy[lead] < 0, r.dz[lead] < 0};
  return p;
}

/// Prefetches the caller's leaf data of slots [first, first + count), an
/// array in leaf order.
template <class T>
struct PrefetchSlots {
  const T* data;
  void operator()(uint32_t first, uint32_t count) const {
    const char* p = reinterpret_cast<const char*>(data + first);
    for (size_t line = 0; line < count * sizeof(T); line += 64) __builtin_prefetch(p + line);
  }
};

/// Runs `leaf(slots, reach)` over the leaves the active lanes reach (the
/// parts are in leaf order: the slots are the primitives' indices): all
/// primitives at once in a part tested whole, else the wide BVH when the
/// lanes' directions agree in sign (primary and shadow packets), else the
/// binary one. The KD-tree has no packet walk: its lanes go one by one.
/// `prefetch(first, count)` is called for each leaf the walk pushes.
template <int N, class LeafFn, class PrefetchFn>
void forEachLeaf(const Part& part, const RayPacket<N>& r, vmask<N> active, LeafFn&& leaf,
                 PrefetchFn&& prefetch) {
  if (part.testWhole) {
    if (!part.bounded.empty()) leaf(leafSlots(0, uint32_t(part.bounded.size())), active);
    return;
  }
  const SlabPacket<N> p = slabPacket(r, active);
  PacketInterval interval;
  if (!part.wide.empty() && packetInterval(p, r.tMin, active, interval))
    wideTraversePacket(part.wide, p, interval, r.tMin, r.tMax, active, leaf, prefetch);
  else
    bvhTraversePacket(part.bvh, p, r.tMin, r.tMax, active, leaf);
}

/// forEachLeaf prefetching the packed primitives of the leaves it pushes,
/// but in parts with sphere columns, whose leaves' tests read the columns:
/// those come as soon unasked. paprsek-bench --section objects, a million
/// spheres: the image's rays 12.7 ms with each pushed leaf's columns
/// prefetched, 12.3 ms with none; prefetching only the next leaf on the
/// stack as a leaf is taken off it, 12.95 against 12.65 ms for the frame.
template <int N, class LeafFn>
void forEachLeaf(const Part& part, const RayPacket<N>& r, vmask<N> active, LeafFn&& leaf) {
  if (!part.columns.empty())
    forEachLeaf(part, r, active, leaf, NoLeafPrefetch{});
  else
    forEachLeaf(part, r, active, leaf, PrefetchSlots<PackedPrimitive>{part.packed.data()});
}

}  // namespace paprsek::fast
