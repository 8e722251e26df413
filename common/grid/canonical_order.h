#pragma once
// The grid's canonical sample order, which lets the wire form leave out
// each cell's corner indices: the base grid's corners row by row, then,
// level by level and cell by cell in the order the cells were split, each
// split's new points: top, left, centre, right and bottom, an edge
// midpoint already made by the neighbour on that edge being reused. The
// renderer creates its samples in this order; the decoder replays it.

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "grid/grid_frame.h"

namespace paprsek::grid {

/// The split structure as bits, base cells in row order, each quadtree in
/// preorder: 1 for a split cell (its four children follow: top-left,
/// top-right, bottom-left, bottom-right), 0 and two bits of fill for a
/// leaf. `grid.cells` must be valid.
std::vector<uint8_t> encodeStructure(const GridFrame& grid);

/// What the wire form predicts a sample's values from, always samples
/// earlier in canonical order: a split's new point from its cell's corners
/// (an edge midpoint from the edge's two ends, the centre from all four),
/// a base-grid corner from its left, upper and upper-left neighbours
/// (the median predictor of LOCO-I), or only one of them on the first row
/// or column. The first sample has nothing to go on.
struct Predictor {
  enum Kind : uint8_t { None, One, Median, Mean2, Mean4 };
  Kind kind = None;
  std::array<uint32_t, 4> from{};  // One: from[0]; Median: left, up, upper-left
  bool operator==(const Predictor&) const = default;
};

/// Rebuilds grid.cells (positions, levels, fills and canonical corners)
/// from those bits, for grid's sizes; returns the number of samples the
/// canonical order makes, and, when asked, each one's predictor. Throws
/// GridCodecError on malformed bits or more than `maxCells` cells.
size_t decodeStructure(std::span<const uint8_t> bits, GridFrame& grid, size_t maxCells,
                       std::vector<Predictor>* predictors = nullptr);

/// Each sample's predictor, or nothing when grid.cells (which must be
/// valid) do not name their corners in canonical order or grid does not
/// have exactly the samples that order makes.
std::optional<std::vector<Predictor>> canonicalPredictors(const GridFrame& grid);

/// Whether grid.cells name their corners in canonical order and grid has
/// exactly the samples that order makes.
bool hasCanonicalOrder(const GridFrame& grid);

}  // namespace paprsek::grid
