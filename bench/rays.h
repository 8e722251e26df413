#pragma once
// The rays every tracing mode is given: primary rays in pixel blocks (4x4
// for 16-lane packets, 4x2 for 8) so that a packet's rays are coherent, and
// shadow rays from their hit points to a light, in the same layout.

#include <cstdint>
#include <span>
#include <vector>

#include "render/core/camera.h"
#include "render/math/aabb.h"

namespace paprsek::bench {

struct BlockShape {
  int width = 4;
  int height = 4;
  int lanes() const { return width * height; }
};

/// Rays in packet order: each `lanes` consecutive rays form one packet.
/// Lanes without a ray (past the image edge, or a shadow ray for a primary
/// miss) are inactive: pixel -1, a harmless ray with tMax = 0.
struct RayStream {
  int lanes = 1;
  int pixels = 0;  // results are indexed by pixel, so layouts compare
  std::vector<Ray> rays;
  std::vector<float> tMin, tMax;
  std::vector<int32_t> pixel;

  size_t packetCount() const { return rays.size() / size_t(lanes); }
  size_t activeCount() const;
};

RayStream primaryRays(const Camera& camera, int width, int height, BlockShape block);

/// For each active ray of `primary` whose hit distance hitT[pixel] is
/// finite, a ray from the hit point towards `light`, ending short of it;
/// `epsilon` keeps it off the surface it starts on.
RayStream shadowRays(const RayStream& primary, std::span<const float> hitT, Vec3 light,
                     float epsilon);

/// A camera that frames `bounds` from the front (+z) and a little above,
/// for an image of the given width / height.
Camera framingCamera(const Aabb& bounds, float aspect);
/// A light above and in front of `bounds`, a little to the side.
Vec3 framingLight(const Aabb& bounds);

}  // namespace paprsek::bench
