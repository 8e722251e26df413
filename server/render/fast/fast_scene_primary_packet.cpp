// FastScene's primary packet query: the eye-at-origin kernels (thesis
// 3.1.2) and, inside a render tile, only the objects of its screen-space
// list (3.1.4), nearest first; parts not listed are walked as usual.

#include "render/fast/column_kernels.h"
#include "render/fast/eye_kernels.h"
#include "render/fast/packet_kernels.h"
#include "render/fast/packet_walk.h"
#include "render/fast/primary_frame.h"

namespace paprsek {
namespace {

using fast::PackedPrimitive;
using fast::Part;

/// Every active lane starts at the eye (else the frame's terms do not apply).
template <int N>
bool fromEye(const RayPacket<N>& r, vmask<N> active, Vec3 eye) {
  return stdx::all_of(!active || (r.ox == eye.x && r.oy == eye.y && r.oz == eye.z));
}

/// One primitive against a primary packet: the eye-at-origin kernels when
/// the frame has them on, else the general ones. Returns the lanes it hit.
template <int N>
struct PrimaryTests {
  const PrimaryFrame& f;
  TraceCounters& c;

  vmask<N> bounded(const Part& part, int pi, uint32_t index, RayPacket<N>& r,
                   vmask<N> lanes) const {
    const int32_t id = fast::primitiveId(pi, false, index);
    const bool pre = part.precomputed;
    vfloat<N> t(0.0f), u(0.0f), v(0.0f);
    vmask<N> hit;
    if (f.eyeRelative && pre && part.allSpheres) {
      // Every slot a sphere whose slot is its index: the packed primitive is not read.
      const fast::EyeSphere s =
          part.columns.empty() ? f.spheres[pi][index] : fast::eyeSphere(part.columns, index, f.eye);
      hit = lanes && fast::eyeSphereHits(r, s, t);
    } else {
      const PackedPrimitive& p = part.packed[index];
      if (p.kind == PackedPrimitive::Other)
        return fast::testPacket(part.bounded[index], pre, id, r, lanes, c);
      if (!f.eyeRelative) return fast::testPacked(p, pre, id, r, lanes, c);
      if (p.kind == PackedPrimitive::Sphere) {
        const fast::EyeSphere s = pre ? f.spheres[pi][p.slot] : fast::eyeSphere(p.a, p.e1.x, f.eye);
        hit = lanes && fast::eyeSphereHits(r, s, t);
      } else if (pre) {
        hit = lanes && fast::eyeTriangleHits(r, f.eye, p.a, p.e1, p.e2, t, u, v);
      } else {
        hit = lanes && fast::eyeTriangleHits(r, f.eye, p.a, p.e1 - p.a, p.e2 - p.a, t, u, v);
      }
    }
    c.intersectionTests += uint64_t(stdx::popcount(lanes));
    return fast::commit(r, hit, id, t, u, v);
  }

