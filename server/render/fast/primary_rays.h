#pragma once
// Primary rays for a whole packet: Camera::ray on every lane at once, for
// image points (px, py) in pixels. The full-quality tiles and the adaptive
// grid's samples both make their rays here, so the same pixel gets the
// very same ray.

#include "render/core/camera.h"
#include "render/fast/ray_packet.h"

namespace paprsek {

template <int N>
RayPacket<N> primaryRays(const Camera& cam, const vfloat<N>& px, const vfloat<N>& py, int width,
                         int height) {
  const float aspect = float(width) / float(height), t = cam.tanHalfFov();
  const vfloat<N> sx = (2.0f * px / float(width) - 1.0f) * t * aspect;
  const vfloat<N> sy = (1.0f - 2.0f * py / float(height)) * t;
  const Vec3 f = cam.forward(), r = cam.right(), u = cam.up();
  RayPacket<N> p;
  p.dx = f.x + r.x * sx + u.x * sy;
  p.dy = f.y + r.y * sx + u.y * sy;
  p.dz = f.z + r.z * sx + u.z * sy;
  const vfloat<N> len = stdx::sqrt(p.dx * p.dx + p.dy * p.dy + p.dz * p.dz);
  p.dx /= len, p.dy /= len, p.dz /= len;
  p.ox = cam.eye().x, p.oy = cam.eye().y, p.oz = cam.eye().z;
  return p;
}

}  // namespace paprsek
