#pragma once
// A grid frame turned into what the GPU draws (no OpenGL here): a record
// per leaf cell with its pixel rectangle and corner samples, the samples'
// values as flat float arrays, all read by the vertex shader from texture
// buffers, and the traced cells' pixels put in place (traced_layer.h).
// Cells come in runs of one fill, each drawn by its own shader (a software
// rasteriser runs every branch of a shader), the textured ones grouped by
// texture, so each texture is bound once per frame.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "grid/checker.h"
#include "grid/grid_frame.h"
#include "view/traced_layer.h"

namespace paprsek::client {

/// One leaf cell as the vertex shader reads it: three RGBA32UI texels.
struct CellRecord {
  uint16_t pixels[4];   // columns begin, end, rows begin, end (cell_geometry.h)
  uint32_t fill;        // grid::CellFill
  uint32_t unused;      // keeps the box in a texel of its own
  float box[4];         // x0, y0, x1 - x0, y1 - y0: the cell in image coordinates
  uint32_t corners[4];  // sample indices, TL TR BL BR
};
static_assert(sizeof(CellRecord) == 48);

/// Consecutive cells of `cells`.
struct CellRun {
  uint32_t first = 0, count = 0;
};

/// Consecutive textured cells of one texture.
struct TextureGroup {
  int32_t texture = -1;
  CellRun run;
};

/// A line of the grid overlay (G): a rectangle in displayed-frame pixels.
struct OutlineRect {
  uint16_t rect[4];  // x0, y0, x1, y1, half-open
  uint8_t color[4];  // RGB, then padding
};
static_assert(sizeof(OutlineRect) == 12);

inline constexpr std::size_t kTexturedFloats = 12;

struct GridDrawList {
  std::vector<CellRecord> cells;  // the runs below, one after another
  CellRun interpolated, corner;
  std::vector<TextureGroup> groups;  // the textured cells, after the others
  // 4 per sample: r, g, b, 0; then, when a checker's cells join the
  // interpolated ones, 4 per sample again: the sample under its check.
  std::vector<float> colors;
  // kTexturedFloats per sample when any cell is textured: u / depth, v / depth,
  // 1 / depth (blended, they give perspective-correct u, v), 0, modulate, 0, add, 0.
  std::vector<float> textured;
  TracedLayer traced;  // the Traced cells, drawn by none of the runs
  // Scratch, kept for its storage.
  std::vector<CellRecord> byFill[grid::kCellFillCount];
  std::vector<uint64_t> textureKeys;
};

/// The scene's checkers by texture id: nullptr for a bitmap; ids past the
/// end are bitmaps too.
using CheckerLookup = std::span<const grid::CheckerPattern* const>;

/// Fills `list` from a validated grid (decodeGrid validates), reusing its
/// storage from frame to frame. A textured cell of a checker whose corners
/// lie well inside one check has every pixel in that check (a pixel's
/// coordinates blend the corners' with positive weights), so it joins the
/// interpolated cells with the corners' colours under that check, its
/// colour times modulate plus add: the same picture within a rounding, at
/// a third of the values to interpolate per pixel.
void buildDrawList(const grid::GridFrame& grid, CheckerLookup checkers, GridDrawList& list);

/// The outlines drawCellOutlines paints (reconstruct.h), as rectangles:
/// each leaf's top and left edges at the displayed scale, in cell order, so
/// later ones cover earlier ones as there.
void buildOutlines(const grid::GridFrame& grid, std::vector<OutlineRect>& rects);

}  // namespace paprsek::client
