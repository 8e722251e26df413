// The grid's cells as the GPU gets them: a checker's textured cells whose
// corners lie well inside one check join the interpolated cells, with the
// corners' colours under that check; every other textured cell stays
// textured. (grid_view_test.cpp draws both against the rule.)

#include "view/grid_draw_list.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "grid_builder.h"

namespace paprsek::client {
namespace {

const grid::CheckerPattern kChecker{{0.9f, 0.8f, 0.7f}, {0.1f, 0.2f, 0.3f}, 1};

grid::GridFrame checkerFloor(uint32_t seed) {
  test::GridRecipe recipe{.width = 320,
                          .height = 240,
                          .depth = 3,
                          .fillWeights = {1, 4, 0, 0},
                          .textures = 1,
                          .seed = seed};
  grid::GridFrame g = test::buildGrid(recipe);
  test::layOnAFloor(g, 70);
  return g;
}

// The check (floor(u k), floor(v k)) of each of the cell's corners.
std::set<std::pair<float, float>> checksOf(const grid::GridFrame& g, const CellRecord& c,
                                           uint32_t offset) {
  std::set<std::pair<float, float>> checks;
  for (uint32_t corner : c.corners) {
    const grid::Sample& s = g.samples[corner - offset];
    checks.insert({std::floor(s.u * kChecker.checks), std::floor(s.v * kChecker.checks)});
  }
  return checks;
}

TEST(GridDrawList, CheckerCellsInsideOneCheckAreInterpolatedUnderIt) {
  const grid::GridFrame g = checkerFloor(3);
  const grid::CheckerPattern* checkers[] = {&kChecker};
  GridDrawList list;
  buildDrawList(g, checkers, list);
  const auto n = uint32_t(g.samples.size());
  ASSERT_EQ(list.colors.size(), size_t(n) * 8);
  int joined = 0, stayed = 0;
  for (uint32_t i = 0; i < list.interpolated.count; ++i) {
    const CellRecord& c = list.cells[list.interpolated.first + i];
    if (c.corners[0] < n) continue;  // an interpolated cell of the grid's own
    ++joined;
    EXPECT_EQ(checksOf(g, c, n).size(), 1u);
    for (uint32_t corner : c.corners) {
      const grid::Sample& s = g.samples[corner - n];
      ASSERT_GE(corner, n);
      const grid::Rgb t = grid::sampleChecker(kChecker, s.u, s.v);
      EXPECT_EQ(list.colors[corner * 4], t.r * s.modulate.r + s.add.r);
      EXPECT_EQ(list.colors[corner * 4 + 1], t.g * s.modulate.g + s.add.g);
      EXPECT_EQ(list.colors[corner * 4 + 2], t.b * s.modulate.b + s.add.b);
    }
  }
  ASSERT_EQ(list.groups.size(), 1u);
  for (uint32_t i = 0; i < list.groups[0].run.count; ++i) {
    const CellRecord& c = list.cells[list.groups[0].run.first + i];
    ++stayed;
    // Across checks, or too near an edge of one to trust the rounding.
    if (checksOf(g, c, 0).size() == 1) {
      bool nearAnEdge = false;
      for (uint32_t corner : c.corners)
        for (float t : {g.samples[corner].u, g.samples[corner].v})
          nearAnEdge |= std::fabs(t - std::round(t)) < 1e-3f;
      EXPECT_TRUE(nearAnEdge);
    }
  }
  EXPECT_GT(joined, 50);
  EXPECT_GT(stayed, 50);
}

TEST(GridDrawList, BitmapCellsStayTextured) {
  const grid::GridFrame g = checkerFloor(4);
  GridDrawList list;
  buildDrawList(g, {}, list);
  EXPECT_EQ(list.colors.size(), g.samples.size() * 4);
  for (uint32_t i = 0; i < list.interpolated.count; ++i)
    EXPECT_LT(list.cells[list.interpolated.first + i].corners[0], g.samples.size());
  ASSERT_EQ(list.groups.size(), 1u);
  EXPECT_GT(list.groups[0].run.count, 100u);
}

TEST(GridDrawList, CornersOfAnotherTextureOrNoPlaceStayTextured) {
  grid::GridFrame g = checkerFloor(5);
  // One corner of every textured cell on another texture, or at a
  // coordinate that is no number.
  size_t textured = 0;
  for (const grid::Cell& c : g.cells)
    if (c.fill == grid::CellFill::Textured) {
      grid::Sample& s = g.samples[c.corners[grid::kBottomRight]];
      if (textured++ % 2)
        s.texture = 1;
      else
        s.u = NAN;
    }
  const grid::CheckerPattern* checkers[] = {&kChecker, &kChecker};
  GridDrawList list;
  buildDrawList(g, checkers, list);
  for (uint32_t i = 0; i < list.interpolated.count; ++i)
    EXPECT_LT(list.cells[list.interpolated.first + i].corners[0], g.samples.size());
  EXPECT_GT(textured, 100u);
}

}  // namespace
}  // namespace paprsek::client
