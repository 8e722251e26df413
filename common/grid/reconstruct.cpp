#include "grid/reconstruct.h"

#include <stdexcept>
#include <string>

#include "grid/cell_geometry.h"
#include "grid/validate.h"

namespace paprsek::grid {
namespace {

Rgb operator*(Rgb a, float s) { return {a.r * s, a.g * s, a.b * s}; }
Rgb operator+(Rgb a, Rgb b) { return {a.r + b.r, a.g + b.g, a.b + b.b}; }
Rgb operator*(Rgb a, Rgb b) { return {a.r * b.r, a.g * b.g, a.b * b.b}; }

/// Bilinear weights of the four corners at one point of a cell.
struct Weights {
  float tl, tr, bl, br;
  Weights(float fx, float fy)
      : tl((1 - fx) * (1 - fy)), tr(fx * (1 - fy)), bl((1 - fx) * fy), br(fx * fy) {}
  template <class T>
  T blend(const T& a, const T& b, const T& c, const T& d) const {
    return a * tl + b * tr + c * bl + d * br;
  }
};

void store(uint8_t* p, Rgb c) {
  p[0] = channelByte(c.r), p[1] = channelByte(c.g), p[2] = channelByte(c.b);
}

template <class PixelFn>
void forEachPixel(const GridFrame& grid, const Cell& cell, uint8_t* image, PixelFn&& pixel) {
  const CellBox box = cellBox(grid, cell);
  const float w = box.x1 - box.x0, h = box.y1 - box.y0;
  for (int y = box.rows.begin; y < box.rows.end; ++y) {
    const float fy = (float(y) + 0.5f - box.y0) / h;
    uint8_t* row = image + (size_t(y) * size_t(grid.width)) * 3;
    for (int x = box.columns.begin; x < box.columns.end; ++x)
      store(row + size_t(x) * 3, pixel(Weights((float(x) + 0.5f - box.x0) / w, fy)));
  }
}

void texturedCell(const GridFrame& grid, const Cell& cell, const TextureSource& textures,
                  uint8_t* image) {
  const CellCorners corners(grid, cell);
  const Sample &a = corners.a, &b = corners.b, &c = corners.c, &d = corners.d;
  // Perspective-correct: u / depth, v / depth and 1 / depth blend bilinearly.
  const float qa = 1 / a.depth, qb = 1 / b.depth, qc = 1 / c.depth, qd = 1 / d.depth;
  forEachPixel(grid, cell, image, [&](const Weights& k) {
    const float q = k.blend(qa, qb, qc, qd);
    const float u = k.blend(a.u * qa, b.u * qb, c.u * qc, d.u * qd) / q;
    const float v = k.blend(a.v * qa, b.v * qb, c.v * qc, d.v * qd) / q;
    return textures.sample(a.texture, u, v) *
               k.blend(a.modulate, b.modulate, c.modulate, d.modulate) +
           k.blend(a.add, b.add, c.add, d.add);
  });
}

}  // namespace

void reconstructCell(const GridFrame& grid, const Cell& cell, const TextureSource* textures,
                     uint8_t* image) {
  const CellCorners corners(grid, cell);
  const Sample &a = corners.a, &b = corners.b, &c = corners.c, &d = corners.d;
  switch (cell.fill) {
    case CellFill::Interpolate:
      forEachPixel(grid, cell, image,
                   [&](const Weights& k) { return k.blend(a.color, b.color, c.color, d.color); });
      break;
    case CellFill::Textured:
      if (!textures) throw std::invalid_argument("grid: a textured cell needs its textures");
      texturedCell(grid, cell, *textures, image);
      break;
    case CellFill::Corner:
      forEachPixel(grid, cell, image, [&](const Weights&) { return a.color; });
      break;
    case CellFill::Traced:
      break;  // its pixels are copied by reconstruct()
  }
}

void reconstruct(const GridFrame& grid, const TextureSource* textures,
                 std::vector<uint8_t>& image) {
  if (auto error = validate(grid)) throw std::invalid_argument("grid: " + *error);
  image.assign(size_t(grid.width) * size_t(grid.height) * 3, 0);
  const uint8_t* traced = grid.tracedPixels.data();
  for (const Cell& cell : grid.cells) {
    if (cell.fill != CellFill::Traced) {
      reconstructCell(grid, cell, textures, image.data());
      continue;
    }
    const CellBox box = cellBox(grid, cell);
    const size_t rowBytes = size_t(box.columns.size()) * 3;
    for (int y = box.rows.begin; y < box.rows.end; ++y, traced += rowBytes)
      std::copy(traced, traced + rowBytes,
                image.data() + (size_t(y) * size_t(grid.width) + size_t(box.columns.begin)) * 3);
  }
}

void drawCellOutlines(const GridFrame& grid, uint8_t* image, int width, int height) {
  const int k = grid.scale;
  for (const Cell& cell : grid.cells) {
    const CellBox box = cellBox(grid, cell);
    if (box.pixelCount() == 0) continue;
    const uint8_t* color = kOutlineColors[int(cell.fill)];
    auto paint = [&](int x, int y) {
      if (x < width && y < height)
        std::copy(color, color + 3, image + (size_t(y) * size_t(width) + size_t(x)) * 3);
    };
    for (int x = box.columns.begin * k; x < box.columns.end * k; ++x) paint(x, box.rows.begin * k);
    for (int y = box.rows.begin * k; y < box.rows.end * k; ++y) paint(box.columns.begin * k, y);
  }
}

}  // namespace paprsek::grid
