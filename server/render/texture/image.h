#pragma once

#include <cstdint>
#include <vector>

#include "render/math/vec.h"

namespace paprsek {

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
    return {p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f};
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
