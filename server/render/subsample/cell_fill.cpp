#include "render/subsample/cell_fill.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>

#include "grid/checker.h"
#include "render/simd/lanes.h"

#ifdef __AVX2__
#include <immintrin.h>
#endif

namespace paprsek {
namespace {

// Pixels of a row filled at once: a register of floats (sixteen with
// AVX-512, where a 1280x720 frame's 80x60 cells are sixteen pixels wide).
#if defined(__AVX512F__) && defined(__AVX512BW__)
constexpr int L = 16;
#else
constexpr int L = 8;
#endif

/// Stores `n` pixels given as words (r in the low byte, then g, b) as RGB
/// bytes at `p`, touching no byte beyond them: cells next to each other
/// are filled at the same time.
PAPRSEK_SIMD_INLINE void storePixels(uint8_t* p, const uint32_t* words, int n) {
  static_assert(std::endian::native == std::endian::little, "r is the word's first byte");
#if defined(__AVX512F__) && defined(__AVX512BW__)
  if (n == 16) {  // packed in a register: 48 bytes in one masked store
    const __m512i w = _mm512_load_si512(words);
    const __m512i bytes =
        _mm512_shuffle_epi8(w, _mm512_broadcast_i32x4(_mm_setr_epi8(0, 1, 2, 4, 5, 6, 8, 9, 10, 12,
                                                                    13, 14, -1, -1, -1, -1)));
    const __m512i packed = _mm512_permutexvar_epi32(
        _mm512_setr_epi32(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, 3, 7, 11, 15), bytes);
    _mm512_mask_storeu_epi32(p, 0x0fff, packed);
    return;
  }
#endif
#ifdef __AVX2__
  if (n == 8) {  // packed in registers: 24 bytes in two stores
    const __m256i w = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(words));
    const __m256i bytes = _mm256_shuffle_epi8(
        w, _mm256_setr_epi8(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1,  //
                            0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1));
    const __m256i packed =
        _mm256_permutevar8x32_epi32(bytes, _mm256_setr_epi32(0, 1, 2, 4, 5, 6, 3, 7));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(p), _mm256_castsi256_si128(packed));
    _mm_storel_epi64(reinterpret_cast<__m128i*>(p + 16), _mm256_extracti128_si256(packed, 1));
    return;
  }
#endif
  // Four bytes a pixel, whose last the next pixel overwrites; three for the last.
  for (int i = 0; i + 1 < n; ++i, p += 3) std::memcpy(p, &words[i], 4);
  std::memcpy(p, &words[n - 1], 3);
}

/// The bilinear weights of the four corners at W pixel centres.
template <int W>
struct Weights {
  vfloat<W> tl, tr, bl, br;
  PAPRSEK_SIMD_INLINE vfloat<W> blend(float a, float b, float c, float d) const {
    return a * tl + b * tr + c * bl + d * br;
  }
};

/// channelByte: vmax and vmin give their second operand for a NaN, so a
/// NaN becomes 0.
template <class V>
PAPRSEK_SIMD_INLINE auto channelBytes(V v) {
  return stdx::static_simd_cast<stdx::rebind_simd_t<int32_t, V>>(
      vmin(vmax(v, V(0.0f)), V(1.0f)) * 255.0f + 0.5f);
}

template <class V>
PAPRSEK_SIMD_INLINE auto pixelWords(V r, V g, V b) {
  return channelBytes(r) | channelBytes(g) << 8 | channelBytes(b) << 16;
}

/// Calls pixels(weights, n) for each group of up to W pixels of a row
/// of the cell and stores the words it returns. Column groups outside,
/// rows inside: a group's weights across are the same on every row.
template <int W, class PixelsFn>
PAPRSEK_SIMD_INLINE void fillGroups(const grid::GridFrame& g, const grid::CellBox& box,
                                    uint8_t* image, PixelsFn&& pixels) {
  using V = vfloat<W>;
  const float w = box.x1 - box.x0, h = box.y1 - box.y0;
  const V lane([](int i) { return float(i); });
  for (int x0 = box.columns.begin; x0 < box.columns.end; x0 += W) {
    const V fx = (lane + float(x0) + 0.5f - box.x0) / w, gx = 1.0f - fx;
    const int n = std::min(W, box.columns.end - x0);
    for (int y = box.rows.begin; y < box.rows.end; ++y) {
      const float fy = (float(y) + 0.5f - box.y0) / h, gy = 1 - fy;
      const auto rgb = pixels(Weights<W>{gx * gy, fx * gy, gx * fy, fx * fy}, n);
      alignas(64) uint32_t words[W];
      rgb.copy_to(reinterpret_cast<int32_t*>(words), stdx::element_aligned);
      storePixels(image + (size_t(y) * size_t(g.width) + size_t(x0)) * 3, words, n);
    }
  }
}

/// Runs fill.template operator()<W>() with the group width that suits the
/// cell: eight pixels for a cell that narrow (80x60 cells at 640x480), a
/// register's width (L) otherwise.
template <class Fill>
PAPRSEK_SIMD_INLINE void withGroupWidth(const grid::CellBox& box, Fill&& fill) {
  if (L > 8 && box.columns.end - box.columns.begin <= 8)
    fill.template operator()<8>();
  else
    fill.template operator()<L>();
}

