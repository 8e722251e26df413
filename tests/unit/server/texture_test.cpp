#include "render/texture/texture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <vector>

namespace paprsek {
namespace {

// A 2x2 bitmap. Image rows run top to bottom; texture v runs bottom to top.
//   top row:    TL TR
//   bottom row: BL BR
const Color kTL{10 / 255.f, 20 / 255.f, 30 / 255.f};
const Color kTR{200 / 255.f, 0 / 255.f, 100 / 255.f};
const Color kBL{0 / 255.f, 255 / 255.f, 40 / 255.f};
const Color kBR{255 / 255.f, 128 / 255.f, 0 / 255.f};

std::shared_ptr<const Image8> twoByTwo() {
  auto image = std::make_shared<Image8>(2, 2);
  storeColor(image->at(0, 0), kTL);
  storeColor(image->at(1, 0), kTR);
  storeColor(image->at(0, 1), kBL);
  storeColor(image->at(1, 1), kBR);
  return image;
}

ImageTexture texture(WrapMode wrap, ImageTexture::Filter filter = ImageTexture::Filter::Bilinear) {
  return ImageTexture(twoByTwo(), wrap, filter);
}

void expectNear(Color got, Color want) {
  EXPECT_NEAR(got.x, want.x, 1e-6f);
  EXPECT_NEAR(got.y, want.y, 1e-6f);
  EXPECT_NEAR(got.z, want.z, 1e-6f);
}

TEST(ImageTexture, TexelCentresGiveTheTexelExactly) {
  for (WrapMode wrap : {WrapMode::Repeat, WrapMode::Clamp}) {
    ImageTexture t = texture(wrap);
    EXPECT_EQ(t.sample({0.25f, 0.25f}), kBL);
    EXPECT_EQ(t.sample({0.75f, 0.25f}), kBR);
    EXPECT_EQ(t.sample({0.25f, 0.75f}), kTL);
    EXPECT_EQ(t.sample({0.75f, 0.75f}), kTR);
  }
}

TEST(ImageTexture, BilinearMixesTheFourNearestTexels) {
  ImageTexture t = texture(WrapMode::Clamp);
  expectNear(t.sample({0.5f, 0.5f}), (kTL + kTR + kBL + kBR) * 0.25f);
  expectNear(t.sample({0.5f, 0.25f}), (kBL + kBR) * 0.5f);
  expectNear(t.sample({0.25f, 0.5f}), (kBL + kTL) * 0.5f);
  // A quarter of the way from BL to BR, three quarters from the bottom row to the top.
  Color bottom = kBL * 0.75f + kBR * 0.25f, top = kTL * 0.75f + kTR * 0.25f;
  expectNear(t.sample({0.375f, 0.625f}), bottom * 0.25f + top * 0.75f);
}

TEST(ImageTexture, RepeatWrapsAroundTheEdges) {
  ImageTexture t = texture(WrapMode::Repeat);
  expectNear(t.sample({0.0f, 0.25f}), (kBL + kBR) * 0.5f);  // halfway between BR and BL
  expectNear(t.sample({1.0f, 0.25f}), (kBL + kBR) * 0.5f);
  expectNear(t.sample({0.25f, 0.0f}), (kBL + kTL) * 0.5f);
  expectNear(t.sample({0.0f, 0.0f}), (kTL + kTR + kBL + kBR) * 0.25f);
  EXPECT_EQ(t.sample({-0.75f, 0.25f}), kBL);
  EXPECT_EQ(t.sample({1.25f, -1.25f}), kTL);
  EXPECT_EQ(t.sample({-3.25f, 5.75f}), kTR);
  expectNear(t.sample({-0.5f, -0.5f}), (kTL + kTR + kBL + kBR) * 0.25f);
}

TEST(ImageTexture, ClampHoldsTheEdgeTexels) {
  ImageTexture t = texture(WrapMode::Clamp);
  EXPECT_EQ(t.sample({0.0f, 0.25f}), kBL);
  EXPECT_EQ(t.sample({1.0f, 0.75f}), kTR);
  EXPECT_EQ(t.sample({0.0f, 0.0f}), kBL);
  EXPECT_EQ(t.sample({-3.0f, 0.25f}), kBL);
  EXPECT_EQ(t.sample({5.0f, 0.75f}), kTR);
  EXPECT_EQ(t.sample({-1.0f, -1.0f}), kBL);
  EXPECT_EQ(t.sample({2.0f, 2.0f}), kTR);
  expectNear(t.sample({0.5f, -7.0f}), (kBL + kBR) * 0.5f);
}

TEST(ImageTexture, NearestPicksTheTexelContainingThePoint) {
  ImageTexture repeat = texture(WrapMode::Repeat, ImageTexture::Filter::Nearest);
  EXPECT_EQ(repeat.sample({0.1f, 0.1f}), kBL);
  EXPECT_EQ(repeat.sample({0.9f, 0.1f}), kBR);
  EXPECT_EQ(repeat.sample({0.49f, 0.51f}), kTL);
  EXPECT_EQ(repeat.sample({0.51f, 0.99f}), kTR);
  EXPECT_EQ(repeat.sample({1.1f, -0.1f}), kTL);
  EXPECT_EQ(repeat.sample({1.0f, 1.0f}), kBL);
  ImageTexture clamp = texture(WrapMode::Clamp, ImageTexture::Filter::Nearest);
  EXPECT_EQ(clamp.sample({1.0f, 1.0f}), kTR);
  EXPECT_EQ(clamp.sample({-0.2f, 1.3f}), kTL);
}

TEST(ImageTexture, NonFiniteCoordinatesStayFinite) {
  for (WrapMode wrap : {WrapMode::Repeat, WrapMode::Clamp}) {
    ImageTexture t = texture(wrap);
    EXPECT_TRUE(isFinite(t.sample({NAN, 0.5f})));
    EXPECT_TRUE(isFinite(t.sample({INFINITY, -INFINITY})));
    EXPECT_TRUE(isFinite(t.sample({1e30f, -1e30f})));
  }
}

TEST(ImageTexture, RejectsEmptyImages) {
  EXPECT_THROW(ImageTexture(nullptr, WrapMode::Repeat), std::invalid_argument);
  EXPECT_THROW(ImageTexture(std::make_shared<Image8>(), WrapMode::Clamp), std::invalid_argument);
}

TEST(CheckerTexture, SwitchesColourAtEachBoundary) {
  const Color a{1, 0, 0}, b{0, 0, 1};
  CheckerTexture t(a, b, 4);  // squares 0.25 wide
  EXPECT_EQ(t.sample({0.2499f, 0.1f}), a);
  EXPECT_EQ(t.sample({0.2501f, 0.1f}), b);
  EXPECT_EQ(t.sample({0.2501f, 0.2501f}), a);
  EXPECT_EQ(t.sample({0.0001f, 0.0001f}), a);
  EXPECT_EQ(t.sample({-0.0001f, 0.0001f}), b);
  EXPECT_EQ(t.sample({-0.0001f, -0.0001f}), a);
  EXPECT_EQ(t.sample({-0.2501f, 0.1f}), a);
}

TEST(CheckerTexture, ParityHoldsFarFromTheOrigin) {
  const Color a{1, 0, 0}, b{0, 0, 1};
  CheckerTexture t(a, b, 1);
  EXPECT_EQ(t.sample({-3.5f, 0.5f}), a);   // floors -4 and 0
  EXPECT_EQ(t.sample({-3.5f, -0.5f}), b);  // -4 and -1
  EXPECT_EQ(t.sample({3e7f, 1.5f}), b);    // an even float beyond 2^24, and 1
  EXPECT_EQ(t.sample({-3e7f, 1.5f}), b);
  // Parities, not a sum of floors, so the odd 1 counts however large the other.
  EXPECT_EQ(t.sample({1e18f, 1.5f}), b);
  EXPECT_EQ(t.sample({1e30f, 1.5f}), b);
  EXPECT_EQ(t.sample({-1e30f, -1e30f}), a);
  EXPECT_EQ(t.sample({INFINITY, 1.5f}), a);  // a non-finite coordinate: an even check
  EXPECT_EQ(t.sample({0.5f, NAN}), a);
}

TEST(Texture, SampleManyEqualsSampleOnEveryTexture) {
  const std::shared_ptr<const Texture> textures[] = {
      std::make_shared<ImageTexture>(texture(WrapMode::Repeat)),
      std::make_shared<CheckerTexture>(Color{1, 0, 0}, Color{0, 0, 1}, 3),
      std::make_shared<MarbleTexture>(Color{0.9f, 0.9f, 0.85f}, Color{0.2f, 0.25f, 0.3f}, 4, 2, 5,
                                      11),
      std::make_shared<WoodTexture>(Color{0.8f, 0.55f, 0.3f}, Color{0.45f, 0.25f, 0.1f}, 12, 1.5f,
                                    3)};
  Vec2 uv[40];
  for (int i = 0; i < 40; ++i) uv[i] = {0.37f * float(i) - 7.1f, 1.3f - 0.11f * float(i * i)};
  for (const auto& t : textures) {
    Color many[40];
    t->sampleMany(uv, 40, many);
    for (int i = 0; i < 40; ++i) EXPECT_EQ(many[i], t->sample(uv[i])) << i;
  }
}

// The SIMD lanes of a bitmap's sampleMany against sample(): every wrap, a
// bitmap neither square nor a power of two, points far outside the unit
// square, on texel centres and edges, non-finite, and batches that leave
// lanes over.
TEST(ImageTexture, SampleManyEqualsSampleExactly) {
  auto image = std::make_shared<Image8>(37, 23);
  std::mt19937 rng(3);
  for (uint8_t& b : image->pixels) b = uint8_t(rng());
  std::uniform_real_distribution<float> wide(-5, 5), unit(0, 1);
  std::vector<Vec2> uv;
  for (int i = 0; i < 997; ++i) uv.push_back({wide(rng), wide(rng)});
  for (int i = 0; i <= 37; ++i) uv.push_back({(float(i) + 0.5f) / 37, float(i % 24) / 23});
  const float inf = std::numeric_limits<float>::infinity();
  for (float odd : {0.0f, 1.0f, -0.0f, inf, -inf, std::nanf(""), 1e30f, -1e-30f})
    uv.push_back({odd, unit(rng)}), uv.push_back({unit(rng), odd});
  for (WrapMode wrap : {WrapMode::Repeat, WrapMode::Clamp}) {
    const ImageTexture t(image, wrap);
    for (int n : {int(uv.size()), 7, 9}) {
      std::vector<Color> many(static_cast<size_t>(n));
      t.sampleMany(uv.data(), n, many.data());
      for (int i = 0; i < n; ++i) ASSERT_EQ(many[size_t(i)], t.sample(uv[size_t(i)])) << i;
    }
  }
}

TEST(GradientNoise, FixedValuesAtFixedPoints) {
  // Computed once; the fixed-point noise gives these bits on every platform.
  EXPECT_EQ(gradientNoise({0.5f, 0.5f}, 0), -0.135301501f);
  EXPECT_EQ(gradientNoise({0.5f, 0.5f}, 7), 0.230970114f);
  EXPECT_EQ(gradientNoise({1.25f, -3.75f}, 0), 0.262648106f);
  EXPECT_EQ(gradientNoise({10.1f, 7.3f}, 0), 0.322802693f);
  EXPECT_EQ(gradientNoise({-2.6f, 0.4f}, 0), -0.392307341f);
  EXPECT_EQ(turbulence({1.25f, -3.75f}, 3, 0), 0.312717199f);
  EXPECT_EQ(turbulence({-2.6f, 0.4f}, 3, 7), 0.387090802f);
}

TEST(GradientNoise, ZeroOnTheLatticeAndWithinRange) {
  EXPECT_EQ(gradientNoise({3, -5}, 1), 0.0f);
  float lo = 1, hi = -1;
  double sum = 0;
  for (int i = 0; i < 300; ++i)
    for (int j = 0; j < 300; ++j) {
      float n = gradientNoise({i * 0.037f - 5, j * 0.041f - 6}, 42);
      lo = std::min(lo, n), hi = std::max(hi, n), sum += n;
    }
  EXPECT_GE(lo, -1.0f);
  EXPECT_LE(hi, 1.0f);
  EXPECT_LT(lo, -0.5f);  // and it uses most of the range
  EXPECT_GT(hi, 0.5f);
  EXPECT_NEAR(sum / (300 * 300), 0.0, 0.05);
}

TEST(GradientNoise, ContinuousAndSeeded) {
  int differs = 0;
  for (int i = 0; i < 1000; ++i) {
    Vec2 p{i * 0.173f - 80, i * 0.311f - 150};
    EXPECT_NEAR(gradientNoise(p, 9), gradientNoise(p + Vec2{1e-3f, -1e-3f}, 9), 0.01f);
    differs += gradientNoise(p, 9) != gradientNoise(p, 10);
  }
  EXPECT_GT(differs, 900);
  EXPECT_EQ(gradientNoise({NAN, 1}, 0), 0.0f);
}

TEST(Turbulence, SumsAbsoluteOctaves) {
  Vec2 p{0.3f, 0.7f};
  EXPECT_EQ(turbulence(p, 1, 5), std::fabs(gradientNoise(p, 5)));
  EXPECT_FLOAT_EQ(turbulence(p, 2, 5),
                  std::fabs(gradientNoise(p, 5)) + std::fabs(gradientNoise(p * 2, 5)) / 2);
  EXPECT_EQ(turbulence(p, 0, 5), 0.0f);
  for (int i = 0; i < 100; ++i) {
    float t = turbulence({i * 0.37f, i * 0.11f}, 6, 5);
    EXPECT_GE(t, 0.0f);
    EXPECT_LT(t, 2.0f);
  }
}

// Every sample lies between colours a and b, and both are nearly reached.
void expectSpansColours(const Texture& t, Color a, Color b) {
  float lo = 1, hi = 0;
  for (int i = 0; i < 200; ++i)
    for (int j = 0; j < 200; ++j) {
      Color c = t.sample({i / 200.0f, j / 200.0f});
      for (int k = 0; k < 3; ++k) {
        ASSERT_GE(c[k], std::min(a[k], b[k]) - 1e-6f);
        ASSERT_LE(c[k], std::max(a[k], b[k]) + 1e-6f);
      }
      float along = (c.x - a.x) / (b.x - a.x);  // a and b differ in red
      lo = std::min(lo, along), hi = std::max(hi, along);
    }
  EXPECT_LT(lo, 0.05f);
  EXPECT_GT(hi, 0.95f);
}

TEST(MarbleTexture, StaysWithinItsColours) {
  const Color a{0.9f, 0.9f, 0.85f}, b{0.2f, 0.25f, 0.3f};
  expectSpansColours(MarbleTexture(a, b, 4, 2, 5, 11), a, b);
}

TEST(WoodTexture, StaysWithinItsColours) {
  const Color a{0.8f, 0.55f, 0.3f}, b{0.45f, 0.25f, 0.1f};
  expectSpansColours(WoodTexture(a, b, 12, 1.5f, 3), a, b);
}

}  // namespace
}  // namespace paprsek
