#include "grid/validate.h"

#include "grid/cell_geometry.h"

namespace paprsek::grid {
namespace {

std::optional<std::string> outOfRange(const char* what, int value, int lo, int hi) {
  if (value >= lo && value <= hi) return std::nullopt;
  return std::string(what) + " " + std::to_string(value) + " is outside " + std::to_string(lo) +
         ".." + std::to_string(hi);
}

/// Walks the leaves of one quadtree in preorder, checking that they tile it.
class TreeWalk {
 public:
  explicit TreeWalk(const GridFrame& g) : g_(g) {}

  std::optional<std::string> base(uint32_t x, uint32_t y) { return node(x, y, 0); }
  size_t next() const { return next_; }

 private:
  std::optional<std::string> node(uint32_t x, uint32_t y, int level) {
    if (next_ >= g_.cells.size()) return "cells end inside the base cell at " + where(x, y);
    const Cell& c = g_.cells[next_];
    if (c.level > g_.depth)
      return "cell " + std::to_string(next_) + ": level " + std::to_string(c.level) +
             " is deeper than the grid's depth " + std::to_string(g_.depth);
    if (c.level > level) {
      const uint32_t half = g_.cellSpan(level + 1);
      for (auto [dx, dy] : {std::pair{0u, 0u}, {half, 0u}, {0u, half}, {half, half}})
        if (auto e = node(x + dx, y + dy, level + 1)) return e;
      return std::nullopt;
    }
    if (c.level < level || c.x != x || c.y != y)
      return "cell " + std::to_string(next_) + " is not the leaf expected at " + where(x, y);
    return leaf(c);
  }

  std::optional<std::string> leaf(const Cell& c) {
    // The cell's name is made only for an error: a frame has thousands.
    auto name = [index = next_] { return "cell " + std::to_string(index); };
    ++next_;
    if (int(c.fill) >= kCellFillCount)
      return name() + ": unknown fill " + std::to_string(int(c.fill));
    for (uint32_t s : c.corners)
      if (s >= g_.samples.size()) return name() + ": sample " + std::to_string(s) + " out of range";
    if (c.fill == CellFill::Textured)
      for (uint32_t s : c.corners)
        if (const Sample& x = g_.samples[s]; x.texture < 0 || !(x.depth > 0))
          return name() + ": textured, but its sample " + std::to_string(s) +
                 (x.texture < 0 ? " has no texture" : " has no depth");
    return std::nullopt;
  }

  static std::string where(uint32_t x, uint32_t y) {
    return "lattice point (" + std::to_string(x) + ", " + std::to_string(y) + ")";
  }

  const GridFrame& g_;
  size_t next_ = 0;
};

}  // namespace

std::optional<std::string> validate(const GridFrame& g) {
  if (auto e = outOfRange("width", g.width, 1, kMaxImageDimension)) return e;
  if (auto e = outOfRange("height", g.height, 1, kMaxImageDimension)) return e;
  if (auto e = outOfRange("scale", g.scale, 1, 4)) return e;
  if (auto e = outOfRange("base width", g.baseWidth, 1, kMaxBaseDimension)) return e;
  if (auto e = outOfRange("base height", g.baseHeight, 1, kMaxBaseDimension)) return e;
  if (auto e = outOfRange("depth", g.depth, 0, kMaxDepth)) return e;
  TreeWalk walk(g);
  const uint32_t span = g.cellSpan(0);
  for (uint32_t j = 0; j < uint32_t(g.baseHeight); ++j)
    for (uint32_t i = 0; i < uint32_t(g.baseWidth); ++i)
      if (auto e = walk.base(i * span, j * span)) return e;
  if (walk.next() != g.cells.size())
    return std::to_string(g.cells.size() - walk.next()) + " cells beyond the last base cell";
  if (const size_t bytes = tracedPixelBytes(g); bytes != g.tracedPixels.size())
    return "traced cells hold " + std::to_string(bytes) + " pixel bytes, the frame " +
           std::to_string(g.tracedPixels.size());
  return std::nullopt;
}

}  // namespace paprsek::grid
