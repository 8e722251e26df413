#include "render/core/camera.h"

#include <cmath>
#include <numbers>

namespace paprsek {

std::optional<std::string> Camera::lookAtError(Vec3 eye, Vec3 target, Vec3 up, float fovY) {
  if (!isFinite(eye) || !isFinite(target) || !isFinite(up)) return "camera: values must be finite";
  if (!(fovY > 0 && fovY < 180)) return "camera: fov must be in (0, 180) degrees";
  Vec3 f = target - eye;
  if (dot(f, f) < 1e-12f) return "camera: eye and target coincide";
  if (length(cross(normalize(f), up)) < 1e-6f)
    return "camera: up is parallel to the view direction";
  return std::nullopt;
}

std::optional<Camera> Camera::lookAt(Vec3 eye, Vec3 target, Vec3 up, float fovY) {
  if (lookAtError(eye, target, up, fovY)) return std::nullopt;
  Camera c;
  c.eye_ = eye;
  c.forward_ = normalize(target - eye);
  c.right_ = normalize(cross(c.forward_, up));
  c.up_ = cross(c.right_, c.forward_);
  c.fovY_ = fovY;
  c.tanHalfFov_ = std::tan(fovY * std::numbers::pi_v<float> / 360.0f);
  return c;
}

Ray Camera::ray(float px, float py, int width, int height) const {
  float aspect = float(width) / float(height);
  float sx = (2.0f * px / float(width) - 1.0f) * tanHalfFov_ * aspect;
  float sy = (1.0f - 2.0f * py / float(height)) * tanHalfFov_;
  return {eye_, normalize(forward_ + right_ * sx + up_ * sy)};
}

}  // namespace paprsek
