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
constexpr uint8_t kVersion = 2;
enum Kind : uint8_t { kBitmap = 0, kChecker = 1 };
constexpr size_t kPrefixBytes = 4 + 1 + 1;  // magic, version, kind
constexpr size_t kBitmapHeaderBytes = kPrefixBytes + 2 + 2 + 1 + 4;
constexpr size_t kCheckerBytes = kPrefixBytes + 7 * 4;  // two colours, checks
constexpr size_t kMaxDecodedBytes =
    kBitmapHeaderBytes + size_t(kMaxTextureSide) * size_t(kMaxTextureSide) * 3;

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

void putF32(std::vector<uint8_t>& out, float v) { putU32(out, std::bit_cast<uint32_t>(v)); }

int getU16(const std::vector<uint8_t>& in, size_t at) { return in[at] | in[at + 1] << 8; }
uint32_t getU32(const std::vector<uint8_t>& in, size_t at) {
  return uint32_t(getU16(in, at)) | uint32_t(getU16(in, at + 2)) << 16;
}
float getF32(const std::vector<uint8_t>& in, size_t at) {
  return std::bit_cast<float>(getU32(in, at));
}

bool isUnit(float c) { return c >= 0.0f && c <= 1.0f; }  // false for NaN
bool isUnit(Rgb c) { return isUnit(c.r) && isUnit(c.g) && isUnit(c.b); }

void validateChecker(const TextureBitmap& t) {
  if (t.width != 0 || t.height != 0 || !t.rgb.empty())
    throw std::invalid_argument("texture: a checker with texels");
  if (!isUnit(t.checker->even) || !isUnit(t.checker->odd))
    throw std::invalid_argument("texture: checker colours outside [0, 1]");
  const float k = t.checker->checks;
  if (!(std::isfinite(k) && k > 0))
    throw std::invalid_argument("texture: checker of " + std::to_string(k) +
                                " checks a unit, not a positive number");
}

void putBitmap(std::vector<uint8_t>& raw, const TextureBitmap& b) {
  raw.push_back(kBitmap);
  putU16(raw, b.width);
  putU16(raw, b.height);
  raw.push_back(b.repeat ? 1 : 0);
  putF32(raw, b.period);
  raw.insert(raw.end(), b.rgb.begin(), b.rgb.end());
}

void putChecker(std::vector<uint8_t>& raw, const CheckerPattern& c) {
  raw.push_back(kChecker);
  for (const Rgb& rgb : {c.even, c.odd}) putF32(raw, rgb.r), putF32(raw, rgb.g), putF32(raw, rgb.b);
  putF32(raw, c.checks);
}

TextureBitmap getBitmap(const std::vector<uint8_t>& raw) {
  if (raw.size() < kBitmapHeaderBytes) throw GridCodecError("texture: bitmap header cut short");
  TextureBitmap b;
  b.width = getU16(raw, kPrefixBytes);
  b.height = getU16(raw, kPrefixBytes + 2);
  const uint8_t wrap = raw[kPrefixBytes + 4];
  if (wrap > 1) throw GridCodecError("texture: wrap mode " + std::to_string(wrap) + " unknown");
  b.repeat = wrap == 1;
  b.period = getF32(raw, kPrefixBytes + 5);
  b.rgb.assign(raw.begin() + kBitmapHeaderBytes, raw.end());
  return b;
}

TextureBitmap getChecker(const std::vector<uint8_t>& raw) {
  if (raw.size() != kCheckerBytes)
    throw GridCodecError("texture: a checker of " + std::to_string(raw.size()) + " bytes, not " +
                         std::to_string(kCheckerBytes));
  const auto rgbAt = [&](size_t at) {
    return Rgb{getF32(raw, at), getF32(raw, at + 4), getF32(raw, at + 8)};
  };
  return checkerTexture(
      {rgbAt(kPrefixBytes), rgbAt(kPrefixBytes + 12), getF32(raw, kPrefixBytes + 24)});
}

}  // namespace

Rgb sampleBitmap(const TextureBitmap& b, float u, float v) {
  if (b.checker) return sampleChecker(*b.checker, u, v);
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
  if (b.checker) return validateChecker(b);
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
  raw.reserve(kBitmapHeaderBytes + b.rgb.size());
  raw.push_back(kVersion);
  if (b.checker)
    putChecker(raw, *b.checker);
  else
    putBitmap(raw, b);
  return zstdCompress(raw, "texture");
}

TextureBitmap decodeTextureBitmap(std::span<const uint8_t> bytes) {
  const std::vector<uint8_t> raw = zstdDecompress(bytes, kMaxDecodedBytes, "texture");
  if (raw.size() < kPrefixBytes || !std::equal(kMagic, kMagic + 4, raw.begin()))
    throw GridCodecError("texture: not a texture bitmap");
  if (raw[4] != kVersion)
    throw GridCodecError("texture: version " + std::to_string(raw[4]) + ", expected " +
                         std::to_string(kVersion));
  if (raw[5] != kBitmap && raw[5] != kChecker)
    throw GridCodecError("texture: kind " + std::to_string(raw[5]) + " unknown");
  TextureBitmap b = raw[5] == kChecker ? getChecker(raw) : getBitmap(raw);
  try {
    validateBitmap(b);
  } catch (const std::invalid_argument& e) {
    throw GridCodecError(e.what());
  }
  return b;
}

}  // namespace paprsek::grid
