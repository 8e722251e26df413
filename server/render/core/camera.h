#pragma once

#include <optional>
#include <string>

#include "render/math/ray.h"

namespace paprsek {

/// A pinhole camera: an eye and an orthonormal frame (right, up, forward)
/// with a vertical field of view. Pixel (x, y) counts from the top-left;
/// its centre is at (x + 0.5, y + 0.5).
class Camera {
 public:
  /// Fails (nothing) when eye == target, up is parallel to the view, a
  /// value is not finite or fov is outside (0, 180).
  static std::optional<Camera> lookAt(Vec3 eye, Vec3 target, Vec3 up, float fovYDegrees);
  /// Why lookAt would fail, for messages; nothing when it would succeed.
  static std::optional<std::string> lookAtError(Vec3 eye, Vec3 target, Vec3 up, float fovYDegrees);

  /// The unit-direction primary ray through image point (px, py) of a
  /// width x height image, in pixel units.
  Ray ray(float px, float py, int width, int height) const;

  Vec3 eye() const { return eye_; }
  Vec3 forward() const { return forward_; }
  Vec3 right() const { return right_; }
  Vec3 up() const { return up_; }
  float fovY() const { return fovY_; }
  float tanHalfFov() const { return tanHalfFov_; }

 private:
  Camera() = default;
  Vec3 eye_, forward_, right_, up_;
  float fovY_ = 60;
  float tanHalfFov_ = 0;
};

}  // namespace paprsek
