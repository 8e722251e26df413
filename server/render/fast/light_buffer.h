#pragma once
// A light buffer (Haines and Greenberg 1986) over spheres: the directions
// around one point light as the six faces of a cube, each cut into square
// cells, and per cell the spheres that may be seen from the light in that
// cell's directions, nearest the light first. A ray from a point to the
// light keeps its direction as seen from the light, so its shadow test
// asks one cell's few spheres, side by side with the other rays of its
// packet, and stops at the first sphere beyond its point, instead of
// walking the BVH.

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "render/core/tracer.h"
#include "render/math/vec.h"

namespace paprsek::fast {

class LightBuffer {
 public:
  /// A sphere's centre and radius.
  struct Sphere {
    float x, y, z, radius;
  };

  /// How far from the light the line of a ray may pass (its origin lies
  /// kRayEpsilon off its surface point, and its direction is rounded) for
  /// the buffer to answer for it.
  static constexpr float kSlack = 4 * kRayEpsilon;
  /// Rays from further than this from the light are not answered: their
  /// lines' distance from it is rounded by more than kSlack.
  static constexpr float kReach = kSlack / 1e-6f;

  /// The buffer of `spheres` for a light at `light`; null when it would
  /// hold more than a few entries per sphere (spheres large as seen from
  /// the light) or more than a few spheres everywhere(), which a walk
  /// answers better.
  static std::unique_ptr<const LightBuffer> build(std::span<const Sphere> spheres, Vec3 light);

  Vec3 light() const { return light_; }
  /// Cells along a face's side.
  int resolution() const { return resolution_; }

  /// The cells of each face that hold entries: a window of `width` x
  /// `height` cells from cell (x0, y0), the first of them at `firstCell`
  /// in cellStarts(). Faces in the order +x, -x, +y, -y, +z, -z.
  struct FaceWindows {
    int32_t x0[6] = {}, y0[6] = {}, width[6] = {}, height[6] = {}, firstCell[6] = {};
  };
  const FaceWindows& faces() const { return faces_; }
  /// Where each cell's spheres begin in entries(), and after the last
  /// cell, where they end.
  std::span<const int32_t> cellStarts() const { return cellStart_; }
  /// Every cell's spheres, cell after cell, each cell's nearest the light
  /// first (by the distance from the light to the sphere).
  std::span<const Sphere> entries() const { return entries_; }
  /// The spheres a ray from `fromLight` + light() to the light may meet,
  /// besides everywhere() (the ray's line passing within kSlack of the light).
  std::span<const Sphere> cell(Vec3 fromLight) const;
  /// Spheres near the light (within 64 kSlack, where directions seen from
  /// it mean little): every ray meets these.
  std::span<const Sphere> everywhere() const { return everywhere_; }

 private:
  Vec3 light_;
  int resolution_ = 1;
  FaceWindows faces_;
  std::vector<int32_t> cellStart_;
  std::vector<Sphere> entries_;
  std::vector<Sphere> everywhere_;
};

}  // namespace paprsek::fast
