#pragma once
// A framebuffer with one RGBA8 colour texture: where the grid view
// reconstructs the traced image before showing it over the window.

#include <epoxy/gl.h>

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
  GLuint framebuffer() const { return framebuffer_; }
  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return width_ == 0; }

 private:
  GLuint framebuffer_ = 0, texture_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace paprsek::client
