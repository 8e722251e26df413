#include "render/scene/motion.h"

#include <cmath>
#include <numbers>

#include "render/math/transform.h"

namespace paprsek {

Vec3 Motion::offset(Vec3 rest, double time) const {
  double cycles = time / double(period) + double(phase);
  cycles -= std::floor(cycles);  // keep precision for large times
  float angle = float(cycles * 2 * std::numbers::pi);
  if (kind == Kind::Oscillate) return axis * (amplitude * std::sin(angle));
  Transform spin = Transform::rotation(axis, angle * 180.0f / std::numbers::pi_v<float>);
  return center + spin.direction(rest - center) - rest;
}

}  // namespace paprsek
