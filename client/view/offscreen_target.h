#pragma once
// A framebuffer with one colour texture: where the grid view reconstructs
// the traced image before showing it over the window. The image is stored
// top row first and as BGRA, the layout of a window's back buffer, so that
// a one-to-one blit (flipped in GL's coordinates) can be a plain copy: a
// software rasteriser then copies memory instead of shading every pixel.

#include <epoxy/gl.h>

#include <cstdint>

namespace paprsek::client {

class OffscreenTarget {
 public:
  OffscreenTarget();
  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  /// Makes it `width x height` (keeping the storage when the size is the
  /// same) and binds it for drawing with a matching viewport.
  void bindForDrawing(int width, int height);
  /// Replaces rows [first, first + count) of the picture (counted from its
  /// top) with packed 0xAARRGGBB pixels, `width()` a row.
  void writeRows(int first, int count, const uint32_t* pixels);
  GLuint framebuffer() const { return framebuffer_; }
  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return width_ == 0; }

 private:
  GLuint framebuffer_ = 0, texture_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace paprsek::client
