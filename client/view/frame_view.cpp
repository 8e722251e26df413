#include "view/frame_view.h"

#include <epoxy/gl.h>

#include <cstdint>

namespace paprsek::client {

ViewportRect letterbox(int frameW, int frameH, int fbW, int fbH) {
  if (frameW <= 0 || frameH <= 0 || fbW <= 0 || fbH <= 0) return {};
  // Integer maths: the frame fills the width or the height exactly.
  int64_t byWidth = int64_t(fbW) * frameH, byHeight = int64_t(fbH) * frameW;
  ViewportRect r;
  if (byWidth <= byHeight) {
    r.width = fbW;
    r.height = int(byWidth / frameW);
  } else {
    r.height = fbH;
    r.width = int(byHeight / frameH);
  }
  r.x = (fbW - r.width) / 2;
  r.y = (fbH - r.height) / 2;
  return r;
}

void clearAround(const ViewportRect& shown, int fbW, int fbH) {
  if (shown.width <= 0 || shown.height <= 0) return glClear(GL_COLOR_BUFFER_BIT);
  // The bars below and above the frame, then left and right of it.
  const ViewportRect bars[4] = {
      {0, 0, fbW, shown.y},
      {0, shown.y + shown.height, fbW, fbH - shown.y - shown.height},
      {0, shown.y, shown.x, shown.height},
      {shown.x + shown.width, shown.y, fbW - shown.x - shown.width, shown.height}};
  glEnable(GL_SCISSOR_TEST);
  for (const ViewportRect& b : bars) {
    if (b.width <= 0 || b.height <= 0) continue;
    glScissor(b.x, b.y, b.width, b.height);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  glDisable(GL_SCISSOR_TEST);
}

}  // namespace paprsek::client
