#include "grid/traced_prediction.h"

#include <algorithm>
#include <cstring>

#if defined(__SSSE3__)
#include <tmmintrin.h>
#endif

#include "grid/cell_geometry.h"
#include "grid/quantize.h"

namespace paprsek::grid {
namespace {

// A channel as it travels (grid_codec.h: a multiple of 1/4096) and then as
// the byte a reconstruction stores, round(255 c) clamped, in integers.
uint8_t byteOf(float channel) {
  // A multiple of 1/4096 times 4096 is a whole number: no rounding needed.
  const int64_t fixed = int64_t(double(quantizeChannel(channel)) * 4096.0);
  return uint8_t(std::clamp<int64_t>((fixed * 255 + 2048) / 4096, 0, 255));
}

struct CornerBytes {
  uint8_t rgb[4][4];  // R, G, B and a pad byte, so a corner loads as one word
};

/// The bytes of the corners a w x h cell's pixels take (cells are mostly a
/// few pixels: a 1 x 1 one takes its top-left only).
CornerBytes cornerBytes(const GridFrame& g, const Cell& c, int w, int h) {
  CornerBytes out{};
  for (size_t k = 0; k < 4; ++k) {
    if ((k & 1 && w < 2) || (k & 2 && h < 2)) continue;
    const Rgb& color = g.samples[c.corners[k]].color;
    out.rgb[k][0] = byteOf(color.r);
    out.rgb[k][1] = byteOf(color.g);
    out.rgb[k][2] = byteOf(color.b);
  }
  return out;
}

/// Calls each(offset, rgb, count) for every run of traced pixels that
/// share a prediction: `count` pixels from byte `offset` of
/// grid.tracedPixels predicted by the corner bytes `rgb`. Each row of a
/// cell is two runs, its halves, each nearest one corner.
template <class Each>
void forEachTracedRun(const GridFrame& g, Each&& each) {
  size_t at = 0;
  for (const Cell& c : g.cells) {
    if (c.fill != CellFill::Traced) continue;
    const CellBox box = cellBox(g, c);
    const int w = box.columns.size(), h = box.rows.size();
    const CornerBytes bytes = cornerBytes(g, c, w, h);  // once a cell, not once a pixel
    const int left = (w + 1) / 2;  // pixel i is in the right half when 2 i >= w
    for (int j = 0; j < h; ++j) {
      const int top = 2 * j >= h ? kBottomLeft : kTopLeft;
      each(at, bytes.rgb[top], left);
      each(at + size_t(left) * 3, bytes.rgb[top + 1], w - left);
      at += size_t(w) * 3;
    }
  }
}

}  // namespace

std::vector<uint8_t> tracedResiduals(const GridFrame& g) {
  std::vector<uint8_t> out(g.tracedPixels.size());
  const uint8_t* in = g.tracedPixels.data();
  forEachTracedRun(g, [&](size_t at, const uint8_t* rgb, int count) {
    for (size_t k = at; k < at + size_t(count) * 3; k += 3)
      for (size_t ch = 0; ch < 3; ++ch) out[k + ch] = uint8_t(in[k + ch] - rgb[ch]);
  });
  return out;
}

void restoreTracedPixels(GridFrame& g) {
  uint8_t* pixels = g.tracedPixels.data();  // not through the vector: it could alias the bytes
  const uint8_t* end = pixels + g.tracedPixels.size();
  forEachTracedRun(g, [&](size_t at, const uint8_t* rgb, int count) {
    uint8_t* p = pixels + at;
    int x = 0;
#if defined(__SSSE3__)
    // Four pixels at a time: the corner's bytes spread over 12 lanes, the
    // last 4 lanes add 0 to the bytes after the run, which are stored back
    // unchanged (so 16 bytes must remain in the buffer).
    if (count >= 4) {
      uint32_t word;
      std::memcpy(&word, rgb, 4);
      const __m128i spread = _mm_setr_epi8(0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, -1, -1, -1, -1);
      const __m128i add = _mm_shuffle_epi8(_mm_cvtsi32_si128(int(word)), spread);
      for (; x + 4 <= count && p + 16 <= end; x += 4, p += 12) {
        const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
        _mm_storeu_si128(reinterpret_cast<__m128i*>(p), _mm_add_epi8(v, add));
      }
    }
#else
    (void)end;
#endif
    for (; x < count; ++x, p += 3)
      for (size_t ch = 0; ch < 3; ++ch) p[ch] = uint8_t(p[ch] + rgb[ch]);
  });
}

}  // namespace paprsek::grid
