// The traced cells' pixels put in place on the CPU: each one where its
// cell says, packed BGRA, whatever the cells' widths (the packing takes
// four pixels at a time where it can) and up to the last byte.

#include "view/traced_layer.h"

#include <gtest/gtest.h>

#include "grid/cell_geometry.h"
#include "grid_builder.h"

namespace paprsek::client {
namespace {

TEST(TracedLayer, EveryTracedPixelLandsPackedInItsPlace) {
  // Odd sizes and deep splits: cells from under a pixel to 41 pixels wide,
  // mostly traced.
  for (auto [w, h, seed] : {std::tuple{157, 119, 1u}, {64, 48, 2u}, {333, 17, 3u}}) {
    test::GridRecipe recipe{.width = w,
                            .height = h,
                            .depth = 4,
                            .splitChance = 0.6,
                            .fillWeights = {1, 0, 6, 1},
                            .seed = seed};
    const grid::GridFrame g = test::buildGrid(recipe);
    TracedLayer layer;
    placeTracedPixels(g, layer);
    const uint8_t* rgb = g.tracedPixels.data();
    int checked = 0;
    for (const grid::Cell& c : g.cells) {
      if (c.fill != grid::CellFill::Traced) continue;
      const grid::CellBox b = grid::cellBox(g, c);
      for (int y = b.rows.begin; y < b.rows.end; ++y)
        for (int x = b.columns.begin; x < b.columns.end; ++x, rgb += 3, ++checked) {
          const uint32_t want =
              0xff000000u | uint32_t(rgb[0]) << 16 | uint32_t(rgb[1]) << 8 | rgb[2];
          ASSERT_EQ(layer.pixels[size_t(y) * size_t(w) + size_t(x)], want) << x << ", " << y;
          ASSERT_GE(y, layer.rowsBegin);
          ASSERT_LT(y, layer.rowsEnd);
        }
    }
    EXPECT_EQ(rgb, g.tracedPixels.data() + g.tracedPixels.size());
    EXPECT_GT(checked, w * h / 3);
  }
}

}  // namespace
}  // namespace paprsek::client
