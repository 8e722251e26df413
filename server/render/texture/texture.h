#pragma once
// Textures (thesis 2.5): bitmaps with bilinear filtering and procedural
// textures defined on texture coordinates, so they stay exact under any
// magnification and can be baked into bitmaps for a GPU.
//
// Texture space: u to the right, v up; (0, 0) is the bottom-left corner of
// a bitmap, (1, 1) its top-right. Texel centres sit at ((i + 0.5) / w,
// (j + 0.5) / h) counting j from the bottom row.

#include <cstdint>
#include <memory>

#include "render/texture/image.h"

namespace paprsek {

class Texture {
 public:
  virtual ~Texture() = default;
  virtual Color sample(Vec2 uv) const = 0;
  /// sample() at each of `n` points: one virtual call for them all.
  virtual void sampleMany(const Vec2* uv, int n, Color* out) const {
    for (int i = 0; i < n; ++i) out[i] = sample(uv[i]);
  }
};

/// Texture::sampleMany of a final texture: its own sample() at each point,
/// inlined in the file that defines it.
template <class T>
void sampleEach(const T& texture, const Vec2* uv, int n, Color* out) {
  for (int i = 0; i < n; ++i) out[i] = texture.T::sample(uv[i]);
}

enum class WrapMode { Repeat, Clamp };

/// A bitmap sampled with bilinear filtering (or nearest, for comparison).
class ImageTexture final : public Texture {
 public:
  enum class Filter { Bilinear, Nearest };
  ImageTexture(std::shared_ptr<const Image8> image, WrapMode wrap,
               Filter filter = Filter::Bilinear);
  Color sample(Vec2 uv) const override;
  void sampleMany(const Vec2* uv, int n, Color* out) const override;
  const Image8& image() const { return *image_; }
  WrapMode wrap() const { return wrap_; }

 private:
  Color texel(int i, int j) const;  // j counted from the bottom row, wrapped or clamped
  /// sample() at N points at once, bilinear filter only.
  template <int N>
  void sampleLanes(const Vec2* uv, Color* out) const;
  std::shared_ptr<const Image8> image_;
  WrapMode wrap_;
  Filter filter_;
  // The texels as 32-bit words (r | g << 8 | b << 16), rows bottom first,
  // for SIMD gathers.
  std::vector<uint32_t> words_;
};

/// Squares of two colours, `checks` squares per unit of u and of v
/// (grid/checker.h: a's where floor(u checks) + floor(v checks) is even).
class CheckerTexture final : public Texture {
 public:
  CheckerTexture(Color a, Color b, float checks);
  Color sample(Vec2 uv) const override;
  void sampleMany(const Vec2* uv, int n, Color* out) const override;
  Color even() const { return a_; }
  Color odd() const { return b_; }
  float checks() const { return checks_; }

 private:
  Color a_, b_;
  float checks_;
};

/// Marble: veins of colour b in colour a, from sine of u plus turbulence of
/// seeded gradient noise (frequency = noise features per unit uv).
class MarbleTexture final : public Texture {
 public:
  MarbleTexture(Color a, Color b, float frequency, float turbulence, int octaves, uint32_t seed);
  Color sample(Vec2 uv) const override;
  void sampleMany(const Vec2* uv, int n, Color* out) const override;

 private:
  Color a_, b_;
  float frequency_, turbulence_;
  int octaves_;
  uint32_t seed_;
};

/// Wood: rings of two colours around the texture origin, disturbed by noise.
class WoodTexture final : public Texture {
 public:
  WoodTexture(Color a, Color b, float rings, float turbulence, uint32_t seed);
  Color sample(Vec2 uv) const override;
  void sampleMany(const Vec2* uv, int n, Color* out) const override;

 private:
  Color a_, b_;
  float rings_, turbulence_;
  uint32_t seed_;
};

/// Seeded 2-D gradient noise in about [-1, 1], and its fractal sum of |noise|.
float gradientNoise(Vec2 p, uint32_t seed);
float turbulence(Vec2 p, int octaves, uint32_t seed);

}  // namespace paprsek
