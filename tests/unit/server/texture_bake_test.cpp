// Textures as the grid's receivers get them: bitmaps and the checker, their sampling, their
// wire form, and procedural textures baked into them.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "grid/checker.h"
#include "grid/grid_codec.h"
#include "grid/texture_bitmap.h"
#include "grid/zstd_frame.h"
#include "render/subsample/texture_bake.h"
#include "render/texture/texture.h"

namespace paprsek {
namespace {

std::shared_ptr<Image8> noiseImage(int w, int h) {
  auto image = std::make_shared<Image8>(w, h);
  std::mt19937 rng(3);
  for (uint8_t& b : image->pixels) b = uint8_t(rng());
  return image;
}

TEST(TextureBake, ImageTexturesSampleAsTheRendererDoes) {
  for (WrapMode wrap : {WrapMode::Repeat, WrapMode::Clamp}) {
    const ImageTexture texture(noiseImage(7, 5), wrap);
    const grid::TextureBitmap bitmap = bakeTexture(texture);
    ASSERT_EQ(bitmap.width, 7);
    EXPECT_EQ(bitmap.repeat, wrap == WrapMode::Repeat);
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> uv(-3, 3);
    for (int i = 0; i < 2000; ++i) {
      const Vec2 p{uv(rng), uv(rng)};
      const Color want = texture.sample(p);
      const grid::Rgb got = grid::sampleBitmap(bitmap, p.x, p.y);
      // The same arithmetic; only a fused multiply-add may round it apart.
      ASSERT_NEAR(got.r, want.x, 1e-6f) << p.x << "," << p.y;
      ASSERT_NEAR(got.g, want.y, 1e-6f) << p.x << "," << p.y;
      ASSERT_NEAR(got.b, want.z, 1e-6f) << p.x << "," << p.y;
    }
  }
}

TEST(TextureBake, CheckerTravelsAsItsFormula) {
  const CheckerTexture checker({1, 0.5f, 0}, {0, 0.25f, 1}, 3);
  const grid::TextureBitmap t = bakeTexture(checker, 256);
  ASSERT_TRUE(t.checker);
  EXPECT_EQ(t.width, 0);
  EXPECT_TRUE(t.rgb.empty());
  EXPECT_NO_THROW(grid::validateBitmap(t));
  // The same colour as the renderer's everywhere, the checks' edges included.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> uv(-20, 20);
  for (int i = 0; i < 5000; ++i) {
    const float u = i % 2 ? uv(rng) : std::round(uv(rng) * 3) / 3, v = uv(rng);
    const Color want = checker.sample({u, v});
    EXPECT_EQ(grid::sampleBitmap(t, u, v), (grid::Rgb{want.x, want.y, want.z})) << u << "," << v;
  }
}

TEST(CheckerCells, OneCheckOnlyWellInsideIt) {
  // One cell of four textured corners at (u, v).
  const auto cellAt = [](std::array<std::pair<float, float>, 4> uv, int32_t otherTexture = 0) {
    grid::GridFrame g;
    for (size_t k = 0; k < 4; ++k) {
      grid::Sample s;
      s.texture = k == 3 ? otherTexture : 0;
      s.u = uv[k].first, s.v = uv[k].second, s.depth = 1;
      g.samples.push_back(s);
    }
    grid::Cell c{0, 0, 0, grid::CellFill::Textured, {0, 1, 2, 3}};
    return grid::cellInOneCheck(g, c, 2);  // checks of half a unit
  };
  using P = std::pair<float, float>;
  EXPECT_TRUE(cellAt({P{0.05f, 1.05f}, {0.45f, 1.05f}, {0.05f, 1.45f}, {0.45f, 1.45f}}));
  EXPECT_TRUE(cellAt({P{-0.45f, -0.05f}, {-0.3f, -0.05f}, {-0.45f, -0.2f}, {-0.1f, -0.4f}}));
  // Across an edge, near one, on another texture, or at no number.
  EXPECT_FALSE(cellAt({P{0.05f, 1.05f}, {0.55f, 1.05f}, {0.05f, 1.45f}, {0.45f, 1.45f}}));
  EXPECT_FALSE(cellAt({P{0.05f, 1.05f}, {0.49999f, 1.05f}, {0.05f, 1.45f}, {0.45f, 1.45f}}));
  EXPECT_FALSE(cellAt({P{0.05f, 1.05f}, {0.45f, 1.05f}, {0.05f, 1.45f}, {0.45f, 1.45f}}, 1));
  EXPECT_FALSE(cellAt({P{0.05f, 1.05f}, {0.45f, NAN}, {0.05f, 1.45f}, {0.45f, 1.45f}}));
  // Far out a check is narrower than the margin the rounding needs.
  EXPECT_FALSE(cellAt({P{3e6f, 1.05f}, {3e6f, 1.05f}, {3e6f, 1.45f}, {3e6f, 1.45f}}));
}

TEST(TextureBake, NonRepeatingTexturesClampTheUnitSquare) {
  const MarbleTexture marble({0.9f, 0.9f, 0.9f}, {0.2f, 0.2f, 0.3f}, 3, 2, 4, 7);
  const grid::TextureBitmap bitmap = bakeTexture(marble, 128);
  EXPECT_FALSE(bitmap.repeat);
  EXPECT_EQ(bitmap.period, 1.0f);
  // At texel centres the bitmap holds the formula's colour, to the byte.
  for (int j = 0; j < 128; j += 17)
    for (int i = 0; i < 128; i += 13) {
      const float u = (i + 0.5f) / 128, v = (j + 0.5f) / 128;
      EXPECT_NEAR(grid::sampleBitmap(bitmap, u, v).g, marble.sample({u, v}).y, 0.5f / 255 + 1e-6f);
    }
}

TEST(TextureBitmapCodec, RoundTrips) {
  grid::TextureBitmap b{3, 2, false, 0.25f, std::vector<uint8_t>(18), {}};
  for (size_t i = 0; i < b.rgb.size(); ++i) b.rgb[i] = uint8_t(i * 13);
  EXPECT_EQ(grid::decodeTextureBitmap(grid::encodeTextureBitmap(b)), b);
  const grid::TextureBitmap c =
      grid::checkerTexture({{0.9f, 0.9f, 0.85f}, {0.2f, 0.22f, 0.25f}, 1.5f});
  EXPECT_EQ(grid::decodeTextureBitmap(grid::encodeTextureBitmap(c)), c);
}

TEST(TextureBitmapCodec, RefusesBadBitmapsByName) {
  const auto refusal = [](grid::TextureBitmap b) {
    try {
      grid::validateBitmap(b);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(refusal({0, 2, true, 1, {}, {}}).find("empty"), std::string::npos);
  EXPECT_NE(refusal({5000, 1, true, 1, std::vector<uint8_t>(15000), {}}).find("limit"),
            std::string::npos);
  EXPECT_NE(refusal({2, 2, true, 1, std::vector<uint8_t>(11), {}}).find("11 bytes"),
            std::string::npos);
  EXPECT_NE(refusal({1, 1, true, NAN, std::vector<uint8_t>(3), {}}).find("period"),
            std::string::npos);
  const grid::CheckerPattern fine{{1, 1, 1}, {0, 0, 0}, 2};
  grid::TextureBitmap withTexels = grid::checkerTexture(fine);
  withTexels.width = withTexels.height = 1, withTexels.rgb.assign(3, 0);
  EXPECT_NE(refusal(withTexels).find("checker with texels"), std::string::npos);
  EXPECT_NE(refusal(grid::checkerTexture({{1, 1.5f, 1}, {0, 0, 0}, 2})).find("colours"),
            std::string::npos);
  EXPECT_NE(refusal(grid::checkerTexture({{1, 1, 1}, {0, NAN, 0}, 2})).find("colours"),
            std::string::npos);
  for (float checks : {0.0f, -1.0f, INFINITY, NAN})
    EXPECT_NE(refusal(grid::checkerTexture({{1, 1, 1}, {0, 0, 0}, checks})).find("checks"),
              std::string::npos)
        << checks;
}

TEST(TextureBitmapCodec, RefusesMalformedInputWithAReason) {
  const grid::TextureBitmap b{2, 2, true, 1, std::vector<uint8_t>(12, 7), {}};
  std::vector<uint8_t> bytes = grid::encodeTextureBitmap(b);
  for (size_t n : {size_t(0), size_t(3), bytes.size() - 1}) {
    std::vector<uint8_t> cut(bytes.begin(), bytes.begin() + ptrdiff_t(n));
    EXPECT_THROW(grid::decodeTextureBitmap(cut), grid::GridCodecError) << n;
  }
  // Well-formed zstd frames of something that is not a texture.
  const auto frameOf = [](std::vector<uint8_t> raw) { return grid::zstdCompress(raw, "test"); };
  std::vector<uint8_t> header = {'P', 'T', 'E', 'X', 2,    0,    1, 0, 1,
                                 0,   7,   0,   0,   0x80, 0x3f, 1, 2, 3};
  const auto reason = [&](const std::vector<uint8_t>& raw) {
    try {
      grid::decodeTextureBitmap(frameOf(raw));
    } catch (const grid::GridCodecError& e) {
      return std::string(e.what());
    }
    return std::string("decoded");
  };
  EXPECT_NE(reason(header).find("wrap mode 7"), std::string::npos) << reason(header);
  header[5] = 9;
  EXPECT_NE(reason(header).find("kind 9"), std::string::npos) << reason(header);
  header[5] = 1;  // a checker, of too few bytes
  EXPECT_NE(reason(header).find("checker of 18 bytes"), std::string::npos) << reason(header);
  header[4] = 1;
  EXPECT_NE(reason(header).find("version 1, expected 2"), std::string::npos) << reason(header);
  header[0] = 'X';
  EXPECT_NE(reason(header).find("not a texture"), std::string::npos);
  const std::vector<uint8_t> random = {0x28, 0xb5, 0x2f, 0xfd, 0, 0, 0};
  try {
    grid::decodeTextureBitmap(random);
    FAIL() << "a broken frame decoded as a texture";
  } catch (const grid::GridCodecError& e) {
    EXPECT_NE(std::string(e.what()).find("texture"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace paprsek
