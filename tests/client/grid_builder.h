#pragma once
// Hand-built grid frames for the grid view's tests: a quadtree split at
// random over a base grid, leaves of every fill, samples with colours
// outside [0, 1] (to test clamping), textured samples over small bitmaps,
// and traced cells with their pixels.

#include <cstdint>
#include <vector>

#include "grid/grid_frame.h"
#include "grid/texture_bitmap.h"

namespace paprsek::test {

struct GridRecipe {
  int width = 160, height = 120;  // traced pixels
  int scale = 1;
  int baseWidth = 8, baseHeight = 6;
  int depth = 3;
  double splitChance = 0.45;
  /// Chance of each fill for a leaf: Interpolate, Textured, Traced, Corner.
  double fillWeights[4] = {1, 1, 1, 1};
  int textures = 2;  // textured samples use ids below this
  uint32_t seed = 1;
};

grid::GridFrame buildGrid(const GridRecipe& recipe);

/// Gives the textured cells' corners the coordinates of a floor seen in
/// perspective: u, v grow by one every `pixelsPerUnit` pixels near the top,
/// the depth from 1 at the top to 4 at the bottom (each corner from its
/// place in the image), so checks cover many cells and cross others.
void layOnAFloor(grid::GridFrame& g, float pixelsPerUnit);

/// Small bitmaps of both wrap modes (and a period other than 1) for the
/// textured cells: `count` of them.
std::vector<grid::TextureBitmap> testBitmaps(int count, uint32_t seed);

/// RGB8 comparison of two images of the same size.
struct ImageDifference {
  double psnrDb = 0;
  int maxChannelDifference = 0;
  double withinOne = 0;  // share of channels that differ by at most 1
  double withinTwo = 0;
};
ImageDifference compareImages(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b);

}  // namespace paprsek::test
