#include "render/fast/screen_tiles.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace paprsek {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
// Bounds are widened by a twentieth of a pixel: the rounding of the rays
// and of the projection moves them by far less (about 1e-6 of the image).
constexpr float kMarginPixels = 0.05f;
// A hit's t and the eye's distance to its box differ by the rounding of
// the ray's unit direction; the list's early exit keeps this much slack.
constexpr float kNearSlack = 1e-5f;

/// The eye's distance to the box (0 inside it).
float distanceTo(const Aabb& box, Vec3 eye) {
  const Vec3 d = max(max(box.lo - eye, eye - box.hi), Vec3{0});
  return length(d);
}

}  // namespace

void ScreenTiles::begin(const Camera& camera, int width, int height, int tileSize) {
  eye_ = camera.eye(), right_ = camera.right(), up_ = camera.up(), forward_ = camera.forward();
  tanY_ = camera.tanHalfFov();
  tanX_ = tanY_ * float(width) / float(height);
  width_ = width, height_ = height, tileSize_ = tileSize;
  tilesX_ = size_t((width + tileSize - 1) / tileSize);
  tilesY_ = size_t((height + tileSize - 1) / tileSize);
  boxes_.clear(), planes_.clear(), everywhere_.clear();
}

void ScreenTiles::addBox(const Aabb& box, int32_t id) {
  float x0 = kInf, y0 = kInf, x1 = -kInf, y1 = -kInf;
  bool behind = false, allBehind = true;  // of the eye's plane, where no primary ray goes
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 p{corner & 1 ? box.hi.x : box.lo.x, corner & 2 ? box.hi.y : box.lo.y,
                 corner & 4 ? box.hi.z : box.lo.z};
    const Vec3 v = p - eye_;
    const float z = dot(v, forward_);
    if (!(z > 0)) {
      behind = true;
      continue;
    }
    allBehind = false;
    const float px = (dot(v, right_) / z / tanX_ + 1) * 0.5f * float(width_);
    const float py = (1 - dot(v, up_) / z / tanY_) * 0.5f * float(height_);
    x0 = std::min(x0, px), x1 = std::max(x1, px), y0 = std::min(y0, py), y1 = std::max(y1, py);
  }
  if (allBehind) return;
  // A box across the eye's plane projects without bound: it may cover anything.
  if (behind) x0 = y0 = -kInf, x1 = y1 = kInf;
  const float w = float(width_), h = float(height_);
  x0 = std::max(x0 - kMarginPixels, -1.0f), x1 = std::min(x1 + kMarginPixels, w + 1);
  y0 = std::max(y0 - kMarginPixels, -1.0f), y1 = std::min(y1 + kMarginPixels, h + 1);
  if (x1 < 0 || y1 < 0 || x0 >= w || y0 >= h) return;  // off screen
  boxes_.push_back({x0, y0, x1, y1, distanceTo(box, eye_) * (1 - kNearSlack), id});
}

void ScreenTiles::addPlane(Vec3 point, Vec3 normal, int32_t id) {
  // A primary ray along f + r sx + u sy meets the plane at t > 0 when its
  // direction's dot with the normal has the sign of the eye's side.
  planes_.push_back({dot(forward_, normal), dot(right_, normal), dot(up_, normal),
                     dot(point - eye_, normal), id});
}

void ScreenTiles::addEverywhere(int32_t id) { everywhere_.push_back(id); }

bool ScreenTiles::planeInTile(const Plane& p, size_t tile) const {
  if (p.side == 0) return true;  // the eye on the plane: left to the kernel
  const int x0 = int(tile % tilesX_) * tileSize_, y0 = int(tile / tilesX_) * tileSize_;
  const int x1 = std::min(x0 + tileSize_, width_), y1 = std::min(y0 + tileSize_, height_);
  // The dot is linear across the tile: some corner faces the plane if any point does.
  for (float px : {float(x0) - kMarginPixels, float(x1) + kMarginPixels})
    for (float py : {float(y0) - kMarginPixels, float(y1) + kMarginPixels}) {
      const float sx = (2 * px / float(width_) - 1) * tanX_;
      const float sy = (1 - 2 * py / float(height_)) * tanY_;
      if ((p.g0 + p.gx * sx + p.gy * sy) * p.side > 0) return true;
    }
  return false;
}

template <class Visit>
void ScreenTiles::forEachEntry(Visit&& visit) const {
  for (size_t t = 0; t < tileCount(); ++t) {
    for (const Plane& p : planes_)
      if (planeInTile(p, t)) visit(t, ScreenItem{-kInf, -kInf, kInf, kInf, -kInf, p.id});
    for (int32_t id : everywhere_) visit(t, ScreenItem{-kInf, -kInf, kInf, kInf, -kInf, id});
  }
  const float ts = float(tileSize_);
  for (const ScreenItem& b : boxes_) {
    const size_t tx0 = size_t(std::max(b.x0, 0.0f) / ts), ty0 = size_t(std::max(b.y0, 0.0f) / ts);
    const size_t tx1 = std::min(size_t(b.x1 / ts) + 1, tilesX_);
    const size_t ty1 = std::min(size_t(b.y1 / ts) + 1, tilesY_);
    for (size_t ty = ty0; ty < ty1; ++ty)
      for (size_t tx = tx0; tx < tx1; ++tx) visit(ty * tilesX_ + tx, b);
  }
}

void ScreenTiles::finish() {
  // Nearest first, so that each tile's list is too.
  std::sort(boxes_.begin(), boxes_.end(),
            [](const ScreenItem& a, const ScreenItem& b) { return a.near < b.near; });
  start_.assign(tileCount() + 1, 0);
  forEachEntry([&](size_t t, const ScreenItem&) { ++start_[t + 1]; });
  for (size_t t = 0; t < tileCount(); ++t) start_[t + 1] += start_[t];
  items_.resize(start_.back());
  cursor_.assign(start_.begin(), start_.end() - 1);
  forEachEntry([&](size_t t, const ScreenItem& item) { items_[cursor_[t]++] = item; });
}

}  // namespace paprsek
