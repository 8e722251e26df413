#include "render/texture/texture.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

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

void ImageTexture::sampleMany(const Vec2* uv, int n, Color* out) const {
  sampleEach(*this, uv, n, out);
}

}  // namespace paprsek
