#include "grid_builder.h"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <random>
#include <utility>

#include "grid/cell_geometry.h"

namespace paprsek::test {
namespace {

using grid::Cell;
using grid::CellFill;
using grid::GridFrame;
using grid::Sample;

class Builder {
 public:
  Builder(const GridRecipe& r) : r_(r), random_(r.seed) {}

  GridFrame build() {
    g_.width = r_.width, g_.height = r_.height, g_.scale = r_.scale;
    g_.baseWidth = r_.baseWidth, g_.baseHeight = r_.baseHeight, g_.depth = r_.depth;
    const uint32_t span = g_.cellSpan(0);
    for (uint32_t j = 0; j < uint32_t(r_.baseHeight); ++j)
      for (uint32_t i = 0; i < uint32_t(r_.baseWidth); ++i) node(i * span, j * span, 0);
    return std::move(g_);
  }

 private:
  double uniform(double lo, double hi) { return std::uniform_real_distribution(lo, hi)(random_); }

  void node(uint32_t x, uint32_t y, int level) {
    if (level < r_.depth && uniform(0, 1) < r_.splitChance) {
      const uint32_t half = g_.cellSpan(level + 1);
      for (auto [dx, dy] : {std::pair{0u, 0u}, {half, 0u}, {0u, half}, {half, half}})
        node(x + dx, y + dy, level + 1);
      return;
    }
    leaf(x, y, level);
  }

  CellFill pickFill() {
    std::discrete_distribution<int> pick(std::begin(r_.fillWeights), std::end(r_.fillWeights));
    return CellFill(pick(random_));
  }

  void leaf(uint32_t x, uint32_t y, int level) {
    Cell c{x, y, uint8_t(level), pickFill(), {}};
    const uint32_t s = g_.cellSpan(level);
    const bool textured = c.fill == CellFill::Textured;
    // A textured cell's corners share one texture, as the renderer's do.
    const int32_t texture = textured ? int32_t(uniform(0, r_.textures)) : -1;
    const std::pair<uint32_t, uint32_t> at[4] = {{x, y}, {x + s, y}, {x, y + s}, {x + s, y + s}};
    for (int k = 0; k < 4; ++k)
      c.corners[size_t(k)] = textured ? newSample(texture) : sharedSample(at[k]);
    if (c.fill == CellFill::Traced) {
      const int bytes = grid::cellBox(g_, c).pixelCount() * 3;
      for (int b = 0; b < bytes; ++b) g_.tracedPixels.push_back(uint8_t(random_()));
    }
    g_.cells.push_back(c);
  }

  grid::Rgb color(double lo, double hi) {
    return {float(uniform(lo, hi)), float(uniform(lo, hi)), float(uniform(lo, hi))};
  }

  uint32_t sharedSample(std::pair<uint32_t, uint32_t> point) {
    auto [it, added] = points_.try_emplace(point, uint32_t(g_.samples.size()));
    if (added) {
      Sample s;
      s.color = color(-0.2, 1.2);
      g_.samples.push_back(s);
    }
    return it->second;
  }

  uint32_t newSample(int32_t texture) {
    Sample s;
    s.color = color(0, 1);
    s.texture = texture;
    s.u = float(uniform(-3, 3)), s.v = float(uniform(-3, 3));
    s.modulate = color(0, 1.3), s.add = color(-0.05, 0.3);
    s.depth = float(uniform(1, 8));
    g_.samples.push_back(s);
    return uint32_t(g_.samples.size() - 1);
  }

  const GridRecipe& r_;
  std::mt19937 random_;
  GridFrame g_;
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> points_;
};

}  // namespace

GridFrame buildGrid(const GridRecipe& recipe) { return Builder(recipe).build(); }

void layOnAFloor(grid::GridFrame& g, float pixelsPerUnit) {
  for (const Cell& c : g.cells) {
    if (c.fill != CellFill::Textured) continue;
    const grid::CellBox b = grid::cellBox(g, c);
    const float xs[4] = {b.x0, b.x1, b.x0, b.x1}, ys[4] = {b.y0, b.y0, b.y1, b.y1};
    for (int k = 0; k < 4; ++k) {
      Sample& s = g.samples[c.corners[size_t(k)]];
      s.depth = 1 + 3 * ys[k] / float(g.height);
      s.u = (xs[k] - 0.37f * float(g.width)) / pixelsPerUnit * s.depth;
      s.v = ys[k] / pixelsPerUnit * s.depth;
    }
  }
}

std::vector<grid::TextureBitmap> testBitmaps(int count, uint32_t seed) {
  std::mt19937 random(seed);
  std::vector<grid::TextureBitmap> bitmaps;
  for (int i = 0; i < count; ++i) {
    grid::TextureBitmap b;
    b.width = 3 + i * 2, b.height = 4 + i;
    b.repeat = i % 2 == 0;
    b.period = i % 3 == 2 ? 0.5f : 1.0f;
    for (int k = 0; k < b.width * b.height * 3; ++k) b.rgb.push_back(uint8_t(random()));
    bitmaps.push_back(std::move(b));
  }
  return bitmaps;
}

ImageDifference compareImages(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  ImageDifference d;
  if (a.size() != b.size() || a.empty()) return d;
  double sum = 0;
  size_t one = 0, two = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    const int e = std::abs(int(a[i]) - int(b[i]));
    sum += double(e) * e;
    d.maxChannelDifference = std::max(d.maxChannelDifference, e);
    one += e <= 1, two += e <= 2;
  }
  d.withinOne = double(one) / double(a.size());
  d.withinTwo = double(two) / double(a.size());
  d.psnrDb = sum == 0 ? std::numeric_limits<double>::infinity()
                      : 10 * std::log10(255.0 * 255.0 / (sum / double(a.size())));
  return d;
}

}  // namespace paprsek::test
