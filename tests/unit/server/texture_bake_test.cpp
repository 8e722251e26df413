// Textures as the grid's receivers get them: bitmaps, their sampling, their
// wire form, and procedural textures baked into them.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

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

TEST(TextureBake, CheckerBakesOnePeriodThatRepeats) {
  const CheckerTexture checker({1, 1, 1}, {0, 0, 0}, 3);
  const grid::TextureBitmap bitmap = bakeTexture(checker, 256);
  EXPECT_TRUE(bitmap.repeat);
  EXPECT_FLOAT_EQ(bitmap.period, 2.0f / 3);
  // Away from the checks' edges the bitmap gives the formula's colour.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> uv(-20, 20);
  int compared = 0;
  for (int i = 0; i < 5000; ++i) {
    const float u = uv(rng), v = uv(rng);
    const auto nearEdge = [](float t) { return std::fabs(t * 3 - std::round(t * 3)) < 0.02f; };
    if (nearEdge(u) || nearEdge(v)) continue;
    ++compared;
    ASSERT_NEAR(grid::sampleBitmap(bitmap, u, v).r, checker.sample({u, v}).x, 1e-6f)
        << u << "," << v;
  }
  EXPECT_GT(compared, 4000);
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
  grid::TextureBitmap b{3, 2, false, 0.25f, std::vector<uint8_t>(18)};
  for (size_t i = 0; i < b.rgb.size(); ++i) b.rgb[i] = uint8_t(i * 13);
  EXPECT_EQ(grid::decodeTextureBitmap(grid::encodeTextureBitmap(b)), b);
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
  EXPECT_NE(refusal({0, 2, true, 1, {}}).find("empty"), std::string::npos);
  EXPECT_NE(refusal({5000, 1, true, 1, std::vector<uint8_t>(15000)}).find("limit"),
            std::string::npos);
  EXPECT_NE(refusal({2, 2, true, 1, std::vector<uint8_t>(11)}).find("11 bytes"), std::string::npos);
  EXPECT_NE(refusal({1, 1, true, NAN, std::vector<uint8_t>(3)}).find("period"), std::string::npos);
}

TEST(TextureBitmapCodec, RefusesMalformedInputWithAReason) {
  const grid::TextureBitmap b{2, 2, true, 1, std::vector<uint8_t>(12, 7)};
  std::vector<uint8_t> bytes = grid::encodeTextureBitmap(b);
  for (size_t n : {size_t(0), size_t(3), bytes.size() - 1}) {
    std::vector<uint8_t> cut(bytes.begin(), bytes.begin() + ptrdiff_t(n));
    EXPECT_THROW(grid::decodeTextureBitmap(cut), grid::GridCodecError) << n;
  }
  // Well-formed zstd frames of something that is not a texture.
  const auto frameOf = [](std::vector<uint8_t> raw) { return grid::zstdCompress(raw, "test"); };
  std::vector<uint8_t> header = {'P', 'T', 'E', 'X', 1, 1, 0, 1, 0, 7, 0, 0, 0x80, 0x3f, 1, 2, 3};
  const auto reason = [](const std::vector<uint8_t>& input) {
    try {
      grid::decodeTextureBitmap(input);
    } catch (const grid::GridCodecError& e) {
      return std::string(e.what());
    }
    return std::string("decoded");
  };
  EXPECT_NE(reason(frameOf(header)).find("wrap mode 7"), std::string::npos)
      << reason(frameOf(header));
  header[0] = 'X';
  EXPECT_NE(reason(frameOf(header)).find("not a texture"), std::string::npos);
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
