#pragma once
// One ray against a leaf's spheres side by side, one sphere per SIMD lane.
// Among many small spheres only a few of a packet's rays reach each leaf
// (about three of sixteen among a million): testing each sphere against
// the whole packet then leaves most lanes idle, while testing each of those
// few rays against all the leaf's spheres at once fills them, and primary
// and shadow rays read the same compact columns. The kernels are the
// packet ones (sphereHitsOf and the like), given the ray on every lane and
// one sphere per lane.

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>

#include "render/accel/bvh.h"
#include "render/core/counters.h"
#include "render/fast/eye_kernels.h"
#include "render/fast/fast_scene_impl.h"
#include "render/fast/packet_kernels.h"
#include "render/fast/primary_frame.h"
#include "render/fast/sphere_columns.h"

namespace paprsek::fast {

using ColumnLanes = vfloat<SphereColumns::kWidth>;
using ColumnMask = vmask<SphereColumns::kWidth>;

/// Whether a leaf of spheres reached by `lanes` of a packet is better
/// tested lane by lane against its spheres side by side: when that takes no
/// more tests (a chunk of spheres for one lane) than testing sphere by
/// sphere (all lanes against one sphere).
template <int N>
PAPRSEK_SIMD_INLINE bool fewLanes(const SphereColumns& s, vmask<N> lanes, LeafSlots prims) {
  const uint32_t chunks = (prims.count + SphereColumns::kWidth - 1) / SphereColumns::kWidth;
  return !s.empty() && uint32_t(stdx::popcount(lanes)) * chunks <= prims.count;
}

/// One ray with its values on every lane, for the sphere kernels
/// (sphereHitsOf and the like) against a chunk of spheres, and the
/// reciprocal of its direction squared, which spares them a division per
/// lane (overLength2).
struct LaneRay {
  ColumnLanes ox, oy, oz, dx, dy, dz, tMin, tMax, invLength2;

  LaneRay(float x, float y, float z, float u, float v, float w, float near, float far)
      : ox(x),
        oy(y),
        oz(z),
        dx(u),
        dy(v),
        dz(w),
        tMin(near),
        tMax(far),
        invLength2(1 / (u * u + v * v + w * w)) {}
};

/// x / a by the ray's 1 / a (packet_kernels.h).
PAPRSEK_SIMD_INLINE ColumnLanes overLength2(const LaneRay& r, const ColumnLanes& x,
                                            const ColumnLanes&) {
  return x * r.invLength2;
}

/// A single ray on every lane.
inline LaneRay laneRayOf(const Ray& r, float tMin, float tMax) {
  return {r.origin.x, r.origin.y, r.origin.z, r.dir.x, r.dir.y, r.dir.z, tMin, tMax};
}

/// A packet's rays as plain arrays, read lane by lane (taken out of a
/// vector register one lane at a time, each value costs a round trip).
template <int N>
struct PacketLanes {
  alignas(64) float ox[N], oy[N], oz[N], dx[N], dy[N], dz[N], tMin[N], tMax[N];

  PAPRSEK_SIMD_INLINE explicit PacketLanes(const RayPacket<N>& r) {
    r.ox.copy_to(ox, stdx::element_aligned), r.oy.copy_to(oy, stdx::element_aligned);
    r.oz.copy_to(oz, stdx::element_aligned), r.dx.copy_to(dx, stdx::element_aligned);
    r.dy.copy_to(dy, stdx::element_aligned), r.dz.copy_to(dz, stdx::element_aligned);
    r.tMin.copy_to(tMin, stdx::element_aligned), r.tMax.copy_to(tMax, stdx::element_aligned);
  }
  LaneRay operator[](int lane) const {
    return {ox[lane], oy[lane], oz[lane], dx[lane], dy[lane], dz[lane], tMin[lane], tMax[lane]};
  }
};

/// The lanes of a mask as bits, lane k at bit k.
template <int N>
PAPRSEK_SIMD_INLINE unsigned laneBits(vmask<N> m) {
  unsigned bits = 0;
  for (int k = 0; k < N; ++k) bits |= unsigned(m[k]) << k;
  return bits;
}

/// The eye-relative terms of the sphere in `slot`, as eyeSphere works them out.
inline EyeSphere eyeSphere(const SphereColumns& s, uint32_t slot, Vec3 eye) {
  const Vec3 p = Vec3{s.x[slot], s.y[slot], s.z[slot]} - eye;
  return {p, dot(p, p) - s.r2[slot], s.r2[slot]};
}

/// The spheres of slots [at, at + kWidth) as lanes, those from `count` on
/// masked off.
struct ColumnChunk {
  ColumnLanes x, y, z, r2;
  ColumnMask valid;

