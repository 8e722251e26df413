#pragma once
// Parametric motion of an object or light (the thesis's demo animated its
// scenes): a translation that depends on the animation time in seconds.

#include "render/math/vec.h"

namespace paprsek {

struct Motion {
  enum class Kind { Orbit, Oscillate };
  Kind kind = Kind::Oscillate;
  Vec3 center;            // Orbit: a point on the axis
  Vec3 axis{0, 1, 0};     // Orbit: unit rotation axis; Oscillate: unit direction
  float amplitude = 1;    // Oscillate: peak distance
  float period = 1;       // seconds per cycle, > 0
  float phase = 0;        // fraction of a cycle at time 0

  /// Offset to add to a thing whose position at rest is `rest`.
  Vec3 offset(Vec3 rest, double time) const;
};

}  // namespace paprsek
