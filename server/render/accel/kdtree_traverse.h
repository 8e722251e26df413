#pragma once
// KD-tree traversal for one ray (after PBRT): each node is entered with the
// parameter interval [t0, t1] of the ray inside it, so a split plane only
// needs one distance to tell which children the ray reaches, nearer first.

#include <algorithm>
#include <cstdint>
#include <span>

#include "render/accel/kdtree.h"

namespace paprsek {

/// Counts for measuring the tree (thesis 3.1.3): inner nodes and leaves visited.
struct KdTraversalStats {
  uint64_t nodes = 0;
  uint64_t leaves = 0;
};

namespace detail {

struct KdStackEntry {
  uint32_t node;
  float t0, t1;
};

template <bool kCount, class LeafFn>
void kdTraverseImpl(const KdTree& tree, const Ray& ray, float tMin, float& tMax, LeafFn&& leaf,
                    KdTraversalStats* stats) {
  if (tree.empty()) return;
  float t0 = tMin, t1 = tMax;
  if (!clipToBox(tree.bounds(), ray, t0, t1)) return;
  const Vec3 inv{1.0f / ray.dir.x, 1.0f / ray.dir.y, 1.0f / ray.dir.z};
  const KdNode* nodes = tree.nodes().data();
  const uint32_t* refs = tree.refs().data();
  // One entry per inner node on the path at most, and paths are <= kMaxDepth.
  KdStackEntry stack[KdTree::kMaxDepth];
  int top = 0;
  uint32_t current = 0;
  for (;;) {
    const KdNode& n = nodes[current];
    if (!n.isLeaf()) {
      if constexpr (kCount) ++stats->nodes;
      const int a = n.axis();
      const float o = ray.origin[a], d = ray.dir[a];
      const uint32_t below = n.children();
      if (d == 0) {  // parallel (also -0): one side, or both when lying in the plane
        current = below + (o > n.split ? 1 : 0);
        if (o == n.split) stack[top++] = {below + 1, t0, t1};
        continue;
      }
      // o == split would give 0 * inf = NaN for a denormal d.
      const float tPlane = o == n.split ? 0.0f : (n.split - o) * inv[a];
      const uint32_t nearChild = below + (d < 0 ? 1 : 0), farChild = below + (d < 0 ? 0 : 1);
      if (tPlane > t1) {
        current = nearChild;
      } else if (tPlane < t0) {
        current = farChild;
      } else {
        stack[top++] = {farChild, tPlane, t1};
        current = nearChild, t1 = tPlane;
      }
      continue;
    }
    if constexpr (kCount) ++stats->leaves;
    if (leaf(std::span<const uint32_t>(refs + n.offset, n.count()), tMax)) return;
    // Skip entries that start beyond tMax. They come front to back, so a hit
    // inside this leaf ends the walk, while one beyond its exit (a straddling
    // primitive) keeps it going. Skipping rather than stopping at this leaf's
    // exit also stays right for the overlapping entries of a ray lying in a
    // split plane, which visits both children over the same interval.
    do {
      if (top == 0) return;
      --top;
    } while (stack[top].t0 > tMax);
    current = stack[top].node, t0 = stack[top].t0, t1 = std::min(stack[top].t1, tMax);
  }
}

}  // namespace detail

/// Visits the leaves the ray reaches within [tMin, tMax] (clipped to the
/// tree's bounds), front to back. leaf(refs, tMax) tests the primitives
/// whose indices are in refs, lowers tMax to a nearer hit and returns true
/// to stop (any-hit queries). Hits beyond the current leaf are fine: the
/// walk goes on until no remaining node starts before tMax. Rays may start
/// inside the bounds and have zero (or -0) direction components.
template <class LeafFn>
void kdTraverse(const KdTree& tree, const Ray& ray, float tMin, float& tMax, LeafFn&& leaf) {
  detail::kdTraverseImpl<false>(tree, ray, tMin, tMax, leaf, nullptr);
}

/// The same, counting the nodes and leaves visited into stats.
template <class LeafFn>
void kdTraverse(const KdTree& tree, const Ray& ray, float tMin, float& tMax, LeafFn&& leaf,
                KdTraversalStats& stats) {
  detail::kdTraverseImpl<true>(tree, ray, tMin, tMax, leaf, &stats);
}

}  // namespace paprsek
