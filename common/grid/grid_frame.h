#pragma once
// The adaptive grid of one frame (thesis 3.2.1) as data: what the renderer
// produces, the server streams, and the probe and the client reconstruct.
// The reconstruction rule is in reconstruct.h and docs/GRID.md.
//
// Geometry: the traced image is width x height pixels, rows top to bottom.
// The base grid has baseWidth x baseHeight cells; each may be split into
// four, up to `depth` times. Sample positions live on a lattice of
// (baseWidth << depth) x (baseHeight << depth) steps over the image: lattice
// point (X, Y) is the image point (X * width / (baseWidth << depth),
// Y * height / (baseHeight << depth)) in pixel-edge coordinates, where pixel
// (i, j) covers [i, i + 1) x [j, j + 1) and has its centre at (i + .5, j + .5).

#include <array>
#include <cstdint>
#include <vector>

namespace paprsek::grid {

/// A colour in display space (the values the image stores, over 255), not
/// clamped: interpolation clamps only when it writes a pixel.
struct Rgb {
  float r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};

/// How a leaf cell's pixels are made.
enum class CellFill : uint8_t {
  Interpolate = 0,  // bilinear blend of the four corner colours at pixel centres
  Textured = 1,     // texture(perspective-correct uv) * bilinear modulate + bilinear add
  Traced = 2,       // every pixel traced: the pixels travel with the grid
  Corner = 3,       // every pixel takes the top-left corner's colour
};
inline constexpr int kCellFillCount = 4;

/// One traced grid point.
struct Sample {
  Rgb color;  // the traced colour
  // Textured samples (texture >= 0): texture-space coordinates and the
  // lighting split, so that color = texture(u, v) * modulate + add, and the
  // hit's view depth (along the camera's axis, > 0), by which a textured
  // cell interpolates its coordinates perspective-correct.
  int32_t texture = -1;
  float u = 0, v = 0;
  Rgb modulate, add;
  float depth = 0;
  bool operator==(const Sample&) const = default;
};

enum Corner { kTopLeft = 0, kTopRight = 1, kBottomLeft = 2, kBottomRight = 3 };

/// A leaf cell of the quadtree over one base cell.
struct Cell {
  uint32_t x = 0, y = 0;  // lattice point of the top-left corner
  uint8_t level = 0;      // 0: a base cell; each split adds one
  CellFill fill = CellFill::Interpolate;
  std::array<uint32_t, 4> corners{};  // sample indices, in Corner order
  bool operator==(const Cell&) const = default;
};

struct GridFrame {
  int width = 0, height = 0;          // traced image, pixels
  int scale = 1;                      // each traced pixel is shown as scale x scale
  int baseWidth = 0, baseHeight = 0;  // base cells
  int depth = 0;                      // split levels the lattice allows
  std::vector<Sample> samples;
  std::vector<Cell> cells;  // leaves: base cells in row order, each quadtree in preorder
  // The pixels of Traced cells, RGB8, cell after cell in `cells` order,
  // each cell's pixel rectangle row by row (cell_geometry.h).
  std::vector<uint8_t> tracedPixels;

  uint32_t latticeWidth() const { return uint32_t(baseWidth) << depth; }
  uint32_t latticeHeight() const { return uint32_t(baseHeight) << depth; }
  /// Lattice steps across a cell of `level`.
  uint32_t cellSpan(int level) const { return 1u << (depth - level); }
  bool operator==(const GridFrame&) const = default;
};

/// A leaf cell's four corner samples by name, as the reconstruction reads them.
struct CellCorners {
  const Sample &a, &b, &c, &d;  // top left, top right, bottom left, bottom right
  CellCorners(const GridFrame& g, const Cell& cell)
      : a(g.samples[cell.corners[kTopLeft]]),
        b(g.samples[cell.corners[kTopRight]]),
        c(g.samples[cell.corners[kBottomLeft]]),
        d(g.samples[cell.corners[kBottomRight]]) {}
};

}  // namespace paprsek::grid