  vmask<N> unbounded(const Part& part, int pi, uint32_t i, RayPacket<N>& r, vmask<N> lanes) const {
    const fast::Primitive& p = part.unbounded[i];
    const int32_t id = fast::primitiveId(pi, true, i);
    if (!f.eyeRelative || p.kind != fast::Kind::Plane)
      return fast::testPacket(p, part.precomputed, id, r, lanes, c);
    const float side = part.precomputed ? f.planeSides[pi][i] : dot(p.a - f.eye, p.b);
    vfloat<N> t(0.0f);
    const vmask<N> hit = lanes && fast::eyePlaneHits(r, p.b, side, t);
    c.intersectionTests += uint64_t(stdx::popcount(lanes));
    return fast::commit(r, hit, id, t, vfloat<N>(0.0f), vfloat<N>(0.0f));
  }
};

/// The item's projection misses the packet's rectangle.
bool outside(const ScreenItem& it, const PacketFootprint& fp) {
  return it.x1 < fp.x0 || it.x0 > fp.x1 || it.y1 < fp.y0 || it.y0 > fp.y1;
}

}  // namespace

template <int N>
void FastScene::intersectPrimary(RayPacket<N>& r, vmask<N> active, const PrimaryFrame& f,
                                 const PacketFootprint& fp, TraceCounters& c) const {
  const bool tiled = f.screenBounds && fp.tile >= 0;
  // Neither technique, or rays the frame was not made for: the general query.
  if ((!f.eyeRelative && !tiled) || !fromEye(r, active, f.eye)) return intersect(r, active, c);
  if (stdx::none_of(active)) return;
  const PrimaryTests<N> test{f, c};
  if (tiled) {
    intersectTileList(r, active, f, fp, c);
  } else {
    for (int pi = 0; pi < 2; ++pi)
      for (uint32_t i = 0; i < impl_->parts[pi]->unbounded.size(); ++i)
        test.unbounded(*impl_->parts[pi], pi, i, r, active);
  }
  for (int pi = 0; pi < 2; ++pi) {
    const Part& part = *impl_->parts[pi];
    if (tiled && f.listed[pi]) continue;
    if (part.accel != AccelKind::Bvh) {
      intersectLanes(r, active, pi, c);
      continue;
    }
    auto leaf = [&](LeafSlots prims, vmask<N> reach) {
      if (!fast::fewLanes<N>(part.columns, reach, prims))
        for (uint32_t index : prims) test.bounded(part, pi, index, r, reach);
      else if (f.eyeRelative)
        fast::nearestInColumns(part.columns, pi, prims, r, reach, c,
                               [&](const fast::ColumnChunk& s, const fast::LaneRay& ray, float& t) {
                                 return fast::nearestEyeHit(s, f.eye, ray, t);
                               });
      else
        fast::nearestInColumns(part.columns, pi, prims, r, reach, c,
                               [](const fast::ColumnChunk& s, const fast::LaneRay& ray, float& t) {
                                 return fast::nearestHit(s, ray, t);
                               });
      return vmask<N>(false);
    };
    if (f.eyeRelative && part.columns.empty() && part.precomputed && part.allSpheres)
      fast::forEachLeaf(part, r, active, leaf,
                        fast::PrefetchSlots<fast::EyeSphere>{f.spheres[pi].data()});
    else
      fast::forEachLeaf(part, r, active, leaf);
  }
}

template <int N>
void FastScene::intersectTileList(RayPacket<N>& r, vmask<N> active, const PrimaryFrame& f,
                                  const PacketFootprint& fp, TraceCounters& c) const {
  const PrimaryTests<N> test{f, c};
  float far = detail::laneMax<N>(r.tMax, active);
  for (const ScreenItem& item : f.tiles.tile(size_t(fp.tile))) {
    // Nearest first: once an object lies beyond every lane's hit, so do the rest.
    if (item.near >= far) break;
    if (outside(item, fp)) continue;
    const int pi = (item.id & fast::kPartBit) ? 1 : 0;
    const uint32_t index = uint32_t(item.id & fast::kIndexMask);
    const Part& part = *impl_->parts[pi];
    vmask<N> lanes = active;
    if (item.id & fast::kUnboundedBit) {
      lanes = test.unbounded(part, pi, index, r, lanes);
    } else {
      if (part.packed[index].kind == PackedPrimitive::Other) {  // only the lanes reaching its box
        const Aabb& box = f.boxes[pi][index];
        lanes = lanes && slabHit(box.lo, box.hi, fast::slabPacket(r, lanes), r.tMin, r.tMax);
        if (stdx::none_of(lanes)) continue;
      }
      lanes = test.bounded(part, pi, index, r, lanes);
    }
    if (stdx::any_of(lanes)) far = detail::laneMax<N>(r.tMax, active);
  }
}

#define PAPRSEK_PACKET_WIDTH(N)                                                              \
  template void FastScene::intersectPrimary<N>(RayPacket<N>&, vmask<N>, const PrimaryFrame&, \
                                               const PacketFootprint&, TraceCounters&) const;
PAPRSEK_PACKET_WIDTH(4)
PAPRSEK_PACKET_WIDTH(8)
PAPRSEK_PACKET_WIDTH(16)
#undef PAPRSEK_PACKET_WIDTH

}  // namespace paprsek
