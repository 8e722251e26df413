// The grid's wire form: predictive coding in canonical order, and refusal
// of malformed input with a reason, never a crash.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "grid/canonical_order.h"
#include "grid/grid_codec.h"
#include "grid/zstd_frame.h"
#include "render/subsample/grid_export.h"

namespace paprsek::grid {
namespace {

const std::filesystem::path kVectors =
    std::filesystem::path(PAPRSEK_SOURCE_DIR) / "tests/data/grid";

TEST(GridCodec, PredictorsNameOnlyEarlierSamples) {
  const GridFrame g = loadGridFiles(kVectors / "textured").grid;
  const std::vector<Predictor> predictors = canonicalPredictors(g).value();
  ASSERT_EQ(predictors.size(), g.samples.size());
  EXPECT_EQ(predictors[0].kind, Predictor::None);
  constexpr int kParents[] = {0, 1, 3, 2, 4};
  size_t splits = 0;
  for (size_t i = 0; i < predictors.size(); ++i) {
    const Predictor& p = predictors[i];
    for (int k = 0; k < kParents[p.kind]; ++k) ASSERT_LT(p.from[size_t(k)], i) << i;
    splits += p.kind == Predictor::Mean2 || p.kind == Predictor::Mean4;
  }
  EXPECT_EQ(splits, g.samples.size() - size_t(g.baseWidth + 1) * size_t(g.baseHeight + 1));
}

// Quantisation rounds as std::round does (halves away from zero) on the
// fixed-point steps of colours (1/4096) and texture coordinates (1/65536),
// ties and their neighbours included.
TEST(GridCodec, QuantisationRoundsHalvesAwayFromZero) {
  for (int i = 0; i < 200000; ++i) {
    const float steps = float(i) * 0.25f;  // whole, quarter and half steps
    for (float nudge : {-1e-3f, 0.0f, 1e-3f}) {
      const float c = (steps + nudge) / 4096.0f;
      ASSERT_EQ(quantizeChannel(c), std::min(std::round(c * 4096.0f), 65535.0f) / 4096.0f) << c;
      const float t = (steps + nudge) / 65536.0f;
      ASSERT_EQ(quantizeCoordinate(t), std::round(t * 65536.0f) / 65536.0f) << t;
      ASSERT_EQ(quantizeCoordinate(-t), std::round(-t * 65536.0f) / 65536.0f) << -t;
    }
  }
  // The largest float below a half, which rounding by adding a half takes up.
  const float justBelowHalf = std::nextafter(0.5f, 0.0f);
  EXPECT_EQ(quantizeChannel(justBelowHalf / 4096.0f), 0.0f);
  EXPECT_EQ(quantizeCoordinate(justBelowHalf / 65536.0f), 0.0f);
  EXPECT_EQ(quantizeCoordinate(-justBelowHalf / 65536.0f), 0.0f);
  EXPECT_EQ(quantizeChannel(-1.0f), 0.0f);
  EXPECT_EQ(quantizeChannel(std::nanf("")), 0.0f);
  EXPECT_EQ(quantizeChannel(1e9f), 65535.0f / 4096.0f);
}

/// A base grid of w x h cells of `pixels` x `pixels` over a smooth
/// horizontal gradient.
GridFrame gradient(int w, int h, int pixels = 4) {
  GridFrame g;
  g.width = w * pixels, g.height = h * pixels, g.baseWidth = w, g.baseHeight = h, g.depth = 0;
  for (int y = 0; y <= h; ++y)
    for (int x = 0; x <= w; ++x) {
      Sample s;
      s.color = quantize({float(x) / float(w), 0.5f, float(y) / float(h)});
      g.samples.push_back(s);
    }
  for (uint32_t y = 0; y < uint32_t(h); ++y)
    for (uint32_t x = 0; x < uint32_t(w); ++x) {
      const uint32_t tl = y * uint32_t(w + 1) + x, bl = tl + uint32_t(w + 1);
      g.cells.push_back({x, y, 0, CellFill::Interpolate, {tl, tl + 1, bl, bl + 1}});
    }
  return g;
}

TEST(GridCodec, SmoothSamplesCostLittle) {
  const GridFrame g = gradient(160, 120);
  const std::vector<uint8_t> wire = encodeGrid(g);
  EXPECT_EQ(decodeGrid(wire), g);
  // 19,481 samples of 6 bytes each raw; predicted, a gradient is nearly free.
  EXPECT_LT(wire.size(), g.samples.size() / 4) << wire.size();
}

TEST(GridCodec, TracedPixelsSurviveWhateverTheirCornersHold) {
  GridFrame g = gradient(3, 2);
  g.cells[1].fill = CellFill::Traced;              // 4x4 pixels
  g.samples[1].color = {0.1234567f, -2.0f, 1e9f};  // unquantised, negative, huge
  g.samples[2].color = {std::nanf(""), 0.5f, 1.0f};
  for (int i = 0; i < 16 * 3; ++i) g.tracedPixels.push_back(uint8_t(i * 37));
  const GridFrame back = decodeGrid(encodeGrid(g));
  EXPECT_EQ(back.tracedPixels, g.tracedPixels);
  EXPECT_EQ(back.cells, g.cells);
}

TEST(GridCodec, TracedPixelsOfCellsOfEveryWidthSurvive) {
  // Rows of 1 to 10 pixels a half: the decoder restores runs of four pixels
  // at a time where it can, up to the last byte of the frame.
  for (int pixels : {2, 3, 7, 8, 9, 13, 16, 20}) {
    GridFrame g = gradient(3, 2, pixels);
    for (Cell& c : g.cells) c.fill = CellFill::Traced;
    for (int i = 0; i < g.width * g.height * 3; ++i)
      g.tracedPixels.push_back(uint8_t(i * 37 + i / 7));
    EXPECT_EQ(decodeGrid(encodeGrid(g)).tracedPixels, g.tracedPixels) << pixels;
  }
}

TEST(GridCodec, EveryTruncationIsRefusedWithAReason) {
  const std::vector<uint8_t> wire = encodeGrid(loadGridFiles(kVectors / "mirrors").grid);
  for (size_t n = 0; n < wire.size(); n += 97) {
    const std::vector<uint8_t> cut(wire.begin(), wire.begin() + ptrdiff_t(n));
    EXPECT_THROW(decodeGrid(cut), GridCodecError) << n;
  }
}

TEST(GridCodec, RefusesAGridOfAnotherVersion) {
  const std::vector<uint8_t> raw = {'P', 'G', 'R', 'D', 1, 0, 0, 0, 0};
  try {
    decodeGrid(zstdCompress(raw, "test"));
    FAIL() << "a version 1 grid decoded";
  } catch (const GridCodecError& e) {
    EXPECT_NE(std::string(e.what()).find("version 1, expected 4"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace paprsek::grid
