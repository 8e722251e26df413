// The shadow rays' sphere test against the nearest-hit one it stands in for.

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "render/fast/packet_kernels.h"

namespace paprsek {
namespace {

constexpr int kLanes = 8;

/// Segments from inside, outside and on the far side of a sphere, of
/// every length, some with unnormalised directions or no end: every lane
/// that sphereHits finds a root for within (tMin, tMax), and no other, is
/// crossed.
TEST(SphereCrossed, AgreesWithTheNearestHitTest) {
  const Vec3 center{0.5f, -1, 2};
  const float radius = 1.5f, radius2 = radius * radius;
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1, 1), len(0, 6);
  int lanes = 0, crossed = 0, inside = 0, mismatches = 0;
  for (int packet = 0; packet < 4000; ++packet) {
    RayPacket<kLanes> r;
    for (int lane = 0; lane < kLanes; ++lane) {
      // Origins in a cube 3.2 radii wide about the centre: an eighth inside.
      const Vec3 o = center + Vec3{u(rng), u(rng), u(rng)} * (1.6f * radius);
      Vec3 d = normalize(Vec3{u(rng), u(rng), u(rng)});
      if (lane % 3 == 0) d = d * 3.0f;  // not normalised
      r.set(lane, {o, d});
      r.tMin[lane] = lane % 4 == 1 ? len(rng) * 0.1f : 0.0f;
      r.tMax[lane] = lane == 7 ? std::numeric_limits<float>::infinity() : r.tMin[lane] + len(rng);
      inside += length(o - center) < radius;
    }
    vfloat<kLanes> t;
    const vmask<kLanes> expected = fast::sphereHits(r, center, radius2, t);
    const vmask<kLanes> got = fast::sphereCrossed(r, center, radius2);
    for (int lane = 0; lane < kLanes; ++lane) {
      ++lanes, crossed += expected[lane];
      mismatches += expected[lane] != got[lane];
    }
  }
  EXPECT_GT(crossed, lanes / 5);  // the cases are exercised
  EXPECT_GT(inside, lanes / 10);
  EXPECT_EQ(mismatches, 0) << "of " << lanes << " lanes";
}

TEST(SphereCrossed, ASegmentInsideTheSphereCrossesNothing) {
  // A light inside a glass ball, seen from inside it: no surface between.
  RayPacket<kLanes> r;
  for (int lane = 0; lane < kLanes; ++lane) {
    r.set(lane, {{0.1f * float(lane), 0, 0}, {0, 1, 0}});
    r.tMax[lane] = 0.5f;
  }
  EXPECT_TRUE(stdx::none_of(fast::sphereCrossed(r, {0, 0, 0}, 4.0f)));
  r.tMax = 3.0f;  // now each segment leaves the ball
  EXPECT_TRUE(stdx::all_of(fast::sphereCrossed(r, {0, 0, 0}, 4.0f)));
}

}  // namespace
}  // namespace paprsek
