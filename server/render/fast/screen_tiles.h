#pragma once
// Screen-space bounding volumes (thesis 3.1.4): once per frame, each
// object's box is projected into the image, and each render tile gets the
// list of objects whose projection overlaps it, nearest first. A tile's
// primary rays then test only its list, and stop at the first object that
// lies beyond all their hits. Planes get the tiles in which primary rays
// can meet them (the side of their horizon that faces the eye).

#include <cstdint>
#include <span>
#include <vector>

#include "render/core/camera.h"
#include "render/math/aabb.h"

namespace paprsek {

/// One object of a tile's list.
struct ScreenItem {
  float x0, y0, x1, y1;  // projected bounds in pixels, widened for rounding
  float near;            // no primary ray meets the object at a smaller t
  int32_t id;            // the caller's name for it (a primitive id)
};

class ScreenTiles {
 public:
  /// Starts a frame of the camera at a width x height image in tiles of
  /// tileSize pixels (tileRect's); keeps the memory of earlier frames.
  void begin(const Camera& camera, int width, int height, int tileSize);
  /// A bounded object: listed where its box can cover the image.
  void addBox(const Aabb& box, int32_t id);
  /// A plane through `point` with normal `normal`: listed in the tiles
  /// whose rays can meet it, ahead of the boxes.
  void addPlane(Vec3 point, Vec3 normal, int32_t id);
  /// An object that cannot be bounded (an infinite solid): in every tile.
  void addEverywhere(int32_t id);
  /// Fills the tile lists from what was added.
  void finish();

  /// The tile whose top-left pixel is (x0, y0).
  size_t tileAt(int x0, int y0) const { return size_t(y0 / tileSize_) * tilesX_ + x0 / tileSize_; }
  size_t tileCount() const { return tilesX_ * tilesY_; }
  /// The objects of a tile: planes and unbounded ones first, then boxes
  /// nearest first.
  std::span<const ScreenItem> tile(size_t index) const {
    return std::span(items_).subspan(start_[index], start_[index + 1] - start_[index]);
  }

 private:
  struct Plane {
    float g0, gx, gy;  // the ray direction's dot with the normal, linear in (sx, sy)
    float side;        // the eye's side: (point - eye) . normal
    int32_t id;
  };
  bool planeInTile(const Plane& p, size_t tile) const;
  /// Calls visit(tile, item) for every entry of every tile, each tile's in
  /// list order.
  template <class Visit>
  void forEachEntry(Visit&& visit) const;

  Vec3 eye_, right_, up_, forward_;  // the camera's frame
  float tanX_ = 0, tanY_ = 0;        // image half-extents at unit distance
  int width_ = 0, height_ = 0, tileSize_ = 1;
  size_t tilesX_ = 0, tilesY_ = 0;
  std::vector<ScreenItem> boxes_;
  std::vector<Plane> planes_;
  std::vector<int32_t> everywhere_;
  std::vector<uint32_t> start_;  // tile i's items: items_[start_[i], start_[i + 1])
  std::vector<uint32_t> cursor_;
  std::vector<ScreenItem> items_;
};

}  // namespace paprsek
