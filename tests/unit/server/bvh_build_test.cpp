// The binned SAH build: a valid tree over every primitive, the same tree
// on every run although large nodes are split on two threads.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "render/accel/bvh.h"

namespace paprsek {
namespace {

std::vector<Aabb> randomBoxes(size_t count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> pos(-100, 100), size(0.01f, 2.0f);
  std::vector<Aabb> boxes;
  for (size_t i = 0; i < count; ++i) {
    Vec3 lo{pos(rng), pos(rng), pos(rng)};
    boxes.push_back({lo, lo + Vec3{size(rng), size(rng), size(rng)}});
  }
  return boxes;
}

bool contains(const BvhNode& n, const Aabb& b) {
  return n.lo.x <= b.lo.x && n.lo.y <= b.lo.y && n.lo.z <= b.lo.z && n.hi.x >= b.hi.x &&
         n.hi.y >= b.hi.y && n.hi.z >= b.hi.z;
}

/// Walks the tree: every slot in one leaf, every box inside its parent's.
void check(const Bvh& bvh, std::span<const Aabb> boxes, uint32_t index, std::vector<int>& seen,
           int depth) {
  const BvhNode& n = bvh.nodes()[index];
  ASSERT_LE(depth, Bvh::kMaxDepth);
  if (n.isLeaf()) {
    for (uint32_t s = n.offset; s < n.offset + n.count; ++s) {
      ++seen[s];
      EXPECT_TRUE(contains(n, boxes[bvh.order()[s]]));
    }
    return;
  }
  for (uint32_t child : {n.offset, n.offset + 1}) {
    ASSERT_LT(child, bvh.nodes().size());
    const BvhNode& c = bvh.nodes()[child];
    EXPECT_TRUE(contains(n, Aabb{c.lo, c.hi}));
    check(bvh, boxes, child, seen, depth + 1);
  }
}

TEST(BvhBuild, LargeBuildIsAValidTreeOverEveryPrimitive) {
  const std::vector<Aabb> boxes = randomBoxes(60000, 7);  // large enough to split on threads
  const Bvh bvh = Bvh::build(boxes);
  ASSERT_FALSE(bvh.empty());
  std::vector<int> seen(boxes.size(), 0);
  check(bvh, boxes, 0, seen, 1);
  int once = 0;
  for (int s : seen) once += s == 1;
  EXPECT_EQ(once, int(boxes.size()));
  EXPECT_LT(bvh.nodes().size(), 2 * boxes.size());
  EXPECT_LT(bvh.depth(), 40);  // SAH on uniform boxes stays shallow
}

TEST(BvhBuild, ThreadsDoNotChangeTheTree) {
  const std::vector<Aabb> boxes = randomBoxes(50000, 8);
  const Bvh a = Bvh::build(boxes), b = Bvh::build(boxes);
  ASSERT_EQ(a.nodes().size(), b.nodes().size());
  int differing = 0;
  for (size_t i = 0; i < a.nodes().size(); ++i) {
    const BvhNode &x = a.nodes()[i], &y = b.nodes()[i];
    differing += !(x.lo == y.lo && x.hi == y.hi && x.offset == y.offset && x.count == y.count);
  }
  EXPECT_EQ(differing, 0);
  EXPECT_TRUE(std::equal(a.order().begin(), a.order().end(), b.order().begin()));
}

TEST(BvhBuild, RenumberingMakesTheOrderTheIdentity) {
  const std::vector<Aabb> boxes = randomBoxes(1000, 9);
  Bvh bvh = Bvh::build(boxes);
  const std::vector<uint32_t> before(bvh.order().begin(), bvh.order().end());
  EXPECT_FALSE(std::is_sorted(before.begin(), before.end()));
  bvh.renumberInLeafOrder();
  for (size_t s = 0; s < bvh.order().size(); ++s) EXPECT_EQ(bvh.order()[s], s);
}

}  // namespace
}  // namespace paprsek
