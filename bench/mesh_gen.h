#pragma once
// A large mesh made in code, so every machine benchmarks the same one.

#include <cstddef>

#include "render/geometry/mesh.h"

namespace paprsek::bench {

/// A (2,3) torus knot tube with a rippled surface (so it shadows itself),
/// closed, with at least `minTriangles` triangles; deterministic.
MeshData rippledTorusKnot(size_t minTriangles);

}  // namespace paprsek::bench
