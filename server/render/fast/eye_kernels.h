#pragma once
// Primary-ray kernels with the eye at the origin (thesis 3.1.2): every lane
// starts at the eye, so the terms of a primitive that depend only on the
// origin are one value for the whole frame (spheres, planes) or for the
// whole packet (triangles), not one per lane.

#include "render/fast/packet_kernels.h"
#include "render/fast/primary_frame.h"

namespace paprsek::fast {

/// Unit directions D: per ray B = D.p and disc = B^2 - C, the roots B -+
/// sqrt(disc) in the cancellation-free form of detail::quadraticRoots.
/// disc is worked out as r^2 - l.l through the closest approach l = p - B D
/// (as detail::sphereRoots does): B^2 - C, the difference of two large
/// numbers for a distant sphere, moves its hits by more than kRayEpsilon.
template <class R, class S, class V = RayVector<R>>
PAPRSEK_SIMD_INLINE typename V::mask_type eyeSphereHitsOf(const R& r, const S& px, const S& py,
                                                          const S& pz, const S& c, const S& r2,
                                                          V& t) {
  const V b = r.dx * px + r.dy * py + r.dz * pz;
  const V lx = px - r.dx * b, ly = py - r.dy * b, lz = pz - r.dz * b;
  const V disc = r2 - (lx * lx + ly * ly + lz * lz);
  const typename V::mask_type hit = disc >= 0;
  if (stdx::none_of(hit)) return hit;
  const V sq = stdx::sqrt(vmax(disc, V(0.0f)));
  V q = b + sq;
  where(b < 0, q) = b - sq;
  V t0 = q, t1 = c / q;
  where(disc == 0, t1) = b;
  where(disc == 0, t0) = b;
  return nearestRoot(r, hit, t0, t1, t);
}

template <int N>
PAPRSEK_SIMD_INLINE vmask<N> eyeSphereHits(const RayPacket<N>& r, const EyeSphere& s,
                                           vfloat<N>& t) {
  return eyeSphereHitsOf(r, s.p.x, s.p.y, s.p.z, s.c, s.r2, t);
}

/// A plane at signed distance `side` = (point - eye).n from the eye: per
/// ray only D.n.
template <int N>
PAPRSEK_SIMD_INLINE vmask<N> eyePlaneHits(const RayPacket<N>& r, Vec3 n, float side, vfloat<N>& t) {
  const vfloat<N> denom = r.dx * n.x + r.dy * n.y + r.dz * n.z;
  t = side / denom;
  return denom != 0 && t > r.tMin && t < r.tMax;
}

/// Möller–Trumbore with s = eye - a, q = s x e1 and e2.q shared by the
/// lanes: per ray one cross product and three dots. Per packet, not per
/// frame: a mesh's million triangles would cost each frame more than the
/// few scalar operations per test this saves.
template <int N>
PAPRSEK_SIMD_INLINE vmask<N> eyeTriangleHits(const RayPacket<N>& r, Vec3 eye, Vec3 a, Vec3 e1,
                                             Vec3 e2, vfloat<N>& t, vfloat<N>& u, vfloat<N>& v) {
  const Vec3 s = eye - a;
  return triangleHitsFrom<N, float>(r, s.x, s.y, s.z, e1, e2, t, u, v);
}

}  // namespace paprsek::fast
