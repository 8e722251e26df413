#include "view/frame_view.h"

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

}  // namespace paprsek::client
