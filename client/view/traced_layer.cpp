#include "view/traced_layer.h"

#include <algorithm>

#if defined(__SSSE3__)
#include <tmmintrin.h>
#endif

#include "grid/cell_geometry.h"

namespace paprsek::client {
namespace {

/// `count` pixels of packed RGB from `rgb` to 0xAARRGGBB at `out`. Four at
/// a time where 16 bytes can be read (before `end`), one at a time after.
void packRow(const uint8_t* rgb, const uint8_t* end, int count, uint32_t* out) {
  int x = 0;
#if defined(__SSSE3__)
  const __m128i order = _mm_setr_epi8(2, 1, 0, -1, 5, 4, 3, -1, 8, 7, 6, -1, 11, 10, 9, -1);
  const __m128i alpha = _mm_set1_epi32(int(0xff000000u));
  for (; x + 4 <= count && rgb + 16 <= end; x += 4, rgb += 12) {
    const __m128i in = _mm_loadu_si128(reinterpret_cast<const __m128i*>(rgb));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + x),
                     _mm_or_si128(_mm_shuffle_epi8(in, order), alpha));
  }
#else
  (void)end;
#endif
  for (; x < count; ++x, rgb += 3)
    out[x] = 0xff000000u | uint32_t(rgb[0]) << 16 | uint32_t(rgb[1]) << 8 | rgb[2];
}

}  // namespace

void placeTracedPixels(const grid::GridFrame& grid, TracedLayer& layer) {
  layer.width = grid.width, layer.height = grid.height;
  layer.pixels.resize(size_t(grid.width) * size_t(grid.height));  // the rest may stay stale
  layer.rowsBegin = grid.height, layer.rowsEnd = 0;
  const uint8_t* rgb = grid.tracedPixels.data();  // cell after cell, row by row
  const uint8_t* end = rgb + grid.tracedPixels.size();
  for (const grid::Cell& cell : grid.cells) {
    if (cell.fill != grid::CellFill::Traced) continue;
    const grid::CellBox box = grid::cellBox(grid, cell);
    if (box.pixelCount() == 0) continue;
    layer.rowsBegin = std::min(layer.rowsBegin, box.rows.begin);
    layer.rowsEnd = std::max(layer.rowsEnd, box.rows.end);
    const int w = box.columns.size();
    for (int y = box.rows.begin; y < box.rows.end; ++y, rgb += size_t(w) * 3)
      packRow(rgb, end, w,
              layer.pixels.data() + size_t(y) * size_t(grid.width) + box.columns.begin);
  }
}

}  // namespace paprsek::client
