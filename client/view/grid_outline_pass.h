#pragma once
// The grid overlay (G): each leaf cell's top and left edges in the colour
// of its fill, as drawCellOutlines paints them, drawn over the shown frame.

#include <epoxy/gl.h>

#include <vector>

#include "view/frame_view.h"
#include "view/gl_program.h"
#include "view/grid_draw_list.h"

namespace paprsek::client {

class GridOutlinePass {
 public:
  GridOutlinePass();
  ~GridOutlinePass();
  GridOutlinePass(const GridOutlinePass&) = delete;
  GridOutlinePass& operator=(const GridOutlinePass&) = delete;

  void upload(const std::vector<OutlineRect>& rects);
  /// Draws them over `r`, where the displayed frame of `frameW x frameH` is.
  void draw(const ViewportRect& r, int frameW, int frameH);

 private:
  GlProgram program_;
  GLuint vertexArray_ = 0, buffer_ = 0;
  GLsizei count_ = 0;
};

}  // namespace paprsek::client
