#pragma once
// A received frame drawn into the window. Each stream mode has its view:
// the JPEG view now; the grid view (GPU interpolation of the adaptive grid)
// plugs in beside it, and the window picks the view by the frame's mode.

#include <stdexcept>

#include "net/link_events.h"

namespace paprsek::client {

/// A frame the view could not take; what() names what was wrong.
class FrameRejected : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The rectangle of a frame of `frameW x frameH` letterboxed into the
/// framebuffer: x, y, width, height in GL (bottom-up) coordinates.
struct ViewportRect {
  int x = 0, y = 0, width = 0, height = 0;
};
ViewportRect letterbox(int frameW, int frameH, int framebufferW, int framebufferH);

/// Where a frame's time went on the client (milliseconds).
struct FrameCost {
  double decodeMs = 0;
  double uploadMs = 0;
  double drawMs = 0;
};

class FrameView {
 public:
  virtual ~FrameView() = default;
  virtual proto::StreamMode mode() const = 0;
  /// Decodes and stages the frame for drawing. Throws FrameRejected and
  /// keeps showing the previous frame.
  virtual void present(const ReceivedFrame& frame, FrameCost& cost) = 0;
  /// Draws the newest frame into the framebuffer, letterboxed to keep its
  /// aspect ratio; nothing when no frame came yet.
  virtual void draw(int framebufferWidth, int framebufferHeight) = 0;
  virtual bool hasFrame() const = 0;
  /// Where draw() puts the newest frame; empty when no frame came yet.
  virtual ViewportRect shownRect(int framebufferWidth, int framebufferHeight) const = 0;
  /// The grid lines overlay (G); views without a grid ignore it.
  virtual void showGridLines(bool) {}
};

/// Clears the framebuffer around `shown` with the current clear colour: a
/// frame covers its rectangle, and a software rasteriser clears by writing
/// every pixel (a third of a millisecond a frame at 1280x720).
void clearAround(const ViewportRect& shown, int framebufferWidth, int framebufferHeight);

}  // namespace paprsek::client
