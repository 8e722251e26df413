#pragma once
// A shape placed by an affine transform: rays go into the shape's own space
// (direction not renormalised, so t is the same in both spaces) and normals
// come back by the inverse transpose.

#include "render/geometry/primitives.h"
#include "render/math/transform.h"

namespace paprsek {

/// Wraps `shape` so that it appears transformed by `objectToWorld`; keeps
/// solids solid. Returns `shape` itself for the identity; transforming a
/// wrapper composes the transforms instead of nesting. Bounds are the box of
/// the transformed child bounds (infinite stays infinite). Throws
/// std::invalid_argument for a null shape or a singular transform.
ShapePtr transformShape(ShapePtr shape, const Transform& objectToWorld);

}  // namespace paprsek
