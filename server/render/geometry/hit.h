#pragma once

#include <boost/container/small_vector.hpp>
#include <cstdint>

#include "render/math/vec.h"

namespace paprsek {

/// A ray-surface intersection.
struct Hit {
  float t = 0;
  /// Unit surface normal. Solids: pointing out of the solid. Open surfaces
  /// (planes, triangles, meshes): their own orientation; the shader faces it
  /// towards the ray.
  Vec3 normal;
  Vec2 uv;               // texture coordinates
  uint32_t material = 0; // index into Scene::materials
  uint32_t object = 0;   // index of the top-level scene object, set by the scene
};

/// One interval of a ray's line inside a closed solid: it enters at
/// `enter.t` and leaves at `exit.t` (either may be infinite for half-spaces).
struct Span {
  Hit enter;
  Hit exit;
};

/// Spans of one ray in increasing t; inline storage avoids allocating for
/// the common shallow CSG trees.
using SpanList = boost::container::small_vector<Span, 4>;

}  // namespace paprsek
