#pragma once
// Predictive coding of the traced cells' pixels in the grid's wire form:
// each pixel travels as its difference (mod 256, per channel) from the
// colour of its cell's nearest corner, which it usually shares unless an
// edge runs between them. Integer arithmetic only, so the encoder and
// every decoder predict the same bytes.

#include <cstdint>
#include <vector>

#include "grid/grid_frame.h"

namespace paprsek::grid {

/// The traced pixels of a valid grid as residuals, in the same order.
std::vector<uint8_t> tracedResiduals(const GridFrame& grid);
/// Turns grid.tracedPixels from residuals back into pixels, in place;
/// grid.cells must tile the grid with corners among grid.samples, and
/// grid.tracedPixels hold tracedPixelBytes.
void restoreTracedPixels(GridFrame& grid);

}  // namespace paprsek::grid
