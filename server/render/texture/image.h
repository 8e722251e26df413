#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "render/math/vec.h"

namespace paprsek {

/// b / 255.0f for every byte b: looked up, not divided, by the texture
/// samplers (four texels of three channels each per bilinear sample).
inline const std::array<float, 256> kByteToUnit = [] {
  std::array<float, 256> t{};
  for (int b = 0; b < 256; ++b) t[size_t(b)] = float(b) / 255.0f;
  return t;
}();

/// 8-bit RGB image, rows top to bottom, 3 bytes per pixel.
struct Image8 {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> pixels;

  Image8() = default;
  Image8(int w, int h) : width(w), height(h), pixels(size_t(w) * size_t(h) * 3) {}
  void resize(int w, int h) {
    width = w, height = h;
    pixels.resize(size_t(w) * size_t(h) * 3);
  }
  uint8_t* at(int x, int y) { return &pixels[(size_t(y) * size_t(width) + size_t(x)) * 3]; }
  const uint8_t* at(int x, int y) const {
    return &pixels[(size_t(y) * size_t(width) + size_t(x)) * 3];
  }
  Color color(int x, int y) const {
    const uint8_t* p = at(x, y);
    return {kByteToUnit[p[0]], kByteToUnit[p[1]], kByteToUnit[p[2]]};
  }
};

/// Colour in [0, 1] to an 8-bit value, clamped and rounded to nearest.
inline uint8_t toByte(float v) {
  v = v < 0 ? 0 : (v > 1 ? 1 : v);
  return uint8_t(v * 255.0f + 0.5f);
}

inline void storeColor(uint8_t* p, Color c) {
  p[0] = toByte(c.x), p[1] = toByte(c.y), p[2] = toByte(c.z);
}

}  // namespace paprsek
