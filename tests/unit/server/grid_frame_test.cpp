// The grid as data: which pixels a cell owns, validation, reconstruction.

#include <gtest/gtest.h>

#include "grid/cell_geometry.h"
#include "grid/reconstruct.h"
#include "grid/validate.h"

namespace paprsek::grid {
namespace {

/// One base cell over a 4x2 image, split once: four leaves.
GridFrame splitCell() {
  GridFrame g;
  g.width = 4, g.height = 2, g.baseWidth = 1, g.baseHeight = 1, g.depth = 1;
  // Samples on the 3x3 lattice, row by row; colour = (x / 2, y / 2, 0).
  for (int y = 0; y <= 2; ++y)
    for (int x = 0; x <= 2; ++x) {
      Sample sample;
      sample.color = {x / 2.0f, y / 2.0f, 0};
      g.samples.push_back(sample);
    }
  auto at = [](uint32_t x, uint32_t y) { return y * 3 + x; };
  for (auto [x, y] : {std::pair{0u, 0u}, {1u, 0u}, {0u, 1u}, {1u, 1u}})
    g.cells.push_back(
        {x, y, 1, CellFill::Interpolate, {at(x, y), at(x + 1, y), at(x, y + 1), at(x + 1, y + 1)}});
  return g;
}

TEST(CellGeometry, EveryPixelBelongsToExactlyOneCell) {
  GridFrame g;
  g.width = 37, g.height = 23, g.baseWidth = 5, g.baseHeight = 3, g.depth = 3;
  std::vector<int> owners(size_t(g.width * g.height), 0);
  const uint32_t span = g.cellSpan(3);
  for (uint32_t y = 0; y < g.latticeHeight(); y += span)
    for (uint32_t x = 0; x < g.latticeWidth(); x += span) {
      CellBox b = cellBox(g, x, y, 3);
      for (int py = b.rows.begin; py < b.rows.end; ++py)
        for (int px = b.columns.begin; px < b.columns.end; ++px) {
          ++owners[size_t(py * g.width + px)];
          EXPECT_GE(px + 0.5f, b.x0);
          EXPECT_LT(px + 0.5f, b.x1);
        }
    }
  for (int n : owners) ASSERT_EQ(n, 1);
}

TEST(Reconstruct, InterpolatesBilinearlyAtPixelCentres) {
  GridFrame g = splitCell();
  ASSERT_EQ(validate(g), std::nullopt);
  std::vector<uint8_t> image;
  reconstruct(g, nullptr, image);
  // Red follows x / 4 at pixel centres 0.5 .. 3.5; green y / 2 at 0.5, 1.5.
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) {
      EXPECT_EQ(image[size_t(y * 4 + x) * 3], channelByte((x + 0.5f) / 4)) << x << "," << y;
      EXPECT_EQ(image[size_t(y * 4 + x) * 3 + 1], channelByte((y + 0.5f) / 2)) << x << "," << y;
    }
}

TEST(Reconstruct, CornerFillAndTracedPixels) {
  GridFrame g = splitCell();
  g.cells[0].fill = CellFill::Corner;
  g.cells[3].fill = CellFill::Traced;
  g.tracedPixels = {10, 20, 30, 40, 50, 60};  // cell 3 holds pixels (2, 1) and (3, 1)
  ASSERT_EQ(validate(g), std::nullopt);
  std::vector<uint8_t> image;
  reconstruct(g, nullptr, image);
  EXPECT_EQ(image[0], 0);                     // pixel (0, 0) takes corner (0, 0): black
  EXPECT_EQ(image[(1 * 4 + 2) * 3 + 0], 10);  // traced pixels copied
  EXPECT_EQ(image[(1 * 4 + 3) * 3 + 2], 60);
}

/// A texture whose red channel is u / 4 and green v / 4.
struct CoordinateTexture final : TextureSource {
  Rgb sample(int32_t, float u, float v) const override { return {u / 4, v / 4, 0}; }
};

TEST(Reconstruct, TexturedCellsInterpolateCoordinatesPerspectiveCorrect) {
  // One cell over 4 x 2 pixels whose right edge is three times as deep as
  // its left: on a plane, u / depth and 1 / depth are affine across the
  // image, so u at a pixel is their blends' ratio, not u's own blend.
  GridFrame g = splitCell();
  g.depth = 0;
  g.samples = {g.samples[0], g.samples[2], g.samples[6], g.samples[8]};
  g.cells = {{0, 0, 0, CellFill::Textured, {0, 1, 2, 3}}};
  const float u[4] = {0, 4, 0, 4}, depth[4] = {1, 3, 1, 3};
  for (size_t k = 0; k < 4; ++k) {
    Sample& s = g.samples[k];
    s.texture = 0, s.u = u[k], s.v = 0, s.depth = depth[k], s.modulate = {1, 1, 1};
  }
  ASSERT_EQ(validate(g), std::nullopt);
  const CoordinateTexture texture;
  std::vector<uint8_t> image;
  reconstruct(g, &texture, image);
  for (int x = 0; x < 4; ++x) {
    const float fx = (x + 0.5f) / 4, q = (1 - fx) / 1 + fx / 3;
    EXPECT_EQ(image[size_t(x) * 3], channelByte(4 * fx / 3 / q / 4)) << x;
    EXPECT_NE(image[size_t(x) * 3], channelByte(fx)) << x;  // the blend of u alone
  }
}

TEST(Validate, NamesWhatIsWrong) {
  GridFrame g = splitCell();
  g.cells.pop_back();
  EXPECT_NE(validate(g)->find("cells end"), std::string::npos);
  g = splitCell();
  g.cells[1].corners[2] = 99;
  EXPECT_NE(validate(g)->find("sample 99 out of range"), std::string::npos);
  g = splitCell();
  g.cells[2].level = 9;
  EXPECT_NE(validate(g)->find("deeper than"), std::string::npos);
  g = splitCell();
  g.cells[3].fill = CellFill::Traced;
  EXPECT_NE(validate(g)->find("pixel bytes"), std::string::npos);
  g = splitCell();
  g.cells[0].fill = CellFill::Textured;
  EXPECT_NE(validate(g)->find("no texture"), std::string::npos);
  for (uint32_t k : g.cells[0].corners) g.samples[k].texture = 0, g.samples[k].depth = 1;
  EXPECT_EQ(validate(g), std::nullopt);
  g.samples[g.cells[0].corners[kBottomRight]].depth = 0;
  EXPECT_NE(validate(g)->find("no depth"), std::string::npos);
  g = splitCell();
  std::swap(g.cells[1], g.cells[2]);
  EXPECT_NE(validate(g)->find("not the leaf expected"), std::string::npos);
}

}  // namespace
}  // namespace paprsek::grid
