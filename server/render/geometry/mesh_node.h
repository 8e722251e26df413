#pragma once
// The mesh hierarchy's node layout, shared by its builder and traversal.
// Internal to the geometry library.

#include "render/geometry/mesh.h"

namespace paprsek {

/// A node of the flattened hierarchy, in depth-first order: an interior
/// node's first child follows it directly, `index` names the second.
struct alignas(32) Mesh::Node {
  Aabb box;
  uint32_t index = 0;  // leaf: first slot in order_; interior: second child
  uint16_t count = 0;  // triangles in a leaf; 0 marks an interior node
  uint16_t axis = 0;   // split axis of an interior node, for near-first descent
};

namespace detail {
constexpr uint32_t kMeshMaxLeaf = 4;
constexpr int kMeshSahDepth = 40;    // deeper nodes split at the median, bounding the depth
constexpr int kMeshStackSize = 128;  // > kMeshSahDepth + log2(2^32 / kMeshMaxLeaf) + 1
}  // namespace detail

}  // namespace paprsek
