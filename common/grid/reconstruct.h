#pragma once
// The grid's reconstruction rule, written once (docs/GRID.md). Every
// consumer follows it: the renderer's own fill, the probe's software
// reconstruction and, in a fragment shader, the client.
//
// For each pixel of a leaf cell, at its centre (px + .5, py + .5):
//   fx = (px + .5 - x0) / (x1 - x0), fy = (py + .5 - y0) / (y1 - y0)
//   bilerp(q) = (q[TL] (1 - fx) + q[TR] fx) (1 - fy) + (q[BL] (1 - fx) + q[BR] fx) fy
//   Interpolate: pixel = bilerp(color)
//   Textured:    pixel = texture(u, v) * bilerp(modulate) + bilerp(add), where
//                q = 1 / depth, u = bilerp(u q) / bilerp(q), v = bilerp(v q) / bilerp(q)
//                (perspective-correct: exact across a plane whatever its
//                coordinates' spread; the top-left corner's texture; bitmaps
//                sampled bilinearly without mipmaps, procedural textures by
//                their formula)
//   Traced:      pixel = the cell's traced pixel
//   Corner:      pixel = color[TL]
// then each channel is clamped to [0, 1] and stored as round(255 c).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "grid/grid_frame.h"

namespace paprsek::grid {

/// The textures a grid's textured samples refer to, by index.
class TextureSource {
 public:
  virtual ~TextureSource() = default;
  virtual Rgb sample(int32_t texture, float u, float v) const = 0;
};

/// A channel in [0, 1] (clamped) as an 8-bit value, rounded to nearest.
inline uint8_t channelByte(float v) {
  v = v < 0 ? 0 : (v > 1 ? 1 : v);  // NaN stays NaN here and becomes 0 below
  return v >= 0 ? uint8_t(v * 255.0f + 0.5f) : 0;
}

/// Writes one interpolated (Interpolate, Textured or Corner) cell into an
/// RGB8 image of grid.width x grid.height. `textures` is needed only for
/// Textured cells.
void reconstructCell(const GridFrame& grid, const Cell& cell, const TextureSource* textures,
                     uint8_t* image);

/// The whole traced image (grid.width x grid.height RGB8). Throws
/// std::invalid_argument when the grid has textured cells and no textures,
/// or when it is inconsistent (see validate()).
void reconstruct(const GridFrame& grid, const TextureSource* textures, std::vector<uint8_t>& image);

/// The grid view's colour of a cell by its fill, RGB8: interpolated green,
/// textured blue, traced red, corner-filled yellow.
inline constexpr uint8_t kOutlineColors[kCellFillCount][3] = {
    {40, 220, 60}, {60, 140, 255}, {255, 60, 40}, {255, 220, 0}};

/// Draws each leaf cell's outline (top and left edges) in its
/// kOutlineColors colour, the thesis's grid view, on the displayed RGB8 image of
/// width x height (the traced image shown grid.scale times larger).
void drawCellOutlines(const GridFrame& grid, uint8_t* image, int width, int height);

}  // namespace paprsek::grid
