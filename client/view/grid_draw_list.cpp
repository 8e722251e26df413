#include "view/grid_draw_list.h"

#include <algorithm>

#include "grid/cell_geometry.h"
#include "grid/reconstruct.h"

namespace paprsek::client {
namespace {

using grid::Cell;
using grid::CellFill;
using grid::GridFrame;

CellRecord recordOf(const GridFrame& grid, const Cell& cell) {
  const grid::CellBox b = grid::cellBox(grid, cell);
  CellRecord c;
  c.pixels[0] = uint16_t(b.columns.begin), c.pixels[1] = uint16_t(b.columns.end);
  c.pixels[2] = uint16_t(b.rows.begin), c.pixels[3] = uint16_t(b.rows.end);
  // The extent as reconstruct.cpp computes it (in float): the shaders need
  // not subtract it for every fragment.
  c.box[0] = b.x0, c.box[1] = b.y0, c.box[2] = b.x1 - b.x0, c.box[3] = b.y1 - b.y0;
  std::copy(cell.corners.begin(), cell.corners.end(), c.corners);
  c.fill = uint32_t(cell.fill);
  c.unused = 0;
  return c;
}

const grid::CheckerPattern* checkerOf(const grid::Sample& s, CheckerLookup checkers) {
  return s.texture >= 0 && size_t(s.texture) < checkers.size() ? checkers[size_t(s.texture)]
                                                               : nullptr;
}

/// The checker sample's colour under its own check: the texel times
/// modulate plus add, as reconstruct.cpp lights a textured pixel.
grid::Rgb underItsCheck(const grid::Sample& s, const grid::CheckerPattern& checker) {
  const grid::Rgb t = grid::sampleChecker(checker, s.u, s.v);
  return {t.r * s.modulate.r + s.add.r, t.g * s.modulate.g + s.add.g, t.b * s.modulate.b + s.add.b};
}

void putColor(float* c, const grid::Rgb& rgb) {
  c[0] = rgb.r, c[1] = rgb.g, c[2] = rgb.b, c[3] = 0;
}

void packSamples(const GridFrame& grid, bool anyTextured, bool anyChecked, CheckerLookup checkers,
                 GridDrawList& list) {
  const size_t n = grid.samples.size();
  list.colors.assign(n * (anyChecked ? 8 : 4), 0.0f);
  for (size_t i = 0; i < n; ++i) putColor(&list.colors[i * 4], grid.samples[i].color);
  if (anyChecked)
    for (size_t i = 0; i < n; ++i)
      if (const grid::CheckerPattern* checker = checkerOf(grid.samples[i], checkers))
        putColor(&list.colors[(n + i) * 4], underItsCheck(grid.samples[i], *checker));
  list.textured.resize(anyTextured ? n * kTexturedFloats : 0);
  if (!anyTextured) return;
  float* t = list.textured.data();
  for (const grid::Sample& s : grid.samples) {
    // Textured cells' corners all have a depth (validated); others none.
    const float q = s.texture >= 0 ? 1 / s.depth : 0;
    t[0] = s.u * q, t[1] = s.v * q, t[2] = q, t[3] = 0;
    t[4] = s.modulate.r, t[5] = s.modulate.g, t[6] = s.modulate.b, t[7] = 0;
    t[8] = s.add.r, t[9] = s.add.g, t[10] = s.add.b, t[11] = 0;
    t += kTexturedFloats;
  }
}

/// Groups the textured cells by texture, each group in image order: a sort
/// of one integer key per cell (texture, index), cheaper than comparing
/// records.
void groupTextured(const GridFrame& grid, const std::vector<CellRecord>& cells,
                   GridDrawList& list) {
  std::vector<uint64_t>& keys = list.textureKeys;
  keys.clear();
  for (uint32_t i = 0; i < cells.size(); ++i) {
    const CellRecord& c = cells[i];
    const auto texture =
        uint32_t(grid.samples[c.corners[grid::kTopLeft]].texture);  // validated >= 0
    keys.push_back(uint64_t(texture) << 32 | i);
  }
  std::sort(keys.begin(), keys.end());
  for (uint64_t key : keys) {
    const auto texture = int32_t(key >> 32);
    if (list.groups.empty() || list.groups.back().texture != texture)
      list.groups.push_back({texture, {uint32_t(list.cells.size()), 0}});
    ++list.groups.back().run.count;
    list.cells.push_back(cells[uint32_t(key)]);
  }
}

CellRun append(std::vector<CellRecord>& cells, const std::vector<CellRecord>& run) {
  CellRun r{uint32_t(cells.size()), uint32_t(run.size())};
  cells.insert(cells.end(), run.begin(), run.end());
  return r;
}

}  // namespace

void buildDrawList(const GridFrame& grid, CheckerLookup checkers, GridDrawList& list) {
  for (auto& run : list.byFill) run.clear();
  bool anyTextured = false, anyChecked = false;
  for (const Cell& cell : grid.cells) {
    if (cell.fill == CellFill::Traced) continue;  // placed by placeTracedPixels
    CellRecord c = recordOf(grid, cell);
    if (c.pixels[0] == c.pixels[1] || c.pixels[2] == c.pixels[3])
      continue;  // a cell narrower than a pixel owns none
    if (cell.fill == CellFill::Textured) {
      const grid::CheckerPattern* checker =
          checkerOf(grid.samples[cell.corners[grid::kTopLeft]], checkers);
      if (checker && grid::cellInOneCheck(grid, cell, checker->checks)) {
        // Its corners' colours under the check follow the samples' own.
        for (uint32_t& corner : c.corners) corner += uint32_t(grid.samples.size());
        c.fill = uint32_t(CellFill::Interpolate);
        list.byFill[int(CellFill::Interpolate)].push_back(c);
        anyChecked = true;
        continue;
      }
      anyTextured = true;
    }
    list.byFill[int(cell.fill)].push_back(c);
  }
  list.cells.clear();
  list.groups.clear();
  list.cells.reserve(grid.cells.size());
  list.interpolated = append(list.cells, list.byFill[int(CellFill::Interpolate)]);
  list.corner = append(list.cells, list.byFill[int(CellFill::Corner)]);
  groupTextured(grid, list.byFill[int(CellFill::Textured)], list);
  packSamples(grid, anyTextured, anyChecked, checkers, list);
  placeTracedPixels(grid, list.traced);
}

void buildOutlines(const GridFrame& grid, std::vector<OutlineRect>& rects) {
  const int k = grid.scale;
  rects.clear();
  rects.reserve(grid.cells.size() * 2);
  for (const Cell& cell : grid.cells) {
    const grid::CellBox b = grid::cellBox(grid, cell);
    if (b.pixelCount() == 0) continue;
    const uint8_t* rgb = grid::kOutlineColors[int(cell.fill)];
    const int x0 = b.columns.begin * k, x1 = b.columns.end * k;
    const int y0 = b.rows.begin * k, y1 = b.rows.end * k;
    OutlineRect top{{uint16_t(x0), uint16_t(y0), uint16_t(x1), uint16_t(y0 + 1)},
                    {rgb[0], rgb[1], rgb[2], 0}};
    OutlineRect left{{uint16_t(x0), uint16_t(y0), uint16_t(x0 + 1), uint16_t(y1)},
                     {rgb[0], rgb[1], rgb[2], 0}};
    rects.push_back(top);
    rects.push_back(left);
  }
}

}  // namespace paprsek::client
