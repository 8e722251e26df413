#pragma once
// The renderer's own fill of interpolated and textured cells: the grid's
// reconstruction rule (common/grid/reconstruct.cpp), a register's width of
// a row's pixels (8 or 16) at a time with the very same operations in the
// same order, so the bytes equal those of every other reconstruction.

#include <cstdint>

#include "grid/cell_geometry.h"
#include "grid/grid_frame.h"
#include "render/subsample/texture_table.h"

namespace paprsek {

/// An Interpolate cell of `g` into its RGB8 image `image`.
void interpolateCell(const grid::GridFrame& g, const grid::Cell& cell, const grid::CellBox& box,
                     uint8_t* image);

/// A Textured cell: the texture sampled at the interpolated coordinates,
/// times the interpolated modulating colour, plus the additive one. A
/// checker is evaluated on those pixels at once, and a checker cell lying
/// in one check (grid::cellInOneCheck) takes that check's texel throughout.
void texturedCell(const grid::GridFrame& g, const grid::Cell& cell, const grid::CellBox& box,
                  const TextureTable& textures, uint8_t* image);

}  // namespace paprsek
