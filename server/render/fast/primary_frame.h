#pragma once
// What one frame's primary rays share, prepared once per frame by
// FastScene::preparePrimary and read by FastScene::intersectPrimary: the
// objects relative to the eye (thesis 3.1.2) and the screen-space tile
// lists (3.1.4). Owned by the caller and reused, so a frame allocates
// nothing once the arrays have grown.

#include <vector>

#include "render/fast/screen_tiles.h"

namespace paprsek {
namespace fast {

/// A sphere seen from the eye: p = centre - eye, c = p.p - r^2, r2 = r^2.
struct EyeSphere {
  Vec3 p;
  float c, r2;
};

inline EyeSphere eyeSphere(Vec3 center, float radius, Vec3 eye) {
  const Vec3 p = center - eye;
  const float r2 = radius * radius;
  return {p, dot(p, p) - r2, r2};
}

}  // namespace fast

struct PrimaryFrame {
  Vec3 eye;
  bool eyeRelative = false;   // the eye-at-origin kernels
  bool screenBounds = false;  // the tile lists
  // With precompute, per part: each sphere seen from the eye (by
  // PackedPrimitive::slot) and each unbounded primitive's (point - eye).n;
  // without, the kernels work them out per test.
  std::vector<fast::EyeSphere> spheres[2];
  std::vector<float> planeSides[2];
  // Per light of the world, the planes its shadow rays skip (clearPlanes).
  std::vector<uint64_t> clearPlanes;
  // Per part: its bounded primitives are in the tile lists (else its BVH
  // is walked), and the boxes of those tested through their shape.
  bool listed[2] = {false, false};
  std::vector<Aabb> boxes[2];
  ScreenTiles tiles;
};

/// Where a primary packet's rays pass: a tile of the lists and the image
/// rectangle (pixels) of its lanes; tile -1 when the rays come from no one
/// tile (the adaptive grid's samples).
struct PacketFootprint {
  int64_t tile = -1;
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

}  // namespace paprsek
