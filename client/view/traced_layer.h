#pragma once
// The traced cells' pixels, which travel exact, put in place on the CPU: an
// image of the traced size, packed 0xAARRGGBB (BGRA in memory), rows top
// down (the grid view's target layout), uploaded into the target before
// the GPU draws the other cells.
// Such cells are a few pixels each: as quads of their own they cost a
// software rasteriser far more than a copy.

#include <cstdint>
#include <vector>

#include "grid/grid_frame.h"

namespace paprsek::client {

struct TracedLayer {
  std::vector<uint32_t> pixels;  // width x height; only the traced cells' pixels are current
  int width = 0, height = 0;
  int rowsBegin = 0, rowsEnd = 0;  // the rows that hold traced pixels
  bool empty() const { return rowsBegin >= rowsEnd; }
};

/// Puts a validated grid's traced pixels into `layer`, reusing its storage.
void placeTracedPixels(const grid::GridFrame& grid, TracedLayer& layer);

}  // namespace paprsek::client
