// The wide BVH against the binary one it collapses, and its interval
// packet walk and single-ray walk against brute force on random spheres.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "render/accel/wide_bvh.h"
#include "render/accel/wide_traverse.h"
#include "render/accel/wide_traverse_ray.h"
#include "render/fast/ray_packet.h"

namespace paprsek {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr int kLanes = 16;

struct Spheres {
  std::vector<Vec3> centers;
  std::vector<float> radii;
  std::vector<Aabb> boxes;
};

Spheres randomSpheres(int count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> pos(-10, 10), rad(0.05f, 0.6f);
  Spheres s;
  for (int i = 0; i < count; ++i) {
    Vec3 c{pos(rng), pos(rng), pos(rng)};
    float r = rad(rng);
    s.centers.push_back(c);
    s.radii.push_back(r);
    s.boxes.push_back({c - Vec3{r}, c + Vec3{r}});
  }
  return s;
}

/// Nearest root in (tMin, tMax), or +inf.
float sphereT(Vec3 c, float r, const Ray& ray, float tMin, float tMax) {
  const Vec3 oc = ray.origin - c;
  const float b = dot(oc, ray.dir), k = dot(oc, oc) - r * r, disc = b * b - k;
  if (disc < 0) return kInf;
  const float s = std::sqrt(disc);
  for (float t : {-b - s, -b + s})
    if (t > tMin && t < tMax) return t;
  return kInf;
}

float bruteForce(const Spheres& s, const Ray& ray) {
  float best = kInf;
  for (size_t i = 0; i < s.centers.size(); ++i)
    best = std::min(best, sphereT(s.centers[i], s.radii[i], ray, 0, best));
  return best;
}

void collectSlots(const WideBvh& w, uint32_t node, std::vector<int>& seen, int& leaves) {
  const WideNode& n = w.nodes()[node];
  ASSERT_GE(n.used, 1u);
  ASSERT_LE(n.used, uint32_t(WideNode::kWidth));
  for (uint32_t k = 0; k < n.used; ++k) {
    if (n.count[k] == 0) {
      collectSlots(w, n.child[k], seen, leaves);
      continue;
    }
    ++leaves;
    for (uint32_t s = n.child[k]; s < n.child[k] + n.count[k]; ++s) ++seen[s];
  }
}

TEST(WideBvh, KeepsEverySlotOnceAndBoxesHoldTheirPrimitives) {
  Spheres s = randomSpheres(3000, 1);
  Bvh bvh = Bvh::build(s.boxes);
  WideBvh wide = WideBvh::collapse(bvh);
  ASSERT_FALSE(wide.empty());
  EXPECT_LT(wide.nodes().size(), bvh.nodes().size() / 4);  // about 7 binary nodes per wide one
  EXPECT_LE(wide.depth(), bvh.depth());
  std::vector<int> seen(s.boxes.size(), 0);
  int leaves = 0;
  collectSlots(wide, 0, seen, leaves);
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int n) { return n == 1; }));
  // The walks visit the slots an interval enters, not the first `used`:
  // the others must hold boxes that every interval misses.
  for (const WideNode& n : wide.nodes())
    for (int k = int(n.used); k < WideNode::kWidth; ++k) {
      const Aabb box = n.box(k);
      EXPECT_TRUE(box.lo.x > box.hi.x && box.lo.y > box.hi.y && box.lo.z > box.hi.z);
    }
  for (const WideNode& n : wide.nodes())
    for (uint32_t k = 0; k < n.used; ++k) {
      if (n.count[k] == 0) continue;
      const Aabb box = n.box(int(k));
      for (uint32_t slot = n.child[k]; slot < n.child[k] + n.count[k]; ++slot) {
        const Aabb& p = s.boxes[wide.order()[slot]];
        EXPECT_TRUE(box.lo.x <= p.lo.x && box.lo.y <= p.lo.y && box.lo.z <= p.lo.z);
        EXPECT_TRUE(box.hi.x >= p.hi.x && box.hi.y >= p.hi.y && box.hi.z >= p.hi.z);
      }
    }
}

TEST(WideBvh, EmptyAndSinglePrimitive) {
  EXPECT_TRUE(WideBvh::collapse(Bvh{}).empty());
  Spheres s = randomSpheres(1, 2);
  WideBvh one = WideBvh::collapse(Bvh::build(s.boxes));
  ASSERT_EQ(one.nodes().size(), 1u);
  EXPECT_EQ(one.nodes()[0].used, 1u);
  EXPECT_EQ(one.nodes()[0].count[0], 1u);
}

