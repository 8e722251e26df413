#pragma once
// What adaptive subsampling did in one frame.

#include <array>
#include <cstddef>

#include "grid/grid_frame.h"

namespace paprsek {

struct SubsampleStats {
  size_t samples = 0;             // grid samples traced
  size_t pixelsTraced = 0;        // pixels of exact and edge-traced cells
  size_t pixelsInterpolated = 0;  // pixels of interpolated, textured and corner-filled cells
  size_t exactCells = 0;          // uniform cells traced against their one object
  size_t edgeCells = 0;           // cells still mixed at the depth limit
  size_t blendedCells = 0;        // of which interpolated, their colours agreeing
  std::array<size_t, grid::kCellFillCount> cellsByFill{};
  size_t strayedPixels = 0;  // exact-fill pixels that left their cell's path: traced fully
  int deepestLevel = 0;
  double sampleMs = 0;  // tracing and classifying grid samples, level by level
  double splitMs = 0;   // of which classifying cells (on the pool) and making the quadtrees
  double fillMs = 0;    // producing the cells' pixels
};

}  // namespace paprsek
