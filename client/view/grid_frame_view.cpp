#include "view/grid_frame_view.h"

#include <chrono>
#include <cmath>
#include <string>

#include "grid/grid_codec.h"

namespace paprsek::client {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// The first texture a textured cell uses that the scene lacks, or -1.
int32_t missingTexture(const grid::GridFrame& grid, const GridTextures& textures, uint16_t scene) {
  int32_t checked = -1;  // cells of one texture come in runs: look each run up once
  for (const grid::Cell& cell : grid.cells) {
    if (cell.fill != grid::CellFill::Textured) continue;
    const int32_t id = grid.samples[cell.corners[grid::kTopLeft]].texture;
    if (id == checked) continue;
    if (!textures.find(scene, id)) return id;
    checked = id;
  }
  return -1;
}

}  // namespace

std::shared_ptr<const grid::GridFrame> GridFrameView::gridOf(const ReceivedFrame& frame) {
  if (frame.grid) return frame.grid;
  if (!frame.decodeError.empty()) throw FrameRejected(frame.decodeError);
  try {
    return decoder_.decode(frame.payload);
  } catch (const grid::GridCodecError& e) {
    throw FrameRejected(e.what());
  }
}

void GridFrameView::check(const ReceivedFrame& frame, const grid::GridFrame& grid) const {
  const proto::FrameInfo& i = frame.info;
  const int k = grid.scale;
  if ((i.width + k - 1) / k != grid.width || (i.height + k - 1) / k != grid.height)
    throw FrameRejected("a " + std::to_string(grid.width) + "x" + std::to_string(grid.height) +
                        " grid at scale " + std::to_string(k) + " cannot show a " +
                        std::to_string(i.width) + "x" + std::to_string(i.height) + " frame");
  if (auto limit = cells_.checkLimits(grid)) throw FrameRejected(*limit);
  if (int32_t id = missingTexture(grid, textures_, i.sceneIndex); id >= 0)
    throw FrameRejected("texture " + std::to_string(id) + " of scene " +
                        std::to_string(i.sceneIndex) + " has not arrived");
}

void GridFrameView::present(const ReceivedFrame& frame, FrameCost& cost) {
  auto start = Clock::now();
  std::shared_ptr<const grid::GridFrame> grid;
  try {
    grid = gridOf(frame);
    check(frame, *grid);
  } catch (const FrameRejected& e) {
    throw FrameRejected("frame " + std::to_string(frame.info.number) + ": " + e.what());
  }
  cost.decodeMs = frame.decodeMs + msSince(start);
  start = Clock::now();
  grid_ = std::move(grid);
  scene_ = frame.info.sceneIndex;
  frameWidth_ = frame.info.width, frameHeight_ = frame.info.height;
  uploadCells();
  outlinesDue_ = true;
  cost.uploadMs = msSince(start);
}

void GridFrameView::uploadCells() {
  textures_.listCheckers(scene_, checkers_);
  buildDrawList(*grid_, checkers_, list_);
  cells_.upload(list_);
  cellsDue_ = true;
}

void GridFrameView::showGridLines(bool on) { gridLines_ = on; }

void GridFrameView::setTexture(uint16_t scene, int32_t id, const grid::TextureBitmap& bitmap) {
  textures_.upload(scene, id, bitmap);
  if (grid_ && scene == scene_) uploadCells();  // the shown frame may use it
}

void GridFrameView::keepTextures(uint16_t scene, int32_t count) {
  textures_.keepFirst(scene, count);
}

void GridFrameView::renderCells() {
  GLint previous = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
  target_.bindForDrawing(grid_->width, grid_->height);
  const TracedLayer& traced = list_.traced;
  if (!traced.empty())
    target_.writeRows(traced.rowsBegin, traced.rowsEnd - traced.rowsBegin,
                      traced.pixels.data() + size_t(traced.rowsBegin) * size_t(traced.width));
  cells_.draw(list_, grid_->width, grid_->height, textures_, scene_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(previous));
  cellsDue_ = false;
}

void GridFrameView::draw(int fbW, int fbH) {
  if (!grid_) return;
  if (cellsDue_) renderCells();
  ViewportRect r = shownRect(fbW, fbH);
  showTraced(r);
  if (gridLines_) {
    if (outlinesDue_) {
      buildOutlines(*grid_, rects_);
      outlines_.upload(rects_);
      outlinesDue_ = false;
    }
    outlines_.draw(r, frameWidth_, frameHeight_);
  }
  glViewport(0, 0, fbW, fbH);
}

void GridFrameView::showTraced(const ViewportRect& r) {
  // The traced image blown up by the scale with its top left at the
  // frame's: the frame crops what the last row and column leave over. The
  // target holds it top row first, hence the flip.
  const int k = grid_->scale, tw = target_.width(), th = target_.height();
  const double sx = double(r.width) / frameWidth_, sy = double(r.height) / frameHeight_;
  const int right = r.x + int(std::lround(tw * k * sx));
  const int top = r.y + r.height, bottom = top - int(std::lround(th * k * sy));
  const bool oneToOne = r.width == frameWidth_ && r.height == frameHeight_;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, target_.framebuffer());
  glEnable(GL_SCISSOR_TEST);
  glScissor(r.x, r.y, r.width, r.height);
  glBlitFramebuffer(0, 0, tw, th, r.x, top, right, bottom, GL_COLOR_BUFFER_BIT,
                    oneToOne ? GL_NEAREST : GL_LINEAR);
  glDisable(GL_SCISSOR_TEST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
}

Pixels GridFrameView::readTraced() {
  if (!grid_) return {};
  if (cellsDue_) renderCells();
  glBindFramebuffer(GL_READ_FRAMEBUFFER, target_.framebuffer());
  Pixels p = readFramebuffer(target_.width(), target_.height(), StoredRows::TopDown);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  return p;
}

}  // namespace paprsek::client