float component(const grid::Rgb& c, int a) { return a == 0 ? c.r : (a == 1 ? c.g : c.b); }

/// A texel's channels at a group's pixels.
template <class V>
using Texels = std::array<V, 3>;

/// The checker at a group's points, its formula lane by lane: the same
/// texels as its sample().
template <class V>
PAPRSEK_SIMD_INLINE Texels<V> checkerTexels(const CheckerTexture& c, V u, V v) {
  const auto odd = grid::checkerOdd(u, v, c.checks());
  const Color even = c.even(), oddColor = c.odd();
  Texels<V> t;
  for (int a = 0; a < 3; ++a) {
    t[size_t(a)] = V(even[a]);
    where(odd, t[size_t(a)]) = V(oddColor[a]);
  }
  return t;
}

/// Any other texture at the first `n` of a group's points, through sampleMany.
template <class V>
PAPRSEK_SIMD_INLINE Texels<V> sampledTexels(const TextureTable& textures, int32_t texture, V u, V v,
                                            int n) {
  constexpr int W = int(V::size());
  Vec2 uv[W];
  for (int i = 0; i < n; ++i) uv[i] = {u[i], v[i]};
  Color texel[W] = {};
  textures.sampleMany(texture, uv, n, texel);
  Texels<V> t;
  for (int a = 0; a < 3; ++a) t[size_t(a)] = V([&](int i) { return texel[i][a]; });
  return t;
}

}  // namespace

void interpolateCell(const grid::GridFrame& g, const grid::Cell& cell, const grid::CellBox& box,
                     uint8_t* image) {
  // The corner colours copied out: read through the samples, every row
  // would load them again, since the image's bytes may alias anything.
  const grid::CellCorners q(g, cell);
  const grid::Rgb a = q.a.color, b = q.b.color, c = q.c.color, d = q.d.color;
  withGroupWidth(box, [&]<int W>() PAPRSEK_SIMD_INLINE_LAMBDA {
    fillGroups<W>(g, box, image, [&](const Weights<W>& k, int) PAPRSEK_SIMD_INLINE_LAMBDA {
      return pixelWords(k.blend(a.r, b.r, c.r, d.r), k.blend(a.g, b.g, c.g, d.g),
                        k.blend(a.b, b.b, c.b, d.b));
    });
  });
}

void texturedCell(const grid::GridFrame& g, const grid::Cell& cell, const grid::CellBox& box,
                  const TextureTable& textures, uint8_t* image) {
  const grid::CellCorners q(g, cell);
  const int32_t texture = q.a.texture;
  // Perspective-correct, as reconstruct.cpp: u / z, v / z and 1 / z blend.
  const float qa = 1 / q.a.depth, qb = 1 / q.b.depth, qc = 1 / q.c.depth, qd = 1 / q.d.depth;
  // The corners' terms copied out, as in interpolateCell.
  const float ua = q.a.u * qa, ub = q.b.u * qb, uc = q.c.u * qc, ud = q.d.u * qd;
  const float va = q.a.v * qa, vb = q.b.v * qb, vc = q.c.v * qc, vd = q.d.v * qd;
  const grid::Rgb modulate[4] = {q.a.modulate, q.b.modulate, q.c.modulate, q.d.modulate};
  const grid::Rgb add[4] = {q.a.add, q.b.add, q.c.add, q.d.add};
  auto blendOf = [&](const grid::Rgb* c, const auto& k, int a) PAPRSEK_SIMD_INLINE_LAMBDA {
    return k.blend(component(c[0], a), component(c[1], a), component(c[2], a), component(c[3], a));
  };
  const CheckerTexture* checker = textures.checker(texture);
  // A checker cell in one check: every pixel's texel is that check's.
  const bool oneCheck = checker && grid::cellInOneCheck(g, cell, checker->checks());
  const Color oneTexel = oneCheck ? checker->sample({q.a.u, q.a.v}) : Color{};
  withGroupWidth(box, [&]<int W>() PAPRSEK_SIMD_INLINE_LAMBDA {
    using V = vfloat<W>;
    fillGroups<W>(g, box, image, [&](const Weights<W>& k, int n) PAPRSEK_SIMD_INLINE_LAMBDA {
      const auto texels = [&]() PAPRSEK_SIMD_INLINE_LAMBDA -> Texels<V> {
        if (oneCheck) return {V(oneTexel[0]), V(oneTexel[1]), V(oneTexel[2])};
        const V w = k.blend(qa, qb, qc, qd);
        const V u = k.blend(ua, ub, uc, ud) / w, v = k.blend(va, vb, vc, vd) / w;
        return checker ? checkerTexels(*checker, u, v) : sampledTexels(textures, texture, u, v, n);
      };
      const Texels<V> t = texels();
      auto channel = [&](int a) PAPRSEK_SIMD_INLINE_LAMBDA {
        return t[size_t(a)] * blendOf(modulate, k, a) + blendOf(add, k, a);
      };
      return pixelWords(channel(0), channel(1), channel(2));
    });
  });
}

}  // namespace paprsek
