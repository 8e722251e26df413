#include "render/texture/texture.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "render/simd/lanes.h"

namespace paprsek {
namespace {

int wrapIndex(int i, int n) {
  // The samplers' indices lie within one period of [0, n) (their
  // coordinates are reduced first): no division for those.
  if (i >= 0 && i < n) return i;
  if (i >= -n && i < 2 * n) return i < 0 ? i + n : i - n;
  const int m = i % n;
  return m < 0 ? m + n : m;
}

// Brings a coordinate into [0, 1] without changing what it samples, so the
// texel indices below stay small whatever the input (NaN samples the origin).
float reduce(float t, WrapMode wrap) {
  if (!std::isfinite(t)) return 0.0f;
  return wrap == WrapMode::Repeat ? t - std::floor(t) : std::clamp(t, 0.0f, 1.0f);
}

}  // namespace

ImageTexture::ImageTexture(std::shared_ptr<const Image8> image, WrapMode wrap, Filter filter)
    : image_(std::move(image)), wrap_(wrap), filter_(filter) {
  if (!image_ || image_->width <= 0 || image_->height <= 0 ||
      image_->pixels.size() != size_t(image_->width) * size_t(image_->height) * 3)
    throw std::invalid_argument("image texture: empty or inconsistent image");
  const int w = image_->width, h = image_->height;
  words_.resize(size_t(w) * size_t(h));
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const uint8_t* p = image_->at(i, h - 1 - j);
      words_[size_t(j) * size_t(w) + size_t(i)] = p[0] | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16;
    }
}

Color ImageTexture::texel(int i, int j) const {
  const int w = image_->width, h = image_->height;
  if (wrap_ == WrapMode::Repeat) {
    i = wrapIndex(i, w), j = wrapIndex(j, h);
  } else {
    i = std::clamp(i, 0, w - 1), j = std::clamp(j, 0, h - 1);
  }
  return image_->color(i, h - 1 - j);  // j counts from the bottom, image rows from the top
}

Color ImageTexture::sample(Vec2 uv) const {
  const float w = float(image_->width), h = float(image_->height);
  const float u = reduce(uv.x, wrap_), v = reduce(uv.y, wrap_);
  if (filter_ == Filter::Nearest) return texel(int(std::floor(u * w)), int(std::floor(v * h)));
  // Texel centres sit at half-integers: offset so they land on integers.
  const float x = u * w - 0.5f, y = v * h - 0.5f;
  const float x0 = std::floor(x), y0 = std::floor(y);
  const float fx = x - x0, fy = y - y0;
  const int i = int(x0), j = int(y0);
  Color bottom = lerp(texel(i, j), texel(i + 1, j), fx);
  Color top = lerp(texel(i, j + 1), texel(i + 1, j + 1), fx);
  return lerp(bottom, top, fy);
}

namespace {

/// reduce(), lane by lane.
template <int N>
vfloat<N> reduceLanes(vfloat<N> t, WrapMode wrap) {
  where(!stdx::isfinite(t), t) = 0.0f;
  return wrap == WrapMode::Repeat ? t - stdx::floor(t)
                                  : vclamp(t, vfloat<N>(0.0f), vfloat<N>(1.0f));
}

/// Texel index i (and i + 1) for coordinates reduced to [0, 1]: they lie
/// in [-1, n], where texel() wraps or clamps them.
template <int N>
vint<N> wrapLanes(vint<N> i, int n, WrapMode wrap) {
  if (wrap == WrapMode::Clamp) return stdx::clamp(i, vint<N>(0), vint<N>(n - 1));
  where(i < 0, i) += n;
  where(i >= n, i) -= n;
  return i;
}

/// One channel (at `shift`) of the words, as kByteToUnit gives it.
template <int N>
vfloat<N> channel(const vint<N>& words, int shift) {
  return stdx::static_simd_cast<vfloat<N>>((words >> shift) & 0xff) / 255.0f;
}

}  // namespace

template <int N>
void ImageTexture::sampleLanes(const Vec2* uv, Color* out) const {
  using Lanes = vfloat<N>;
  using IntLanes = vint<N>;
  const int w = image_->width, h = image_->height;
  float us[N], vs[N];
  for (int k = 0; k < N; ++k) us[k] = uv[k].x, vs[k] = uv[k].y;
  const Lanes x = reduceLanes<N>(Lanes(us, stdx::element_aligned), wrap_) * float(w) - 0.5f;
  const Lanes y = reduceLanes<N>(Lanes(vs, stdx::element_aligned), wrap_) * float(h) - 0.5f;
  const Lanes x0 = stdx::floor(x), y0 = stdx::floor(y);
  const Lanes fx = x - x0, fy = y - y0;
  const IntLanes i = stdx::static_simd_cast<IntLanes>(x0), j = stdx::static_simd_cast<IntLanes>(y0);
  const IntLanes i0 = wrapLanes<N>(i, w, wrap_), i1 = wrapLanes<N>(IntLanes(i + 1), w, wrap_);
  const IntLanes r0 = wrapLanes<N>(j, h, wrap_) * w,
                 r1 = wrapLanes<N>(IntLanes(j + 1), h, wrap_) * w;
  // The four texels' words, gathered lane by lane.
  const uint32_t* texels = words_.data();
  const IntLanes ids[4] = {r0 + i0, r0 + i1, r1 + i0, r1 + i1};
  IntLanes words[4];
  for (int t = 0; t < 4; ++t)
    words[t] = IntLanes([&](auto k) { return int32_t(texels[ids[t][k]]); });
  Lanes result[3];
  for (int c = 0; c < 3; ++c) {
    const int shift = 8 * c;
    const Lanes t00 = channel<N>(words[0], shift), t10 = channel<N>(words[1], shift);
    const Lanes t01 = channel<N>(words[2], shift), t11 = channel<N>(words[3], shift);
    // lerp(lerp(t00, t10, fx), lerp(t01, t11, fx), fy), as sample() rounds it.
    const Lanes bottom = t00 + (t10 - t00) * fx, top = t01 + (t11 - t01) * fx;
    result[c] = bottom + (top - bottom) * fy;
  }
  for (int k = 0; k < N; ++k) out[k] = {result[0][k], result[1][k], result[2][k]};
}

void ImageTexture::sampleMany(const Vec2* uv, int n, Color* out) const {
  int k = 0;
  if (filter_ == Filter::Bilinear) {
    // The packets' widths, and the renderer's fill's eight pixels.
    for (; k + kNativeLanes <= n; k += kNativeLanes) sampleLanes<kNativeLanes>(uv + k, out + k);
    if constexpr (kNativeLanes > 8)
      for (; k + 8 <= n; k += 8) sampleLanes<8>(uv + k, out + k);
  }
  for (; k < n; ++k) out[k] = sample(uv[k]);
}

}  // namespace paprsek
