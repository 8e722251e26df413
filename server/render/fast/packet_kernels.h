#pragma once
// SIMD kernels: one primitive against every lane of a packet (thesis 3.1.6,
// "4 rays against one object"), with the same formulas as the scalar ones.

#include "render/fast/kernels.h"
#include "render/fast/ray_packet.h"

namespace paprsek::fast {

/// Nearest sphere root per lane in (tMin, tMax); returns the lanes that hit.
template <int N>
PAPRSEK_SIMD_INLINE vmask<N> sphereHits(const RayPacket<N>& r, Vec3 center, float radius,
                                        vfloat<N>& t) {
  const vfloat<N> ocx = r.ox - center.x, ocy = r.oy - center.y, ocz = r.oz - center.z;
  const vfloat<N> a = r.dx * r.dx + r.dy * r.dy + r.dz * r.dz;
  const vfloat<N> b = ocx * r.dx + ocy * r.dy + ocz * r.dz;
  const vfloat<N> s = b / a;
  const vfloat<N> lx = ocx - r.dx * s, ly = ocy - r.dy * s, lz = ocz - r.dz * s;
  const vfloat<N> disc = a * (radius * radius - (lx * lx + ly * ly + lz * lz));
  vmask<N> hit = disc >= 0;
  if (stdx::none_of(hit)) return hit;
  // detail::quadraticRoots, lane-wise (a zero discriminant gives -b / a twice).
  const vfloat<N> c = ocx * ocx + ocy * ocy + ocz * ocz - radius * radius;
  const vfloat<N> sq = stdx::sqrt(vmax(disc, vfloat<N>(0.0f)));
  vfloat<N> q = sq - b;
  where(b > 0, q) = -(b + sq);
  vfloat<N> t0 = q / a, t1 = c / q;
  where(disc == 0, t0) = -b / a;
  where(disc == 0, t1) = t0;
  const vfloat<N> lo = vmin(t0, t1), hi = vmax(t0, t1);
  const vmask<N> nearOk = lo > r.tMin && lo < r.tMax;
  const vmask<N> farOk = hi > r.tMin && hi < r.tMax;
  t = hi;
  where(nearOk, t) = lo;
  return hit && (nearOk || farOk);
}

template <int N>
PAPRSEK_SIMD_INLINE vmask<N> planeHits(const RayPacket<N>& r, Vec3 point, Vec3 n, vfloat<N>& t) {
  const vfloat<N> denom = r.dx * n.x + r.dy * n.y + r.dz * n.z;
  const vfloat<N> num = (point.x - r.ox) * n.x + (point.y - r.oy) * n.y + (point.z - r.oz) * n.z;
  t = num / denom;
  return denom != 0 && t > r.tMin && t < r.tMax;
}

/// Möller–Trumbore per lane (detail::intersectTriangle) on the first
/// vertex and the edges e1 = b - a, e2 = c - a.
template <int N>
PAPRSEK_SIMD_INLINE vmask<N> triangleEdgeHits(const RayPacket<N>& r, Vec3 a, Vec3 e1, Vec3 e2,
                                              vfloat<N>& t, vfloat<N>& u, vfloat<N>& v) {
  const vfloat<N> px = r.dy * e2.z - r.dz * e2.y;
  const vfloat<N> py = r.dz * e2.x - r.dx * e2.z;
  const vfloat<N> pz = r.dx * e2.y - r.dy * e2.x;
  const vfloat<N> det = e1.x * px + e1.y * py + e1.z * pz;
  const vfloat<N> inv = 1.0f / det;
  const vfloat<N> sx = r.ox - a.x, sy = r.oy - a.y, sz = r.oz - a.z;
  u = (sx * px + sy * py + sz * pz) * inv;
  vmask<N> ok = det != 0 && u >= 0 && u <= 1;
  if (stdx::none_of(ok)) return ok;
  const vfloat<N> qx = sy * e1.z - sz * e1.y;
  const vfloat<N> qy = sz * e1.x - sx * e1.z;
  const vfloat<N> qz = sx * e1.y - sy * e1.x;
  v = (r.dx * qx + r.dy * qy + r.dz * qz) * inv;
  t = (e2.x * qx + e2.y * qy + e2.z * qz) * inv;
  return ok && v >= 0 && u + v <= 1 && t > r.tMin && t < r.tMax;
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

/// testPacket for a packed sphere or triangle.
template <int N>
PAPRSEK_SIMD_FLATTEN vmask<N> testPacked(const PackedPrimitive& p, int32_t id, RayPacket<N>& r,
                                         vmask<N> active, TraceCounters& c) {
  vfloat<N> t(0.0f), u(0.0f), v(0.0f);
  const vmask<N> hit =
      active && (p.kind == PackedPrimitive::Sphere ? sphereHits(r, p.a, p.e1.x, t)
                                                   : triangleEdgeHits(r, p.a, p.e1, p.e2, t, u, v));
  c.intersectionTests += uint64_t(stdx::popcount(active));
  return commit(r, hit, id, t, u, v);
}

/// Tests one primitive against the active lanes, keeping nearer hits;
/// returns the lanes whose hit it became.
template <int N>
PAPRSEK_SIMD_FLATTEN vmask<N> testPacket(const Primitive& p, int32_t id, RayPacket<N>& r,
                                         vmask<N> active, TraceCounters& c) {
  vfloat<N> t(0.0f), u(0.0f), v(0.0f);
  vmask<N> hit;
  switch (p.kind) {
    case Kind::Sphere:
      hit = active && sphereHits(r, p.a, p.b.x, t);
      break;
    case Kind::Plane:
      hit = active && planeHits(r, p.a, p.b, t);
      break;
    case Kind::Triangle:
    case Kind::MeshTriangle:
      hit = active && triangleHits(r, p.a, p.b, p.c, t, u, v);
      break;
    case Kind::Generic: {
      hit = vmask<N>(false);
      for (int lane = 0; lane < N; ++lane) {
        if (!active[lane]) continue;
        if (auto h = p.shape->intersect(r.ray(lane), r.tMin[lane], r.tMax[lane], c)) {
          hit[lane] = true;
          t[lane] = h->t;
        }
      }
      return commit(r, hit, id, t, u, v);
    }
  }
  c.intersectionTests += uint64_t(stdx::popcount(active));
  return commit(r, hit, id, t, u, v);
}

}  // namespace paprsek::fast