/// Packet of rays from `origin` (jittered by `spread`) through a small
/// patch of directions around `dir`.
RayPacket<kLanes> packet(std::mt19937& rng, Vec3 origin, Vec3 dir, float spread) {
  std::uniform_real_distribution<float> u(-1, 1);
  RayPacket<kLanes> p;
  for (int lane = 0; lane < kLanes; ++lane) {
    Vec3 o = origin + Vec3{u(rng), u(rng), u(rng)} * spread;
    p.set(lane, {o, normalize(dir + Vec3{u(rng), u(rng), u(rng)} * 0.05f)});
  }
  return p;
}

SlabPacket<kLanes> slabs(const RayPacket<kLanes>& r) {
  return {r.ox, r.oy, r.oz, 1.0f / r.dx, 1.0f / r.dy, 1.0f / r.dz, {}};
}

/// The walk's nearest hits per lane, and how many leaves it visited.
int walk(const Spheres& s, const WideBvh& wide, RayPacket<kLanes>& r, vmask<kLanes> active,
         bool& coherent) {
  PacketInterval f;
  const SlabPacket<kLanes> p = slabs(r);
  coherent = packetInterval(p, r.tMin, active, f);
  if (!coherent) return 0;
  int leaves = 0;
  wideTraversePacket(wide, p, f, r.tMin, r.tMax, active, [&](LeafSlots slots, vmask<kLanes> reach) {
    ++leaves;
    for (int lane = 0; lane < kLanes; ++lane) {
      if (!reach[lane]) continue;
      for (uint32_t slot : slots) {
        const uint32_t i = wide.order()[slot];
        r.tMax[lane] = std::min(float(r.tMax[lane]), sphereT(s.centers[i], s.radii[i], r.ray(lane),
                                                             r.tMin[lane], r.tMax[lane]));
      }
    }
    return vmask<kLanes>(false);
  });
  return leaves;
}

void checkAgainstBruteForce(float originSpread) {
  Spheres s = randomSpheres(4000, 3);
  WideBvh wide = WideBvh::collapse(Bvh::build(s.boxes));
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(-1, 1);
  int lanes = 0, hits = 0, mismatches = 0, leaves = 0;
  for (int i = 0; i < 200; ++i) {
    // From a corner region towards the spheres: every direction keeps its
    // signs, as the interval walk needs.
    Vec3 origin{20 + u(rng) * 5, 20 + u(rng) * 5, 25};
    Vec3 target{u(rng) * 8, u(rng) * 8, u(rng) * 8};
    RayPacket<kLanes> r = packet(rng, origin, normalize(target - origin), originSpread);
    vmask<kLanes> active(true);
    for (int lane = 3; lane < kLanes; lane += 5) active[lane] = false;
    bool coherent = false;
    leaves += walk(s, wide, r, active, coherent);
    ASSERT_TRUE(coherent);
    for (int lane = 0; lane < kLanes; ++lane) {
      if (!active[lane]) {
        EXPECT_EQ(r.tMax[lane], kInf);
        continue;
      }
      const float expected = bruteForce(s, r.ray(lane));
      ++lanes, hits += expected < kInf;
      mismatches += !(expected == r.tMax[lane]);
    }
  }
  EXPECT_EQ(mismatches, 0) << "of " << lanes << " lanes";
  EXPECT_GT(hits, lanes / 4);                         // the test does exercise hits
  EXPECT_LT(leaves, 200 * int(s.boxes.size()) / 20);  // and culls most leaves
}

TEST(WidePacketWalk, CommonOriginMatchesBruteForce) { checkAgainstBruteForce(0); }

TEST(WidePacketWalk, SpreadOriginsMatchBruteForce) { checkAgainstBruteForce(0.5f); }

TEST(WidePacketWalk, DirectionsOfMixedSignHaveNoInterval) {
  RayPacket<kLanes> r;
  for (int lane = 0; lane < kLanes; ++lane)
    r.set(lane, {{0, 0, 0}, normalize(Vec3{lane % 2 ? 1.0f : -1.0f, 0.2f, 1})});
  PacketInterval f;
  EXPECT_FALSE(packetInterval(slabs(r), r.tMin, vmask<kLanes>(true), f));
  // One lane alone has an interval.
  vmask<kLanes> one(false);
  one[3] = true;
  EXPECT_TRUE(packetInterval(slabs(r), r.tMin, one, f));
  EXPECT_EQ(f.originSpread, 0.0f);
}

