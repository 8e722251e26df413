#pragma once
// Which pixels a grid cell owns and where their centres fall inside it.
// A pixel belongs to the cell that holds its centre (cells are half-open:
// [x0, x1) x [y0, y1)), so every pixel has exactly one cell. Computed in
// integers, so every consumer finds the same pixels.

#include <cstddef>
#include <cstdint>

#include "grid/grid_frame.h"

namespace paprsek::grid {

struct PixelRange {
  int begin = 0, end = 0;  // [begin, end)
  int size() const { return end > begin ? end - begin : 0; }
};

struct CellBox {
  float x0, y0, x1, y1;  // image coordinates of the cell's corners
  PixelRange columns, rows;
  int pixelCount() const { return columns.size() * rows.size(); }
};

/// First pixel whose centre is at or right of lattice point `point` of
/// `steps` lattice steps over `pixels` pixels.
int firstPixelFrom(uint64_t point, uint64_t steps, int pixels);
/// Image coordinate of a lattice point.
float latticeToImage(uint64_t point, uint64_t steps, int pixels);

CellBox cellBox(const GridFrame& grid, uint32_t x, uint32_t y, int level);
inline CellBox cellBox(const GridFrame& grid, const Cell& c) {
  return cellBox(grid, c.x, c.y, c.level);
}
/// The bytes the traced cells' pixels take (RGB), as grid.tracedPixels
/// holds them.
size_t tracedPixelBytes(const GridFrame& grid);

}  // namespace paprsek::grid
