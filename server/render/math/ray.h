#pragma once

#include "render/math/vec.h"

namespace paprsek {

/// P(t) = origin + t * dir. dir is unit length for rays the tracer casts;
/// shapes also accept non-unit directions (rays taken into an object's space).
struct Ray {
  Vec3 origin;
  Vec3 dir;
  constexpr Vec3 at(float t) const { return origin + dir * t; }
};

}  // namespace paprsek
