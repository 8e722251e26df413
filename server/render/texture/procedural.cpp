// Procedural textures, all functions of (u, v) alone, so they can be baked.
//
// The noise is computed in fixed point from integer lattice hashes, so every
// platform and compiler gives the same bits (no libm, no FMA contraction).

#include "render/texture/texture.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "grid/checker.h"

namespace paprsek {
namespace {

constexpr int kFracBits = 24;  // fixed-point fraction of positions and results
constexpr int64_t kOne = int64_t(1) << kFracBits;

// Unit gradients at multiples of 22.5 degrees, components scaled by 2^16.
constexpr int32_t kGradients[16][2] = {
    {65536, 0},  {60547, 25080},   {46341, 46341},   {25080, 60547},
    {0, 65536},  {-25080, 60547},  {-46341, 46341},  {-60547, 25080},
    {-65536, 0}, {-60547, -25080}, {-46341, -46341}, {-25080, -60547},
    {0, -65536}, {25080, -60547},  {46341, -46341},  {60547, -25080},
};

// Chris Wellons' lowbias32 integer mixer.
constexpr uint32_t mix(uint32_t h) {
  h ^= h >> 16;
  h *= 0x7feb352dU;
  h ^= h >> 15;
  h *= 0x846ca68bU;
  h ^= h >> 16;
  return h;
}

// Gradient at lattice point (x, y) dotted with the offset (dx, dy), in Q24.
int64_t cornerDot(uint32_t x, uint32_t y, uint32_t seed, int64_t dx, int64_t dy) {
  const int32_t* g = kGradients[mix(mix(mix(seed + 0x9e3779b9U) ^ x) ^ y) >> 28];
  return (g[0] * dx + g[1] * dy) >> 16;
}

// Perlin's quintic fade 6t^5 - 15t^4 + 10t^3, in Q24.
int64_t fade(int64_t t) {
  int64_t t3 = (((t * t) >> kFracBits) * t) >> kFracBits;
  int64_t inner = ((t * (6 * t - 15 * kOne)) >> kFracBits) + 10 * kOne;
  return (t3 * inner) >> kFracBits;
}

int64_t lerpFixed(int64_t a, int64_t b, int64_t t) { return a + (((b - a) * t) >> kFracBits); }

// Splits a coordinate into its lattice cell and its Q24 fraction in the cell.
void split(float p, uint32_t* cell, int64_t* frac) {
  float f = std::floor(p);
  *cell = uint32_t(int64_t(f));            // wraps modulo 2^32, which the hash tolerates
  *frac = int64_t((p - f) * float(kOne));  // one IEEE rounding at most, then exact
}

}  // namespace

float gradientNoise(Vec2 p, uint32_t seed) {
  constexpr float kLimit = 1 << 30;  // beyond this floats have no fraction left
  if (!(std::fabs(p.x) < kLimit && std::fabs(p.y) < kLimit)) return 0.0f;
  uint32_t x, y;
  int64_t fx, fy;
  split(p.x, &x, &fx);
  split(p.y, &y, &fy);
  int64_t n00 = cornerDot(x, y, seed, fx, fy);
  int64_t n10 = cornerDot(x + 1, y, seed, fx - kOne, fy);
  int64_t n01 = cornerDot(x, y + 1, seed, fx, fy - kOne);
  int64_t n11 = cornerDot(x + 1, y + 1, seed, fx - kOne, fy - kOne);
  int64_t sx = fade(fx), sy = fade(fy);
  int64_t n = lerpFixed(lerpFixed(n00, n10, sx), lerpFixed(n01, n11, sx), sy);
  // 2-D noise with unit gradients peaks at sqrt(1/2): scale that to 1.
  constexpr float kScale = std::numbers::sqrt2_v<float> / float(kOne);
  return std::clamp(float(n) * kScale, -1.0f, 1.0f);
}

float turbulence(Vec2 p, int octaves, uint32_t seed) {
  float sum = 0.0f, scale = 1.0f;
  for (int i = 0; i < std::min(octaves, 30); ++i, scale *= 2.0f)
    sum += std::fabs(gradientNoise(p * scale, seed)) / scale;
  return sum;
}

CheckerTexture::CheckerTexture(Color a, Color b, float checks) : a_(a), b_(b), checks_(checks) {}

Color CheckerTexture::sample(Vec2 uv) const {
  return grid::checkerEven(uv.x, uv.y, checks_) ? a_ : b_;
}

void CheckerTexture::sampleMany(const Vec2* uv, int n, Color* out) const {
  sampleEach(*this, uv, n, out);
}

MarbleTexture::MarbleTexture(Color a, Color b, float frequency, float turbulence, int octaves,
                             uint32_t seed)
    : a_(a),
      b_(b),
      frequency_(frequency),
      turbulence_(turbulence),
      octaves_(octaves),
      seed_(seed) {}

Color MarbleTexture::sample(Vec2 uv) const {
  Vec2 p = uv * frequency_;
  float phase = p.x + turbulence_ * turbulence(p, octaves_, seed_);
  float s = std::sin(std::numbers::pi_v<float> * phase);
  if (!std::isfinite(s)) return a_;
  // Veins where the sine crosses zero; the power keeps them thin.
  float t = 1.0f - std::fabs(s);
  t *= t;
  return lerp(a_, b_, t * t);
}

void MarbleTexture::sampleMany(const Vec2* uv, int n, Color* out) const {
  sampleEach(*this, uv, n, out);
}

WoodTexture::WoodTexture(Color a, Color b, float rings, float turbulence, uint32_t seed)
    : a_(a), b_(b), rings_(rings), turbulence_(turbulence), seed_(seed) {}

Color WoodTexture::sample(Vec2 uv) const {
  Vec2 p = uv * rings_;
  // Noise features span about four rings, so the rings wobble rather than fray.
  float d = std::sqrt(p.x * p.x + p.y * p.y) + turbulence_ * gradientNoise(p * 0.25f, seed_);
  if (!std::isfinite(d)) return a_;
  float ring = d - std::floor(d);
  float t = 0.5f - 0.5f * std::cos(2.0f * std::numbers::pi_v<float> * ring);
  return lerp(a_, b_, t * t);
}

void WoodTexture::sampleMany(const Vec2* uv, int n, Color* out) const {
  sampleEach(*this, uv, n, out);
}

}  // namespace paprsek
