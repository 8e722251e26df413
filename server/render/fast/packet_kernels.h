#pragma once
// SIMD kernels: one primitive against every lane of a packet (thesis 3.1.6,
// "4 rays against one object"), with the same formulas as the scalar ones.

#include <limits>
#include <type_traits>
#include <utility>

#include "render/fast/kernels.h"
#include "render/fast/ray_packet.h"

namespace paprsek::fast {

// The sphere kernels are written once over the ray's and the sphere's
// types: a packet (R = RayPacket<N>) against one sphere (floats), or one
// ray with its values on every lane against spheres side by side, one per
// lane (column_kernels.h). V is the vector type of the ray's values.
template <class R>
using RayVector = std::remove_cvref_t<decltype(std::declval<R>().ox)>;

/// x / a for a = the rays' direction squared: a division per lane, unless
/// the ray type knows 1 / a (one ray on every lane, column_kernels.h).
template <class R, class V>
PAPRSEK_SIMD_INLINE V overLength2(const R&, const V& x, const V& a) {
  return x / a;
}

/// Of a sphere's two roots per lane, the nearer one in (tMin, tMax) into
/// `t`; returns the lanes of `hit` that have one.
template <class R, class V>
PAPRSEK_SIMD_INLINE typename V::mask_type nearestRoot(const R& r, typename V::mask_type hit, V t0,
                                                      V t1, V& t) {
  const V lo = vmin(t0, t1), hi = vmax(t0, t1);
  const typename V::mask_type nearOk = lo > r.tMin && lo < r.tMax;
  const typename V::mask_type farOk = hi > r.tMin && hi < r.tMax;
  t = hi;
  where(nearOk, t) = lo;
  return hit && (nearOk || farOk);
}

/// Nearest sphere root per lane in (tMin, tMax); returns the lanes that hit.
/// `radius2`: the radius squared.
template <class R, class S, class V = RayVector<R>>
PAPRSEK_SIMD_INLINE typename V::mask_type sphereHitsOf(const R& r, const S& cx, const S& cy,
                                                       const S& cz, const S& radius2, V& t) {
  const V ocx = r.ox - cx, ocy = r.oy - cy, ocz = r.oz - cz;
  const V a = r.dx * r.dx + r.dy * r.dy + r.dz * r.dz;
  const V b = ocx * r.dx + ocy * r.dy + ocz * r.dz;
  const V s = overLength2(r, b, a);
  const V lx = ocx - r.dx * s, ly = ocy - r.dy * s, lz = ocz - r.dz * s;
  const V disc = a * (radius2 - (lx * lx + ly * ly + lz * lz));
  typename V::mask_type hit = disc >= 0;
  if (stdx::none_of(hit)) return hit;
  // detail::quadraticRoots, lane-wise (a zero discriminant gives -b / a twice).
  const V c = ocx * ocx + ocy * ocy + ocz * ocz - radius2;
  const V sq = stdx::sqrt(vmax(disc, V(0.0f)));
  V q = sq - b;
  where(b > 0, q) = -(b + sq);
  V t0 = overLength2(r, q, a), t1 = c / q;
  where(disc == 0, t0) = -s;
  where(disc == 0, t1) = t0;
  return nearestRoot(r, hit, t0, t1, t);
}

template <int N>
PAPRSEK_SIMD_INLINE vmask<N> sphereHits(const RayPacket<N>& r, Vec3 center, float radius2,
                                        vfloat<N>& t) {
  return sphereHitsOf(r, center.x, center.y, center.z, radius2, t);
}

/// The lanes whose segment (tMin, tMax) crosses the sphere's surface: the
/// lanes sphereHits finds, for shadow rays, which need no distance, so
/// without its square root and two of its three divisions. g(t) = |o + t d
/// - center|^2 - radius2 has a root between the segment's ends when its
/// sign differs there, or, both ends outside, when the closest approach
/// lies between them and within the radius.
template <class R, class S, class V = RayVector<R>>
PAPRSEK_SIMD_INLINE typename V::mask_type sphereCrossedOf(const R& r, const S& cx, const S& cy,
                                                          const S& cz, const S& radius2) {
  const V ocx = r.ox - cx, ocy = r.oy - cy, ocz = r.oz - cz;
  const V a = r.dx * r.dx + r.dy * r.dy + r.dz * r.dz;
  const V b = ocx * r.dx + ocy * r.dy + ocz * r.dz;
  const V s = overLength2(r, b, a);  // the closest approach is at t = -s
  const V lx = ocx - r.dx * s, ly = ocy - r.dy * s, lz = ocz - r.dz * s;
  const typename V::mask_type near = lx * lx + ly * ly + lz * lz <= radius2;  // disc >= 0
  if (stdx::none_of(near)) return near;
  auto outside = [&](const V& t) PAPRSEK_SIMD_INLINE_LAMBDA {
    const V qx = ocx + r.dx * t, qy = ocy + r.dy * t, qz = ocz + r.dz * t;
    return qx * qx + qy * qy + qz * qz > radius2;
  };
  const typename V::mask_type first = outside(r.tMin);
  const typename V::mask_type last =
      outside(r.tMax) || r.tMax == std::numeric_limits<float>::infinity();
  const V closest = -s;
  return near && ((first != last) || (first && last && closest > r.tMin && closest < r.tMax));
}

template <int N>
PAPRSEK_SIMD_INLINE vmask<N> sphereCrossed(const RayPacket<N>& r, Vec3 center, float radius2) {
  return sphereCrossedOf(r, center.x, center.y, center.z, radius2);
}

template <int N>
PAPRSEK_SIMD_INLINE vmask<N> planeHits(const RayPacket<N>& r, Vec3 point, Vec3 n, vfloat<N>& t) {
  const vfloat<N> denom = r.dx * n.x + r.dy * n.y + r.dz * n.z;
  const vfloat<N> num = (point.x - r.ox) * n.x + (point.y - r.oy) * n.y + (point.z - r.oz) * n.z;
  t = num / denom;
  return denom != 0 && t > r.tMin && t < r.tMax;
}

/// planeHits with the plane's offset `offset` = point.n worked out before.
template <int N>
PAPRSEK_SIMD_INLINE vmask<N> planeOffsetHits(const RayPacket<N>& r, Vec3 n, float offset,
                                             vfloat<N>& t) {
  const vfloat<N> denom = r.dx * n.x + r.dy * n.y + r.dz * n.z;
  t = (offset - (r.ox * n.x + r.oy * n.y + r.oz * n.z)) / denom;
  return denom != 0 && t > r.tMin && t < r.tMax;
}

/// Relative widening of triangleHitsFrom's early test of u.
inline constexpr float kUSlack = 1e-5f;

/// Möller–Trumbore per lane (detail::intersectTriangle) on the edges e1 =
/// b - a, e2 = c - a, from s = origin - a: one value per lane (S a
/// vfloat<N>) or, for rays sharing their origin, one for all (S a float).
template <int N, class S>
PAPRSEK_SIMD_INLINE vmask<N> triangleHitsFrom(const RayPacket<N>& r, S sx, S sy, S sz, Vec3 e1,
                                              Vec3 e2, vfloat<N>& t, vfloat<N>& u, vfloat<N>& v) {
  const vfloat<N> px = r.dy * e2.z - r.dz * e2.y;
  const vfloat<N> py = r.dz * e2.x - r.dx * e2.z;
  const vfloat<N> pz = r.dx * e2.y - r.dy * e2.x;
  const vfloat<N> det = e1.x * px + e1.y * py + e1.z * pz;
  const vfloat<N> uDet = sx * px + sy * py + sz * pz;  // u * det
  // Most tests miss here: u = uDet / det outside [0, 1], seen without
  // waiting on the division (u det^2 against 0 and det^2, a little wide so
  // that no lane the division would keep is lost to rounding).
  const vfloat<N> det2 = det * det, uDet2 = uDet * det;
  if (stdx::none_of(uDet2 >= -kUSlack * det2 && uDet2 <= (1 + kUSlack) * det2 && det != 0))
    return vmask<N>(false);
  const vfloat<N> inv = 1.0f / det;
  u = uDet * inv;
  vmask<N> ok = det != 0 && u >= 0 && u <= 1;
  if (stdx::none_of(ok)) return ok;
  const S qx = sy * e1.z - sz * e1.y;
  const S qy = sz * e1.x - sx * e1.z;
  const S qz = sx * e1.y - sy * e1.x;
  v = (r.dx * qx + r.dy * qy + r.dz * qz) * inv;
  t = (e2.x * qx + e2.y * qy + e2.z * qz) * inv;
  return ok && v >= 0 && u + v <= 1 && t > r.tMin && t < r.tMax;
}

/// triangleHitsFrom on the first vertex and the edges from it.
template <int N>
PAPRSEK_SIMD_INLINE vmask<N> triangleEdgeHits(const RayPacket<N>& r, Vec3 a, Vec3 e1, Vec3 e2,
                                              vfloat<N>& t, vfloat<N>& u, vfloat<N>& v) {
  return triangleHitsFrom<N, vfloat<N>>(r, r.ox - a.x, r.oy - a.y, r.oz - a.z, e1, e2, t, u, v);
}

template <int N>
PAPRSEK_SIMD_INLINE vmask<N> triangleHits(const RayPacket<N>& r, Vec3 a, Vec3 b, Vec3 c,
                                          vfloat<N>& t, vfloat<N>& u, vfloat<N>& v) {
  return triangleEdgeHits(r, a, b - a, c - a, t, u, v);
}

/// Records the hits of one primitive in the packet.
template <int N>
PAPRSEK_SIMD_INLINE vmask<N> commit(RayPacket<N>& r, vmask<N> hit, int32_t id, const vfloat<N>& t,
                                    const vfloat<N>& u, const vfloat<N>& v) {
  if (stdx::none_of(hit)) return hit;
  where(hit, r.tMax) = t;
  where(hit, r.u) = u;
  where(hit, r.v) = v;
  where(toIntMask<N>(hit), r.prim) = id;
  return hit;
}

/// The lanes of a packed sphere or triangle; `pre`: its constants were
/// worked out at build (Part::precomputed), else they are here.
template <int N>
PAPRSEK_SIMD_INLINE vmask<N> packedHits(const PackedPrimitive& p, bool pre, const RayPacket<N>& r,
                                        vfloat<N>& t, vfloat<N>& u, vfloat<N>& v) {
  if (p.kind == PackedPrimitive::Sphere)
    return sphereHits(r, p.a, pre ? p.e1.y : p.e1.x * p.e1.x, t);
  return pre ? triangleEdgeHits(r, p.a, p.e1, p.e2, t, u, v)
             : triangleHits(r, p.a, p.e1, p.e2, t, u, v);
}

/// The lanes of `active` that hit a packed sphere or triangle, with their
/// t (and u, v); the packet is left as it is.
template <int N>
PAPRSEK_SIMD_INLINE vmask<N> packedTest(const PackedPrimitive& p, bool pre, const RayPacket<N>& r,
                                        vmask<N> active, TraceCounters& c, vfloat<N>& t,
                                        vfloat<N>& u, vfloat<N>& v) {
  c.intersectionTests += uint64_t(stdx::popcount(active));
  return active && packedHits(p, pre, r, t, u, v);
}

/// The lanes of `active` whose segments a packed sphere or triangle blocks
/// (shadow rays); `pre` as for packedHits.
template <int N>
PAPRSEK_SIMD_INLINE vmask<N> packedBlocks(const PackedPrimitive& p, bool pre, const RayPacket<N>& r,
                                          vmask<N> active, TraceCounters& c) {
  if (p.kind != PackedPrimitive::Sphere) {
    vfloat<N> t(0.0f), u(0.0f), v(0.0f);
    return packedTest(p, pre, r, active, c, t, u, v);
  }
  c.intersectionTests += uint64_t(stdx::popcount(active));
  return active && sphereCrossed(r, p.a, pre ? p.e1.y : p.e1.x * p.e1.x);
}

/// testPacket for a packed sphere or triangle.
template <int N>
PAPRSEK_SIMD_FLATTEN vmask<N> testPacked(const PackedPrimitive& p, bool pre, int32_t id,
                                         RayPacket<N>& r, vmask<N> active, TraceCounters& c) {
  vfloat<N> t(0.0f), u(0.0f), v(0.0f);
  return commit(r, packedTest(p, pre, r, active, c, t, u, v), id, t, u, v);
}

/// The lanes of `active` that hit the primitive, with their t (and u, v);
/// the packet is left as it is. `pre` as for packedHits.
template <int N>
PAPRSEK_SIMD_INLINE vmask<N> primitiveTest(const Primitive& p, bool pre, const RayPacket<N>& r,
                                           vmask<N> active, TraceCounters& c, vfloat<N>& t,
                                           vfloat<N>& u, vfloat<N>& v) {
  vmask<N> hit;
  switch (p.kind) {
    case Kind::Sphere:
      hit = active && sphereHits(r, p.a, pre ? p.b.z : p.b.x * p.b.x, t);
      break;
    case Kind::Plane:
      hit = active && (pre ? planeOffsetHits(r, p.b, p.c.x, t) : planeHits(r, p.a, p.b, t));
      break;
    case Kind::Triangle:
    case Kind::MeshTriangle:
      hit = active && triangleHits(r, p.a, p.b, p.c, t, u, v);
      break;
    case Kind::Generic:  // the shape counts its own tests
      hit = vmask<N>(false);
      for (int lane = 0; lane < N; ++lane) {
        if (!active[lane]) continue;
        if (auto h = p.shape->intersect(r.ray(lane), r.tMin[lane], r.tMax[lane], c)) {
          hit[lane] = true;
          t[lane] = h->t;
        }
      }
      return hit;
  }
  c.intersectionTests += uint64_t(stdx::popcount(active));
  return hit;
}

/// The lanes of `active` whose segments the primitive blocks (shadow rays).
template <int N>
PAPRSEK_SIMD_INLINE vmask<N> primitiveBlocks(const Primitive& p, bool pre, const RayPacket<N>& r,
                                             vmask<N> active, TraceCounters& c) {
  if (p.kind != Kind::Sphere) {
    vfloat<N> t(0.0f), u(0.0f), v(0.0f);
    return primitiveTest(p, pre, r, active, c, t, u, v);
  }
  c.intersectionTests += uint64_t(stdx::popcount(active));
  return active && sphereCrossed(r, p.a, pre ? p.b.z : p.b.x * p.b.x);
}

/// Tests one primitive against the active lanes, keeping nearer hits;
/// returns the lanes whose hit it became. `pre` as for packedHits.
template <int N>
PAPRSEK_SIMD_FLATTEN vmask<N> testPacket(const Primitive& p, bool pre, int32_t id, RayPacket<N>& r,
                                         vmask<N> active, TraceCounters& c) {
  vfloat<N> t(0.0f), u(0.0f), v(0.0f);
  return commit(r, primitiveTest(p, pre, r, active, c, t, u, v), id, t, u, v);
}

}  // namespace paprsek::fast