  PAPRSEK_SIMD_INLINE ColumnChunk(const SphereColumns& s, uint32_t at, uint32_t count)
      : x(&s.x[at], stdx::element_aligned),
        y(&s.y[at], stdx::element_aligned),
        z(&s.z[at], stdx::element_aligned),
        r2(&s.r2[at], stdx::element_aligned),
        valid(ColumnLanes([](int k) { return float(k); }) < float(count)) {}
};

/// The first sphere whose surface the ray's segment crosses, or -1.
PAPRSEK_SIMD_INLINE int firstCrossed(const ColumnChunk& s, const LaneRay& ray) {
  const ColumnMask crossed = s.valid && sphereCrossedOf(ray, s.x, s.y, s.z, s.r2);
  return stdx::any_of(crossed) ? stdx::find_first_set(crossed) : -1;
}

/// Of the spheres `hit` at distances `root`, the nearest's lane (the first
/// of equals, as the packet path keeps) with its distance into `t`, or -1.
PAPRSEK_SIMD_INLINE int nearestLane(ColumnMask hit, ColumnLanes root, float& t) {
  if (stdx::none_of(hit)) return -1;
  where(!hit, root) = std::numeric_limits<float>::infinity();
  t = vhmin(root);
  return stdx::find_first_set(hit && root == t);
}

/// The nearest sphere the ray hits within its segment, or -1, with its
/// distance in `t`.
PAPRSEK_SIMD_INLINE int nearestHit(const ColumnChunk& s, const LaneRay& ray, float& t) {
  ColumnLanes root;
  return nearestLane(s.valid && sphereHitsOf(ray, s.x, s.y, s.z, s.r2, root), root, t);
}

/// As nearestHit for an eye ray (unit direction from `eye`), with the
/// spheres' eye-relative terms worked out here as eyeSphere does.
PAPRSEK_SIMD_INLINE int nearestEyeHit(const ColumnChunk& s, Vec3 eye, const LaneRay& ray,
                                      float& t) {
  const ColumnLanes px = s.x - eye.x, py = s.y - eye.y, pz = s.z - eye.z;
  const ColumnLanes c = px * px + py * py + pz * pz - s.r2;
  ColumnLanes root;
  return nearestLane(s.valid && eyeSphereHitsOf(ray, px, py, pz, c, s.r2, root), root, t);
}

/// The slot of the nearest sphere of leaf `prims` that the ray hits within
/// its segment, or -1, with its distance in `nearest`. `hitIn(chunk, ray,
/// t)` is nearestHit or nearestEyeHit.
template <class HitIn>
PAPRSEK_SIMD_INLINE int64_t nearestSlot(const SphereColumns& s, LeafSlots prims, LaneRay ray,
                                        float& nearest, TraceCounters& c, HitIn&& hitIn) {
  const uint32_t end = prims.first + prims.count;
  int64_t slot = -1;
  for (uint32_t at = prims.first; at < end; at += SphereColumns::kWidth) {
    float t = 0;
    const int k = hitIn(ColumnChunk(s, at, end - at), ray, t);
    if (k >= 0) nearest = t, ray.tMax = t, slot = int64_t(at) + k;
  }
  c.intersectionTests += prims.count;
  return slot;
}

/// The slot of the first sphere of leaf `prims` whose surface the ray's
/// segment crosses, or -1.
PAPRSEK_SIMD_INLINE int64_t crossedSlot(const SphereColumns& s, LeafSlots prims, const LaneRay& ray,
                                        TraceCounters& c) {
  const uint32_t end = prims.first + prims.count;
  for (uint32_t at = prims.first; at < end; at += SphereColumns::kWidth) {
    c.intersectionTests += std::min<uint32_t>(end - at, SphereColumns::kWidth);
    const int k = firstCrossed(ColumnChunk(s, at, end - at), ray);
    if (k >= 0) return int64_t(at) + k;
  }
  return -1;
}

/// Each of `lanes` against the spheres of leaf `prims` of part `pi`, its
/// nearest hit committed into `r` (see nearestSlot).
template <int N, class HitIn>
PAPRSEK_SIMD_INLINE void nearestInColumns(const SphereColumns& s, int pi, LeafSlots prims,
                                          RayPacket<N>& r, vmask<N> lanes, TraceCounters& c,
                                          HitIn&& hitIn) {
  const PacketLanes<N> rays(r);
  for (unsigned bits = laneBits<N>(lanes); bits != 0; bits &= bits - 1) {
    const int lane = std::countr_zero(bits);
    float nearest = 0;
    const int64_t slot = nearestSlot(s, prims, rays[lane], nearest, c, hitIn);
    if (slot < 0) continue;
    // Blended in rather than stored lane by lane: the vectors stay in registers.
    const vmask<N> only = vfloat<N>([](int k) { return float(k); }) == float(lane);
    commit(r, only, primitiveId(pi, false, size_t(slot)), vfloat<N>(nearest), vfloat<N>(0.0f),
           vfloat<N>(0.0f));
  }
}

/// The lanes of `lanes` whose segments a sphere of leaf `prims` of part
/// `pi` blocks, the last blocker into `blocker` (when given). The spheres'
/// shadow cones are not tested first: on the lanes as spheres, a cone would
/// cost as much as the test it spares.
template <int N>
PAPRSEK_SIMD_INLINE vmask<N> blockedInColumns(const SphereColumns& s, int pi, LeafSlots prims,
                                              const RayPacket<N>& r, vmask<N> lanes,
                                              int32_t* blocker, TraceCounters& c) {
  vmask<N> blocked(false);
  const PacketLanes<N> rays(r);
  for (unsigned bits = laneBits<N>(lanes); bits != 0; bits &= bits - 1) {
    const int lane = std::countr_zero(bits);
    const int64_t slot = crossedSlot(s, prims, rays[lane], c);
    if (slot < 0) continue;
    blocked[lane] = true;
    if (blocker) *blocker = primitiveId(pi, false, size_t(slot));
  }
  return blocked;
}

/// One ray against the spheres of leaf `prims` of part `pi`: the nearest
/// it hits within (tMin, hit.t), into `hit`.
inline bool nearestInColumns(const SphereColumns& s, int pi, LeafSlots prims, const Ray& ray,
                             float tMin, PrimHit& hit, TraceCounters& c) {
  float nearest = 0;
  const int64_t slot = nearestSlot(
      s, prims, laneRayOf(ray, tMin, hit.t), nearest, c,
      [](const ColumnChunk& chunk, const LaneRay& r, float& t) { return nearestHit(chunk, r, t); });
  if (slot < 0) return false;
  hit = {nearest, primitiveId(pi, false, size_t(slot)), 0, 0};
  return true;
}

/// Whether a sphere of leaf `prims` crosses the ray's segment (tMin, tMax).
inline bool crossedInColumns(const SphereColumns& s, LeafSlots prims, const Ray& ray, float tMin,
                             float tMax, TraceCounters& c) {
  return crossedSlot(s, prims, laneRayOf(ray, tMin, tMax), c) >= 0;
}

}  // namespace paprsek::fast