TEST(WidePacketWalk, AnyHitLanesRetire) {
  Spheres s = randomSpheres(2000, 5);
  WideBvh wide = WideBvh::collapse(Bvh::build(s.boxes));
  std::mt19937 rng(6);
  RayPacket<kLanes> r = packet(rng, {20, 20, 30}, normalize(Vec3{-20, -20, -30}), 0.2f);
  const vmask<kLanes> all(true);
  PacketInterval f;
  const SlabPacket<kLanes> p = slabs(r);
  ASSERT_TRUE(packetInterval(p, r.tMin, all, f));
  int calls = 0;
  // Every lane finishes at its first leaf: the walk ends after one call.
  wideTraversePacket(wide, p, f, r.tMin, r.tMax, all,
                     [&](LeafSlots, vmask<kLanes>) { return ++calls, all; });
  EXPECT_EQ(calls, 1);
}

}  // namespace
}  // namespace paprsek

namespace paprsek {
namespace {

/// The single-ray walk's nearest hit and the leaves it visited.
float walkRay(const Spheres& s, const WideBvh& wide, const Ray& ray, int& leaves) {
  float tMax = kInf;
  wideTraverseRay(wide, ray, 0, tMax, [&](LeafSlots slots, float& limit) {
    ++leaves;
    for (uint32_t slot : slots) {
      const uint32_t i = wide.order()[slot];
      limit = std::min(limit, sphereT(s.centers[i], s.radii[i], ray, 0, limit));
    }
    return false;
  });
  return tMax;
}

TEST(WideRayWalk, MatchesBruteForceInEveryDirection) {
  Spheres s = randomSpheres(4000, 5);
  WideBvh wide = WideBvh::collapse(Bvh::build(s.boxes));
  std::mt19937 rng(6);
  std::uniform_real_distribution<float> u(-1, 1);
  int rays = 0, hits = 0, mismatches = 0, leaves = 0;
  for (int i = 0; i < 3000; ++i) {
    Vec3 origin{u(rng) * 12, u(rng) * 12, u(rng) * 12};
    Vec3 dir{u(rng), u(rng), u(rng)};
    // Rays parallel to one or two axes, with +0 or -0 there: their
    // reciprocals are +-inf, and 0 * inf must not lose a box.
    if (i % 7 == 0) dir.x = i % 2 ? 0.0f : -0.0f;
    if (i % 11 == 0) dir.y = i % 3 ? 0.0f : -0.0f;
    if (dir.x == 0 && dir.y == 0 && dir.z == 0) dir.z = 1;
    const Ray ray{origin, normalize(dir)};
    const float expected = bruteForce(s, ray);
    ++rays, hits += expected < kInf;
    mismatches += !(walkRay(s, wide, ray, leaves) == expected);
  }
  EXPECT_EQ(mismatches, 0) << "of " << rays << " rays";
  EXPECT_GT(hits, rays / 4);
  EXPECT_LT(leaves, rays * int(s.boxes.size()) / 50);
}

TEST(WideRayWalk, ARayInTheFaceOfABoxReachesIt) {
  // Along the scene's lowest face in z (the slab tested last): z - lo.z is
  // 0 and 1 / dir.z infinite for every box on that face, whose slab test
  // then meets 0 * inf.
  Spheres s = randomSpheres(500, 8);
  WideBvh wide = WideBvh::collapse(Bvh::build(s.boxes));
  size_t low = 0;
  for (size_t i = 0; i < s.boxes.size(); ++i)
    if (s.boxes[i].lo.z < s.boxes[low].lo.z) low = i;
  const Ray ray{{-50, s.centers[low].y, s.boxes[low].lo.z}, {1, 0, 0}};
  bool reached = false;
  float tMax = kInf;
  wideTraverseRay(wide, ray, 0, tMax, [&](LeafSlots slots, float&) {
    for (uint32_t slot : slots) reached |= wide.order()[slot] == low;
    return false;
  });
  EXPECT_TRUE(reached);
}

TEST(WideRayWalk, StopsWhenTheLeafSaysSo) {
  Spheres s = randomSpheres(500, 7);
  WideBvh wide = WideBvh::collapse(Bvh::build(s.boxes));
  const Ray ray{{-20, 0, 0}, {1, 0, 0}};
  int leaves = 0;
  float tMax = kInf;
  wideTraverseRay(wide, ray, 0, tMax, [&](LeafSlots, float&) {
    ++leaves;
    return true;
  });
  EXPECT_EQ(leaves, 1);
}

}  // namespace
}  // namespace paprsek
