#include "grid/texture_bitmap.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "grid/grid_codec.h"
#include "grid/zstd_frame.h"

namespace paprsek::grid {
namespace {

constexpr uint8_t kMagic[4] = {'P', 'T', 'E', 'X'};
constexpr uint8_t kVersion = 1;
constexpr size_t kHeaderBytes = 4 + 1 + 2 + 2 + 1 + 4;
constexpr size_t kMaxDecodedBytes =
    kHeaderBytes + size_t(kMaxTextureSide) * size_t(kMaxTextureSide) * 3;

int wrapIndex(int i, int n) {
  const int m = i % n;
  return m < 0 ? m + n : m;
}

// Brings a coordinate into [0, 1] without changing what it samples, so
// texel indices stay small whatever the input.
float reduce(float t, bool repeat) {
  if (!std::isfinite(t)) return 0.0f;
  return repeat ? t - std::floor(t) : std::clamp(t, 0.0f, 1.0f);
}

// Texel (i, j) with j counted from the bottom row, wrapped or clamped.
Rgb texel(const TextureBitmap& b, int i, int j) {
  if (b.repeat) {
    i = wrapIndex(i, b.width), j = wrapIndex(j, b.height);
  } else {
    i = std::clamp(i, 0, b.width - 1), j = std::clamp(j, 0, b.height - 1);
  }
  const uint8_t* p = &b.rgb[(size_t(b.height - 1 - j) * size_t(b.width) + size_t(i)) * 3];
  return {p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f};
}

// a + (b - a) t, channel by channel: the renderer's own lerp, so its image
// textures and these bitmaps give the same bits.
Rgb lerp(Rgb a, Rgb b, float t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}

void putU16(std::vector<uint8_t>& out, int v) {
  out.push_back(uint8_t(v)), out.push_back(uint8_t(v >> 8));
}

void putU32(std::vector<uint8_t>& out, uint32_t v) {
  putU16(out, int(v & 0xffff)), putU16(out, int(v >> 16));
}

int getU16(const std::vector<uint8_t>& in, size_t at) { return in[at] | in[at + 1] << 8; }
uint32_t getU32(const std::vector<uint8_t>& in, size_t at) {
  return uint32_t(getU16(in, at)) | uint32_t(getU16(in, at + 2)) << 16;
}

}  // namespace

Rgb sampleBitmap(const TextureBitmap& b, float u, float v) {
  const float w = float(b.width), h = float(b.height);
  // Texel centres sit at half-integers: offset so they land on integers.
  if (b.period != 1.0f) u /= b.period, v /= b.period;
  const float x = reduce(u, b.repeat) * w - 0.5f, y = reduce(v, b.repeat) * h - 0.5f;
  const float x0 = std::floor(x), y0 = std::floor(y);
  const float fx = x - x0, fy = y - y0;
  const int i = int(x0), j = int(y0);
  const Rgb bottom = lerp(texel(b, i, j), texel(b, i + 1, j), fx);
  const Rgb top = lerp(texel(b, i, j + 1), texel(b, i + 1, j + 1), fx);
  return lerp(bottom, top, fy);
}

void validateBitmap(const TextureBitmap& b) {
  if (b.width <= 0 || b.height <= 0)
    throw std::invalid_argument("texture: empty bitmap (" + std::to_string(b.width) + "x" +
                                std::to_string(b.height) + ")");
  if (b.width > kMaxTextureSide || b.height > kMaxTextureSide)
    throw std::invalid_argument("texture: " + std::to_string(b.width) + "x" +
                                std::to_string(b.height) + " exceeds the limit of " +
                                std::to_string(kMaxTextureSide) + " texels a side");
  if (!(std::isfinite(b.period) && b.period > 0))
    throw std::invalid_argument("texture: period " + std::to_string(b.period) +
                                " is not a positive number");
  if (b.rgb.size() != size_t(b.width) * size_t(b.height) * 3)
    throw std::invalid_argument("texture: " + std::to_string(b.rgb.size()) + " bytes for " +
                                std::to_string(b.width) + "x" + std::to_string(b.height) +
                                " RGB texels");
}

BitmapTextures::BitmapTextures(std::vector<TextureBitmap> bitmaps) : bitmaps_(std::move(bitmaps)) {
  for (const TextureBitmap& b : bitmaps_) validateBitmap(b);
}

Rgb BitmapTextures::sample(int32_t texture, float u, float v) const {
  if (texture < 0 || size_t(texture) >= bitmaps_.size())
    throw std::out_of_range("texture: no texture " + std::to_string(texture) + " (" +
                            std::to_string(bitmaps_.size()) + " known)");
  return sampleBitmap(bitmaps_[size_t(texture)], u, v);
}

std::vector<uint8_t> encodeTextureBitmap(const TextureBitmap& b) {
  validateBitmap(b);
  std::vector<uint8_t> raw(kMagic, kMagic + 4);
  raw.reserve(kHeaderBytes + b.rgb.size());
  raw.push_back(kVersion);
  putU16(raw, b.width);
  putU16(raw, b.height);
  raw.push_back(b.repeat ? 1 : 0);
  putU32(raw, std::bit_cast<uint32_t>(b.period));
  raw.insert(raw.end(), b.rgb.begin(), b.rgb.end());
  return zstdCompress(raw, "texture");
}

TextureBitmap decodeTextureBitmap(std::span<const uint8_t> bytes) {
  const std::vector<uint8_t> raw = zstdDecompress(bytes, kMaxDecodedBytes, "texture");
  if (raw.size() < kHeaderBytes || !std::equal(kMagic, kMagic + 4, raw.begin()))
    throw GridCodecError("texture: not a texture bitmap");
  if (raw[4] != kVersion)
    throw GridCodecError("texture: version " + std::to_string(raw[4]) + ", expected " +
                         std::to_string(kVersion));
  TextureBitmap b;
  b.width = getU16(raw, 5);
  b.height = getU16(raw, 7);
  if (raw[9] > 1) throw GridCodecError("texture: wrap mode " + std::to_string(raw[9]) + " unknown");
  b.repeat = raw[9] == 1;
  b.period = std::bit_cast<float>(getU32(raw, 10));
  b.rgb.assign(raw.begin() + kHeaderBytes, raw.end());
  try {
    validateBitmap(b);
  } catch (const std::invalid_argument& e) {
    throw GridCodecError(e.what());
  }
  return b;
}

}  // namespace paprsek::grid
