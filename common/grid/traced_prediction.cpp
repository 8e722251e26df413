#include "grid/traced_prediction.h"

#include <algorithm>

#include "grid/cell_geometry.h"
#include "grid/grid_codec.h"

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
  uint8_t rgb[4][3];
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

/// Calls each(offset, predicted) for every channel of every traced pixel,
/// offset being its index in grid.tracedPixels.
template <class Each>
void forEachTracedChannel(const GridFrame& g, Each&& each) {
  size_t at = 0;
  for (const Cell& c : g.cells) {
    if (c.fill != CellFill::Traced) continue;
    const CellBox box = cellBox(g, c);
    const int w = box.columns.size(), h = box.rows.size();
    const CornerBytes bytes = cornerBytes(g, c, w, h);  // once a cell, not once a pixel
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        // The nearest corner: the quadrant of the cell the pixel is in.
        const int corner = (2 * i >= w ? kTopRight : kTopLeft) + (2 * j >= h ? 2 : 0);
        for (uint8_t byte : bytes.rgb[corner]) each(at++, byte);
      }
  }
}

}  // namespace

std::vector<uint8_t> tracedResiduals(const GridFrame& g) {
  std::vector<uint8_t> out(g.tracedPixels.size());
  forEachTracedChannel(
      g, [&](size_t at, uint8_t predicted) { out[at] = uint8_t(g.tracedPixels[at] - predicted); });
  return out;
}

void restoreTracedPixels(GridFrame& g) {
  forEachTracedChannel(g, [&](size_t at, uint8_t predicted) {
    g.tracedPixels[at] = uint8_t(g.tracedPixels[at] + predicted);
  });
}

}  // namespace paprsek::grid
