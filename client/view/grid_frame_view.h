#pragma once
// Grid frames: the adaptive grid reconstructed on the GPU by the rule of
// common/grid/reconstruct.h. Each frame's leaf cells become records
// (grid_draw_list.h), drawn at the traced size into an offscreen target,
// which is then shown over the window, blown up by the grid's scale and
// letterboxed as the JPEG view does, with the grid lines (G) on top.

#include <cstdint>
#include <memory>
#include <vector>

#include "decode/grid_decoder.h"
#include "grid/grid_frame.h"
#include "grid/texture_bitmap.h"
#include "view/frame_view.h"
#include "view/grid_cell_pass.h"
#include "view/grid_draw_list.h"
#include "view/grid_outline_pass.h"
#include "view/grid_textures.h"
#include "view/offscreen_target.h"
#include "view/screenshot.h"

namespace paprsek::client {

class GridFrameView final : public FrameView {
 public:
  GridFrameView() = default;
  proto::StreamMode mode() const override { return proto::StreamMode::Grid; }
  /// Takes the frame's decoded grid (or decodes its payload), checks it
  /// against the frame, the scene's textures and the GPU's limits, and
  /// uploads it.
  void present(const ReceivedFrame& frame, FrameCost& cost) override;
  void draw(int framebufferWidth, int framebufferHeight) override;
  bool hasFrame() const override { return grid_ != nullptr; }
  ViewportRect shownRect(int fbW, int fbH) const override {
    return grid_ ? letterbox(frameWidth_, frameHeight_, fbW, fbH) : ViewportRect{};
  }
  void showGridLines(bool on) override;

  /// Texture `id` of `scene` (decoded and validated) for its textured cells.
  void setTexture(uint16_t scene, int32_t id, const grid::TextureBitmap& bitmap);
  /// The scene has `count` textures: any beyond are forgotten.
  void keepTextures(uint16_t scene, int32_t count);
  /// The traced image as reconstructed, rows top down (what the tests
  /// compare with grid::reconstruct).
  Pixels readTraced();

 private:
  std::shared_ptr<const grid::GridFrame> gridOf(const ReceivedFrame& frame);
  void check(const ReceivedFrame& frame, const grid::GridFrame& grid) const;
  /// The shown grid's cells and samples to the GPU, with its scene's
  /// textures as they are now.
  void uploadCells();
  void renderCells();
  void showTraced(const ViewportRect& r);

  GridDecoder decoder_;  // for frames that come coded (a replay's)
  GridCellPass cells_;
  GridOutlinePass outlines_;
  OffscreenTarget target_;
  GridTextures textures_;
  GridDrawList list_;
  std::vector<const grid::CheckerPattern*> checkers_;  // uploadCells's scratch
  std::vector<OutlineRect> rects_;
  std::shared_ptr<const grid::GridFrame> grid_;  // the frame shown
  uint16_t scene_ = 0;
  int frameWidth_ = 0, frameHeight_ = 0;  // the displayed frame's size
  bool cellsDue_ = false;                 // the target lags the frame or its textures
  bool outlinesDue_ = false, gridLines_ = false;
};

}  // namespace paprsek::client
