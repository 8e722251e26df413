#pragma once
// Packets of shadow rays answered from a light buffer (light_buffer.h).

#include <span>
#include <type_traits>
#if defined(__AVX2__)
#include <immintrin.h>
#endif

#include "render/fast/column_kernels.h"
#include "render/fast/light_buffer.h"
#include "render/fast/ray_packet.h"

namespace paprsek::fast {

/// The lanes a light buffer of `light` answers for: rays from no further
/// than kReach from it, whose lines pass within kSlack of it, that run
/// towards it from t = 0 on and end at most kSlack past their point
/// nearest to it. Such a ray stays in the direction of its origin as seen
/// from the light (to within what the buffer allows), and no point of it
/// lies further from the light than its origin, give or take 2 kSlack.
template <int N>
PAPRSEK_SIMD_INLINE vmask<N> runsToLight(const RayPacket<N>& r, Vec3 light) {
  constexpr float s = LightBuffer::kSlack, reach = LightBuffer::kReach;
  const vfloat<N> wx = light.x - r.ox, wy = light.y - r.oy, wz = light.z - r.oz;
  // |w x d|^2 / |d|^2: the squared distance of the light from the line.
  const vfloat<N> cx = wy * r.dz - wz * r.dy, cy = wz * r.dx - wx * r.dz,
                  cz = wx * r.dy - wy * r.dx;
  const vfloat<N> dd = r.dx * r.dx + r.dy * r.dy + r.dz * r.dz;
  const vfloat<N> wd = wx * r.dx + wy * r.dy + wz * r.dz;  // |d|^2 times the nearest point's t
  const vfloat<N> ww = wx * wx + wy * wy + wz * wz;
  return cx * cx + cy * cy + cz * cz <= (s * s) * dd && wd > 0 && ww <= reach * reach &&
         r.tMin >= 0 && r.tMax * dd <= wd + s * stdx::sqrt(dd);
}

/// base[index[k]] on every lane k (every index valid), for floats or
/// 32-bit integers.
template <int N, class T>
PAPRSEK_SIMD_INLINE auto gatherLanes(const T* base, const vint<N>& index) {
  static_assert(sizeof(T) == 4);
  using V = std::conditional_t<std::is_same_v<T, float>, vfloat<N>, vint<N>>;
  constexpr bool kFloat = std::is_same_v<T, float>;
#if defined(__AVX512F__)
  if constexpr (N == 16) {
    const __m512i i = static_cast<__m512i>(index);
    if constexpr (kFloat) return V(_mm512_i32gather_ps(i, base, 4));
    if constexpr (!kFloat) return V(_mm512_i32gather_epi32(i, base, 4));
  }
#endif
#if defined(__AVX2__)
  if constexpr (N == 8) {
    const __m256i i = static_cast<__m256i>(index);
    if constexpr (kFloat) return V(_mm256_i32gather_ps(base, i, 4));
    if constexpr (!kFloat) return V(_mm256_i32gather_epi32(base, i, 4));
  }
#endif
  return V([&](int k) { return base[index[k]]; });
}

/// Each lane's cell as LightBuffer::cell finds it, operation for
/// operation: its entries from begin to end (none where `lanes` is off or
/// the cell holds none).
template <int N>
PAPRSEK_SIMD_INLINE void cellsOf(const LightBuffer& buffer, const vfloat<N>& x, const vfloat<N>& y,
                                 const vfloat<N>& z, vmask<N> lanes, vint<N>& begin, vint<N>& end) {
  const vfloat<N> ax = stdx::abs(x), ay = stdx::abs(y), az = stdx::abs(z);
  const vmask<N> onX = ax >= ay && ax >= az, onY = !onX && ay >= az, onZ = !onX && !onY;
  // The largest axis m, and the next two in turn: y, z on x; z, x on y; x, y on z.
  vfloat<N> major = z, s = x, t = y;
  where(onX, major) = x, where(onX, s) = y, where(onX, t) = z;
  where(onY, major) = y, where(onY, s) = z, where(onY, t) = x;
  const vfloat<N> inv = 1 / stdx::abs(major);
  s *= inv, t *= inv;
  vint<N> face(0);
  where(toIntMask<N>(onY), face) = 2;
  where(toIntMask<N>(onZ), face) = 4;
  where(toIntMask<N>(major < 0), face) += 1;
  const float side = float(buffer.resolution());
  auto index = [&](const vfloat<N>& c) PAPRSEK_SIMD_INLINE_LAMBDA {
    vfloat<N> f = (c + 1) * 0.5f * side;
    where(!(f >= 0), f) = 0.0f;
    where(f >= side, f) = side - 1;
    return stdx::static_simd_cast<vint<N>>(f);
  };
  const LightBuffer::FaceWindows& w = buffer.faces();
  const vint<N> cx = index(s) - gatherLanes<N>(w.x0, face);
  const vint<N> cy = index(t) - gatherLanes<N>(w.y0, face);
  const vint<N> width = gatherLanes<N>(w.width, face);
  const vimask<N> inside = toIntMask<N>(lanes) && cx >= 0 && cy >= 0 && cx < width &&
                           cy < gatherLanes<N>(w.height, face);
  vint<N> cell = gatherLanes<N>(w.firstCell, face) + cy * width + cx;
  where(!inside, cell) = 0;
  const int32_t* starts = buffer.cellStarts().data();
  begin = gatherLanes<N>(starts, cell), end = gatherLanes<N>(starts + 1, cell);
  where(!inside, end) = begin;
}

/// Which of `lanes` (rays runsToLight answers for) the spheres of
/// `buffer` block: the lanes go down their cells' lists side by side, a
/// sphere per lane, each up to the first sphere that blocks it or lies
/// beyond its origin.
template <int N>
vmask<N> blockedInLightBuffer(const LightBuffer& buffer, const RayPacket<N>& r, vmask<N> lanes,
                              TraceCounters& c) {
  vmask<N> blocked(false);
  for (const LightBuffer::Sphere& s : buffer.everywhere()) {
    const vmask<N> open = lanes && !blocked;
    c.intersectionTests += uint64_t(stdx::popcount(open));
    blocked = blocked || (open && sphereCrossedOf(r, s.x, s.y, s.z, s.radius * s.radius));
    if (stdx::all_of(blocked || !lanes)) return blocked;
  }
  const Vec3 light = buffer.light();
  const vfloat<N> x = r.ox - light.x, y = r.oy - light.y, z = r.oz - light.z;
  vint<N> at, last;
  cellsOf<N>(buffer, x, y, z, lanes && !blocked, at, last);
  // No point of the ray lies further from the light than its origin does,
  // give or take 2 kSlack (runsToLight); the rest allows for rounding.
  const vfloat<N> far = stdx::sqrt(x * x + y * y + z * z) * (1 + 1e-5f) + 4 * LightBuffer::kSlack;
  const float* sphere = &buffer.entries().data()->x;
  vmask<N> live = toFloatMask<N>(at < last);
  while (stdx::any_of(live)) {
    vint<N> k = at;
    where(!toIntMask<N>(live), k) = 0;  // entry 0 exists when any lane is live
    const vint<N> s = k * 4;            // four floats a sphere
    const vfloat<N> cx = gatherLanes<N>(sphere, s), cy = gatherLanes<N>(sphere + 1, s);
    const vfloat<N> cz = gatherLanes<N>(sphere + 2, s), radius = gatherLanes<N>(sphere + 3, s);
    // A sphere beyond the origin ends the lane's list: the rest lie further.
    const vfloat<N> lx = cx - light.x, ly = cy - light.y, lz = cz - light.z;
    const vfloat<N> past = far + stdx::abs(radius);
    live = live && lx * lx + ly * ly + lz * lz <= past * past;
    if (stdx::none_of(live)) break;
    c.intersectionTests += uint64_t(stdx::popcount(live));
    const vmask<N> crossed = live && sphereCrossedOf(r, cx, cy, cz, radius * radius);
    blocked = blocked || crossed;
    at += 1;
    live = live && !crossed && toFloatMask<N>(at < last);
  }
  return blocked;
}

}  // namespace paprsek::fast
