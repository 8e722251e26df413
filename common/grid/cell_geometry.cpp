#include "grid/cell_geometry.h"

#include <algorithm>

namespace paprsek::grid {

int firstPixelFrom(uint64_t point, uint64_t steps, int pixels) {
  // Smallest p with p + 1/2 >= point * pixels / steps, i.e.
  // p >= (2 * point * pixels - steps) / (2 * steps).
  int64_t num = int64_t(2 * point * uint64_t(pixels)) - int64_t(steps);
  int64_t den = int64_t(2 * steps);
  int64_t p = num >= 0 ? (num + den - 1) / den : -((-num) / den);
  return int(std::clamp<int64_t>(p, 0, pixels));
}

float latticeToImage(uint64_t point, uint64_t steps, int pixels) {
  return float(double(point) * double(pixels) / double(steps));
}

CellBox cellBox(const GridFrame& grid, uint32_t x, uint32_t y, int level) {
  const uint64_t span = grid.cellSpan(level), sx = grid.latticeWidth(), sy = grid.latticeHeight();
  CellBox b;
  b.x0 = latticeToImage(x, sx, grid.width);
  b.x1 = latticeToImage(x + span, sx, grid.width);
  b.y0 = latticeToImage(y, sy, grid.height);
  b.y1 = latticeToImage(y + span, sy, grid.height);
  b.columns = {firstPixelFrom(x, sx, grid.width), firstPixelFrom(x + span, sx, grid.width)};
  b.rows = {firstPixelFrom(y, sy, grid.height), firstPixelFrom(y + span, sy, grid.height)};
  return b;
}

size_t tracedPixelBytes(const GridFrame& grid) {
  size_t bytes = 0;
  for (const Cell& c : grid.cells)
    if (c.fill == CellFill::Traced) bytes += size_t(cellBox(grid, c).pixelCount()) * 3;
  return bytes;
}

}  // namespace paprsek::grid
