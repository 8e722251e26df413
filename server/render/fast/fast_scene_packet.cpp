// FastScene's packet queries: unbounded primitives against the whole
// packet, then one shared walk of each acceleration structure.

#include <optional>

#include "render/core/tracer.h"
#include "render/fast/column_kernels.h"
#include "render/fast/light_buffer_query.h"
#include "render/fast/packet_kernels.h"
#include "render/fast/packet_walk.h"

namespace paprsek {
namespace {

using fast::forEachLeaf;
using fast::Part;

/// Lanes whose origin is not strictly on the light's side of the plane:
/// only their way to the light can cross it (a segment between two points
/// strictly on one side stays there).
template <int N>
vmask<N> acrossPlane(const RayPacket<N>& r, const fast::Primitive& plane, Vec3 light) {
  const Vec3 p = plane.a, n = plane.b;
  const float lightSide = dot(light - p, n);
  const vfloat<N> side = (r.ox - p.x) * n.x + (r.oy - p.y) * n.y + (r.oz - p.z) * n.z;
  if (lightSide > 0) return side <= 0;
  if (lightSide < 0) return side >= 0;
  return side == side;  // the light is on the plane: every lane may cross
}

/// The lanes of `lanes` whose way to `light` may cross the sphere: those
/// whose direction seen from the light lies in the sphere's cone from there
/// (thesis 3.1.5, shadow volumes). The ray starts off its point by up to
/// kRayEpsilon and the rounding of the test is allowed for, so no lane the
/// sphere blocks is dropped; a light inside or at the sphere keeps every lane.
template <int N>
vmask<N> inSphereCone(const RayPacket<N>& r, vmask<N> lanes, Vec3 center, float radius,
                      Vec3 light) {
  const Vec3 toCenter = center - light;
  const float d2 = dot(toCenter, toCenter), rr = radius + 2 * kRayEpsilon;
  if (!(d2 > 1.01f * rr * rr)) return lanes;
  // Seen from the light the direction is -d: in the cone when the cosine to
  // the centre, k / (|d| |toCenter|), exceeds that of the cone's half-angle,
  // sqrt(1 - rr^2 / d2).
  const vfloat<N> k = -(r.dx * toCenter.x + r.dy * toCenter.y + r.dz * toCenter.z);
  const vfloat<N> dd = r.dx * r.dx + r.dy * r.dy + r.dz * r.dz;
  constexpr float kSlack = 1e-5f;  // of d2: the rounding of d2, k and dd
  return lanes && k > 0 && k * k >= ((1 - kSlack) * d2 - rr * rr) * dd;
}

/// The largest extent of an axis over the active lanes' points.
template <int N>
float spreadOf(const vfloat<N>& x, const vfloat<N>& y, const vfloat<N>& z, vmask<N> active) {
  float spread = 0;
  for (const vfloat<N>* c : {&x, &y, &z})
    spread = std::max(spread, detail::laneMax<N>(*c, active) - detail::laneMin<N>(*c, active));
  return spread;
}

/// Shadow rays towards one point light end about at one point. Walked from
/// there, the packet is narrower (PacketInterval::checkLanes) and the walk
/// tests whole nodes more often than lanes; whether a segment is blocked
/// does not depend on its way. False when a lane is unbounded, or, unless
/// the rays are known to end at one light (`toLight`), when the ends are no
/// closer together than the origins (their spreads cost twelve reductions
/// over the lanes, a fifth of a shadow packet's walk with 16 lanes).
template <int N>
bool fromCloserEnds(const RayPacket<N>& r, vmask<N> active, bool toLight, RayPacket<N>& out) {
  if (!stdx::all_of(!active || r.tMax < std::numeric_limits<float>::infinity())) return false;
  out.ox = r.ox + r.dx * r.tMax, out.oy = r.oy + r.dy * r.tMax, out.oz = r.oz + r.dz * r.tMax;
  if (!toLight &&
      spreadOf<N>(out.ox, out.oy, out.oz, active) >= spreadOf<N>(r.ox, r.oy, r.oz, active))
    return false;
  out.dx = -r.dx, out.dy = -r.dy, out.dz = -r.dz;
  out.tMin = 0.0f, out.tMax = r.tMax - r.tMin;
  return true;
}

/// The lanes of `lanes` that hit the primitive in leaf slot `index` of
/// `part`, with their t (and u, v); the packet is left as it is.
template <int N>
vmask<N> slotTest(const Part& part, uint32_t index, bool pre, const RayPacket<N>& r, vmask<N> lanes,
                  TraceCounters& c, vfloat<N>& t, vfloat<N>& u, vfloat<N>& v) {
  if (part.packed[index].kind != fast::PackedPrimitive::Other)
    return fast::packedTest(part.packed[index], pre, r, lanes, c, t, u, v);
  return fast::primitiveTest(part.bounded[index], pre, r, lanes, c, t, u, v);
}

/// slotTest for shadow rays: the lanes the primitive blocks.
template <int N>
vmask<N> slotBlocks(const Part& part, uint32_t index, bool pre, const RayPacket<N>& r,
                    vmask<N> lanes, TraceCounters& c) {
  if (part.packed[index].kind != fast::PackedPrimitive::Other)
    return fast::packedBlocks(part.packed[index], pre, r, lanes, c);
  return fast::primitiveBlocks(part.bounded[index], pre, r, lanes, c);
}

}  // namespace

template <int N>
void FastScene::intersect(RayPacket<N>& r, vmask<N> active, TraceCounters& c) const {
  if (stdx::none_of(active)) return;
  const bool pre = impl_->options.precompute;
  for (int pi = 0; pi < 2; ++pi) {
    const Part& part = *impl_->parts[pi];
    for (uint32_t i = 0; i < part.unbounded.size(); ++i)
      fast::testPacket(part.unbounded[i], pre, fast::primitiveId(pi, true, i), r, active, c);
  }
  for (int pi = 0; pi < 2; ++pi) {
    const Part& part = *impl_->parts[pi];
    if (part.accel != AccelKind::Bvh) {
      intersectLanes(r, active, pi, c);
      continue;
    }
    forEachLeaf(part, r, active, [&](LeafSlots prims, vmask<N> reach) {
      if (fast::fewLanes<N>(part.columns, reach, prims)) {
        fast::nearestInColumns(part.columns, pi, prims, r, reach, c,
                               [](const fast::ColumnChunk& s, const fast::LaneRay& ray, float& t) {
                                 return fast::nearestHit(s, ray, t);
                               });
        return vmask<N>(false);
      }
      for (uint32_t index : prims) {
        vfloat<N> t(0.0f), u(0.0f), v(0.0f);
        const vmask<N> hit = slotTest(part, index, pre, r, reach, c, t, u, v);
        fast::commit(r, hit, fast::primitiveId(pi, false, index), t, u, v);
      }
      return vmask<N>(false);
    });
  }
}

template <int N>
bool FastScene::intersectAlone(RayPacket<N>& r, vmask<N> active, int32_t prim,
                               TraceCounters& c) const {
  const fast::Primitive& p = impl_->primitive(prim);
  if (p.kind == fast::Kind::MeshTriangle) return false;
  fast::testPacket(p, impl_->options.precompute, prim, r, active, c);
  return true;
}

template <int N>
vmask<N> FastScene::occluded(const RayPacket<N>& r, vmask<N> active, TraceCounters& c,
                             ShadowHints hints) const {
  int32_t* blocker = hints.blocker;
  const bool pre = impl_->options.precompute;
  vmask<N> blocked(false);
  if (stdx::none_of(active)) return blocked;
  // Any hit blocks: the tests neither shorten nor record, so the packet
  // is tested as given.
  auto record = [&](vmask<N> h, int32_t id) {
    if (stdx::none_of(h)) return;
    blocked = blocked || h;
    if (blocker) *blocker = id;
  };
  auto test = [&](const fast::Primitive& p, int32_t id, vmask<N> lanes) {
    record(fast::primitiveBlocks(p, pre, r, lanes && !blocked, c), id);
  };
  auto done = [&](vmask<N> lanes) { return stdx::all_of(blocked || !lanes); };
  // Shadow cache (thesis 3.1.5): the last occluder first; neighbouring
  // pixels are mostly shadowed by the same object.
  if (blocker && *blocker != kNoPrimitive) {
    test(impl_->primitive(*blocker), *blocker, active);
    if (done(active)) return blocked;
    if (stdx::none_of(blocked)) *blocker = kNoPrimitive;  // a lit region: stop paying for it
  }
  int unboundedIndex = 0;  // over both parts, as ShadowHints::clearPlanes counts
  for (int pi = 0; pi < 2; ++pi) {
    const Part& part = *impl_->parts[pi];
    for (uint32_t i = 0; i < part.unbounded.size(); ++i, ++unboundedIndex) {
      const fast::Primitive& p = part.unbounded[i];
      if (unboundedIndex < 64 && (hints.clearPlanes >> unboundedIndex & 1)) continue;
      vmask<N> lanes = active;
      if (hints.light && p.kind == fast::Kind::Plane) {
        lanes = lanes && acrossPlane(r, p, *hints.light);
        if (stdx::none_of(lanes)) continue;  // every point on the light's side
      }
      test(p, fast::primitiveId(pi, true, i), lanes);
      if (done(active)) return blocked;
    }
  }
  RayPacket<N> reversed;
  std::optional<bool> fromEnds;  // worked out for the first part with a walk
  const auto& buffers = impl_->lightBuffers;
  const fast::LightBuffer* buffer =
      size_t(hints.lightIndex) < buffers.size() ? buffers[size_t(hints.lightIndex)].get() : nullptr;
  for (int pi = 0; pi < 2; ++pi) {
    const Part& part = *impl_->parts[pi];
    vmask<N> open = active && !blocked;
    if (stdx::none_of(open)) break;
    if (pi == 0 && buffer) {
      const vmask<N> answered = open && fast::runsToLight(r, buffer->light());
      blocked = blocked || fast::blockedInLightBuffer(*buffer, r, answered, c);
      open = open && !answered;
      if (stdx::none_of(open)) continue;
    }
    if (part.accel != AccelKind::Bvh) {
      blocked = blocked || occludedLanes(r, open, pi, c);
      continue;
    }
    if (!fromEnds && !part.testWhole)
      fromEnds = fromCloserEnds(r, open, hints.light != nullptr, reversed);
    const RayPacket<N>& walked = fromEnds.value_or(false) ? reversed : r;
    forEachLeaf(part, walked, open, [&](LeafSlots prims, vmask<N> reach) {
      const vmask<N> unblocked = reach && !blocked;
      if (fast::fewLanes<N>(part.columns, unblocked, prims)) {
        blocked = blocked ||
                  fast::blockedInColumns(part.columns, pi, prims, walked, unblocked, blocker, c);
        return blocked;
      }
      for (uint32_t index : prims) {
        vmask<N> lanes = reach && !blocked;
        const fast::PackedPrimitive& packed = part.packed[index];
        if (hints.light && packed.kind == fast::PackedPrimitive::Sphere) {
          // The rays as cast (`walked` may run from the light's end).
          lanes = inSphereCone(r, lanes, packed.a, packed.e1.x, *hints.light);
          if (stdx::none_of(lanes)) continue;
        }
        record(slotBlocks(part, index, pre, walked, lanes, c), fast::primitiveId(pi, false, index));
        if (done(reach)) break;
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
    if (active[lane])
      blocked[lane] = occludedPart(part, r.ray(lane), r.tMin[lane], r.tMax[lane], c);
  return blocked;
}

template <int N>
void FastScene::shadingSurfaces(const RayPacket<N>& r, vmask<N> hit, bool texturesOn,
                                SurfacePacket<N>& out) const {
  // Among a million small objects each primitive a packet hit is a cache
  // miss: ask for them all at once rather than one after the other.
  if (impl_->manyPrimitives) {
    for (vimask<N> left = toIntMask<N>(hit); stdx::any_of(left);) {
      const int32_t id = r.prim[stdx::find_first_set(left)];
      left = left && r.prim != id;
      __builtin_prefetch(&impl_->primitive(id));
    }
  }
  vimask<N> remaining = toIntMask<N>(hit);
  while (stdx::any_of(remaining)) {
    const int32_t id = r.prim[stdx::find_first_set(remaining)];
    const vimask<N> same = remaining && r.prim == id;
    remaining = remaining && !same;
    const fast::Primitive& p = impl_->primitive(id);
    const vmask<N> lanes = toFloatMask<N>(same);
    const bool needsUv = texturesOn && p.textured;
    if (p.kind == fast::Kind::Sphere && !needsUv) {
      // normalize(P - centre) on all lanes of this sphere at once: P lies
      // on the sphere, so a precomputed 1 / |radius| does it.
      const vfloat<N> x = r.ox + r.dx * r.tMax - p.a.x, y = r.oy + r.dy * r.tMax - p.a.y,
                      z = r.oz + r.dz * r.tMax - p.a.z;
      if (impl_->options.precompute) {
        where(lanes, out.nx) = x * p.b.y;
        where(lanes, out.ny) = y * p.b.y;
        where(lanes, out.nz) = z * p.b.y;
      } else {
        const vfloat<N> len = stdx::sqrt(x * x + y * y + z * z);
        where(lanes, out.nx) = x / len;
        where(lanes, out.ny) = y / len;
        where(lanes, out.nz) = z / len;
      }
      where(same, out.material) = int32_t(p.material);
    } else if (p.kind == fast::Kind::Plane && !needsUv) {
      where(lanes, out.nx) = p.b.x;
      where(lanes, out.ny) = p.b.y;
      where(lanes, out.nz) = p.b.z;
      where(same, out.material) = int32_t(p.material);
    } else {
      for (int lane = 0; lane < N; ++lane) {
        if (!same[lane]) continue;
        const Hit h = surface(r.ray(lane), {r.tMax[lane], id, r.u[lane], r.v[lane]}, r.tMin[lane]);
        out.nx[lane] = h.normal.x, out.ny[lane] = h.normal.y, out.nz[lane] = h.normal.z;
        out.u[lane] = h.uv.x, out.v[lane] = h.uv.y;
        out.material[lane] = int32_t(h.material);
      }
    }
  }
}

#define PAPRSEK_PACKET_WIDTH(N)                                                                \
  template void FastScene::intersect<N>(RayPacket<N>&, vmask<N>, TraceCounters&) const;        \
  template bool FastScene::intersectAlone<N>(RayPacket<N>&, vmask<N>, int32_t, TraceCounters&) \
      const;                                                                                   \
  template vmask<N> FastScene::occluded<N>(const RayPacket<N>&, vmask<N>, TraceCounters&,      \
                                           ShadowHints) const;                                 \
  template void FastScene::shadingSurfaces<N>(const RayPacket<N>&, vmask<N>, bool,             \
                                              SurfacePacket<N>&) const;                        \
  template void FastScene::intersectLanes<N>(RayPacket<N>&, vmask<N>, int, TraceCounters&) const;
PAPRSEK_PACKET_WIDTH(4)
PAPRSEK_PACKET_WIDTH(8)
PAPRSEK_PACKET_WIDTH(16)
#undef PAPRSEK_PACKET_WIDTH

}  // namespace paprsek
