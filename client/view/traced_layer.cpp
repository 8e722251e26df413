#include "view/traced_layer.h"

#include <algorithm>

#include "grid/cell_geometry.h"

namespace paprsek::client {

void placeTracedPixels(const grid::GridFrame& grid, TracedLayer& layer) {
  layer.width = grid.width, layer.height = grid.height;
  layer.pixels.resize(size_t(grid.width) * size_t(grid.height));  // the rest may stay stale
  layer.rowsBegin = grid.height, layer.rowsEnd = 0;
  const uint8_t* rgb = grid.tracedPixels.data();  // cell after cell, row by row
  for (const grid::Cell& cell : grid.cells) {
    if (cell.fill != grid::CellFill::Traced) continue;
    const grid::CellBox box = grid::cellBox(grid, cell);
    if (box.pixelCount() == 0) continue;
    layer.rowsBegin = std::min(layer.rowsBegin, box.rows.begin);
    layer.rowsEnd = std::max(layer.rowsEnd, box.rows.end);
    for (int y = box.rows.begin; y < box.rows.end; ++y) {
      uint32_t* out = layer.pixels.data() + size_t(y) * size_t(grid.width) + box.columns.begin;
      for (int x = 0; x < box.columns.size(); ++x, rgb += 3)
        out[x] = 0xff000000u | uint32_t(rgb[0]) << 16 | uint32_t(rgb[1]) << 8 | rgb[2];
    }
  }
}

}  // namespace paprsek::client
