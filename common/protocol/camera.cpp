#include "protocol/camera.h"

#include <cmath>

namespace paprsek::proto {
namespace {

bool finite(const Vec3f& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}
double length(const Vec3f& v) {
  return std::sqrt(double(v[0]) * v[0] + double(v[1]) * v[1] + double(v[2]) * v[2]);
}

Vec3f readVec(WireReader& r) {
  Vec3f v;
  for (float& c : v) c = r.f32();
  return v;
}

}  // namespace

std::optional<std::string> cameraError(const WireCamera& c) {
  if (!finite(c.eye)) return "eye is not finite";
  if (!finite(c.forward)) return "forward is not finite";
  if (!finite(c.up)) return "up is not finite";
  if (!std::isfinite(c.fovY) || !(c.fovY > 0 && c.fovY < 180))
    return "fov must be in (0, 180) degrees, got " + std::to_string(c.fovY);
  double f = length(c.forward), u = length(c.up);
  if (f < 1e-6) return "forward has zero length";
  if (u < 1e-6) return "up has zero length";
  // |f x u| / (|f| |u|): the sine of the angle between them.
  Vec3f a = c.forward, b = c.up;
  double x = double(a[1]) * b[2] - double(a[2]) * b[1];
  double y = double(a[2]) * b[0] - double(a[0]) * b[2];
  double z = double(a[0]) * b[1] - double(a[1]) * b[0];
  if (std::sqrt(x * x + y * y + z * z) / (f * u) < 1e-4) return "up is parallel to forward";
  return std::nullopt;
}

void writeCamera(WireWriter& w, const WireCamera& c) {
  for (const Vec3f* v : {&c.eye, &c.forward, &c.up})
    for (float x : *v) w.f32(x);
  w.f32(c.fovY);
}

WireCamera readCamera(WireReader& r) {
  WireCamera c;
  c.eye = readVec(r);
  c.forward = readVec(r);
  c.up = readVec(r);
  c.fovY = r.f32();
  if (auto error = cameraError(c)) r.fail(ErrorCode::InvalidValue, "camera: " + *error);
  return c;
}

}  // namespace paprsek::proto
