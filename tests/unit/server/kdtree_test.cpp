#include "render/accel/kdtree.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <vector>

#include "render/accel/kdtree_traverse.h"

namespace paprsek {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// The primitives of a test scene: bounds and a ray test giving the nearest
// t in [tMin, tMax].
struct Scene {
  std::vector<Aabb> boxes;
  std::function<bool(uint32_t, const Ray&, float, float, float&)> hit;
};

bool hitSphere(Vec3 c, float r, const Ray& ray, float tMin, float tMax, float& t) {
  const Vec3 oc = ray.origin - c;
  const float a = dot(ray.dir, ray.dir), b = dot(oc, ray.dir), k = dot(oc, oc) - r * r;
  const float disc = b * b - a * k;
  if (disc < 0) return false;
  const float s = std::sqrt(disc);
  for (float root : {(-b - s) / a, (-b + s) / a}) {
    if (root >= tMin && root <= tMax) return t = root, true;
  }
  return false;
}

bool hitTriangle(Vec3 v0, Vec3 v1, Vec3 v2, const Ray& ray, float tMin, float tMax, float& t) {
  const Vec3 e1 = v1 - v0, e2 = v2 - v0, p = cross(ray.dir, e2);
  const float det = dot(e1, p);
  if (det == 0) return false;
  const Vec3 s = ray.origin - v0, q = cross(s, e1);
  const float u = dot(s, p) / det, v = dot(ray.dir, q) / det, h = dot(e2, q) / det;
  if (!(u >= 0 && v >= 0 && u + v <= 1 && h >= tMin && h <= tMax)) return false;
  return t = h, true;
}

// Closed boxes as solids: the entry distance, or tMin from inside.
bool hitBox(const Aabb& box, const Ray& ray, float tMin, float tMax, float& t) {
  float t0 = tMin, t1 = tMax;
  if (!clipToBox(box, ray, t0, t1)) return false;
  return t = t0, true;
}

Vec3 randomIn(std::mt19937& rng, const Aabb& box) {
  std::uniform_real_distribution<float> u(0, 1);
  return box.lo + box.extent() * Vec3{u(rng), u(rng), u(rng)};
}

Vec3 randomDir(std::mt19937& rng) {
  std::normal_distribution<float> g;
  for (;;) {
    Vec3 d{g(rng), g(rng), g(rng)};
    if (dot(d, d) > 1e-6f) return normalize(d);
  }
}

Scene randomSpheres(int n, float radius, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> r(0.2f * radius, radius);
  auto centres = std::make_shared<std::vector<std::pair<Vec3, float>>>();
  Scene s;
  for (int i = 0; i < n; ++i) {
    const Vec3 c = randomIn(rng, {Vec3{-1}, Vec3{1}});
    const float rad = r(rng);
    centres->push_back({c, rad});
    s.boxes.push_back({c - Vec3{rad}, c + Vec3{rad}});
  }
  s.hit = [centres](uint32_t i, const Ray& ray, float tMin, float tMax, float& t) {
    return hitSphere((*centres)[i].first, (*centres)[i].second, ray, tMin, tMax, t);
  };
  return s;
}

Scene triangles(std::vector<std::array<Vec3, 3>> tris) {
  auto shared = std::make_shared<std::vector<std::array<Vec3, 3>>>(std::move(tris));
  Scene s;
  for (const auto& v : *shared) {
    Aabb b;
    for (Vec3 p : v) b.extend(p);
    s.boxes.push_back(b);
  }
  s.hit = [shared](uint32_t i, const Ray& ray, float tMin, float tMax, float& t) {
    const auto& v = (*shared)[i];
    return hitTriangle(v[0], v[1], v[2], ray, tMin, tMax, t);
  };
  return s;
}

Scene randomTriangles(int n, float size, uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<std::array<Vec3, 3>> tris;
  for (int i = 0; i < n; ++i) {
    const Vec3 c = randomIn(rng, {Vec3{-1}, Vec3{1}});
    tris.push_back(
        {c + randomDir(rng) * size, c + randomDir(rng) * size, c + randomDir(rng) * size});
  }
  return triangles(std::move(tris));
}

// Axis-aligned triangles (flat boxes) on a coarse grid, so that many lie in
// the same planes as each other and as the split planes.
Scene flatTriangles(int n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> cell(-4, 4), axisPick(0, 2);
  std::vector<std::array<Vec3, 3>> tris;
  for (int i = 0; i < n; ++i) {
    const int k = axisPick(rng);
    Vec3 a{float(cell(rng)), float(cell(rng)), float(cell(rng))};
    Vec3 b = a, c = a;
    b[(k + 1) % 3] += 1 + float(cell(rng) & 1);
    c[(k + 2) % 3] += 1 + float(cell(rng) & 1);
    tris.push_back({a, b, c});
  }
  return triangles(std::move(tris));
}

Scene gridBoxes(int n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> cell(-4, 4), size(0, 2);
  Scene s;
  for (int i = 0; i < n; ++i) {
    Vec3 lo{float(cell(rng)), float(cell(rng)), float(cell(rng))};
    s.boxes.push_back({lo, lo + Vec3{float(size(rng)), float(size(rng)), float(size(rng))}});
  }
  auto boxes = std::make_shared<std::vector<Aabb>>(s.boxes);
  s.hit = [boxes](uint32_t i, const Ray& ray, float tMin, float tMax, float& t) {
    return hitBox((*boxes)[i], ray, tMin, tMax, t);
  };
  return s;
}

struct Nearest {
  float t = kInf;
  int prim = -1;
};

Nearest bruteNearest(const Scene& s, const Ray& ray, float tMin, float tMax) {
  Nearest best;
  for (uint32_t i = 0; i < s.boxes.size(); ++i) {
    float t;
    if (s.hit(i, ray, tMin, tMax, t) && t < tMax) best = {t, int(i)}, tMax = t;
  }
  return best;
}

bool bruteAny(const Scene& s, const Ray& ray, float tMin, float tMax) {
  float t;
  for (uint32_t i = 0; i < s.boxes.size(); ++i)
    if (s.hit(i, ray, tMin, tMax, t)) return true;
  return false;
}

Nearest kdNearest(const KdTree& tree, const Scene& s, const Ray& ray, float tMin, float tMax,
                  KdTraversalStats* stats = nullptr) {
  Nearest best;
  auto leaf = [&](std::span<const uint32_t> refs, float& tFar) {
    for (uint32_t i : refs) {
      float t;
      if (s.hit(i, ray, tMin, tFar, t) && t < tFar) best = {t, int(i)}, tFar = t;
    }
    return false;
  };
  if (stats)
    kdTraverse(tree, ray, tMin, tMax, leaf, *stats);
  else
    kdTraverse(tree, ray, tMin, tMax, leaf);
  return best;
}

bool kdAny(const KdTree& tree, const Scene& s, const Ray& ray, float tMin, float tMax) {
  bool found = false;
  kdTraverse(tree, ray, tMin, tMax, [&](std::span<const uint32_t> refs, float& tFar) {
    float t;
    for (uint32_t i : refs)
      if (s.hit(i, ray, tMin, tFar, t)) return found = true;
    return false;
  });
  return found;
}

// Same distance; the same primitive unless another one is hit at exactly that t.
void expectSameNearest(const Scene& s, const KdTree& tree, const Ray& ray, float tMin, float tMax) {
  const Nearest want = bruteNearest(s, ray, tMin, tMax);
  const Nearest got = kdNearest(tree, s, ray, tMin, tMax);
  ASSERT_EQ(got.t, want.t) << "origin " << ray.origin.x << " " << ray.origin.y << " "
                           << ray.origin.z << " dir " << ray.dir.x << " " << ray.dir.y << " "
                           << ray.dir.z;
  if (got.prim != want.prim) {
    float t = kInf;
    ASSERT_TRUE(s.hit(uint32_t(got.prim), ray, tMin, tMax, t));
    EXPECT_EQ(t, want.t);
  }
  EXPECT_EQ(kdAny(tree, s, ray, tMin, tMax), bruteAny(s, ray, tMin, tMax));
}

// Rays from all around and inside the scene, towards random points in it.
Ray randomRay(std::mt19937& rng, const Aabb& bounds) {
  Aabb around{bounds.lo - bounds.extent(), bounds.hi + bounds.extent()};
  const Vec3 o = randomIn(rng, rng() % 3 == 0 ? bounds : around);
  const Vec3 target = randomIn(rng, bounds);
  Vec3 d = target - o;
  return {o, dot(d, d) > 0 ? normalize(d) : Vec3{0, 0, 1}};
}

// Directions with components exactly 0 and -0, from random origins.
Ray axisRay(std::mt19937& rng, const Aabb& bounds, bool onGrid) {
  Aabb around{bounds.lo - Vec3{1}, bounds.hi + Vec3{1}};
  Vec3 o = randomIn(rng, around);
  if (onGrid) o = {std::round(o.x), std::round(o.y), std::round(o.z)};
  const float sign[2] = {1.0f, -1.0f};
  Vec3 d{0.0f * sign[rng() & 1], 0.0f * sign[rng() & 1], 0.0f * sign[rng() & 1]};
  const int k = int(rng() % 3);
  d[k] = sign[rng() & 1];
  if (rng() % 2) d[(k + 1) % 3] = 0.6f * sign[rng() & 1], d[k] *= 0.8f;  // in an axis plane
  return {o, d};
}

void compareRandomRays(const Scene& s, const KdTree& tree, int count, uint32_t seed) {
  std::mt19937 rng(seed);
  for (int i = 0; i < count; ++i) {
    ASSERT_NO_FATAL_FAILURE(expectSameNearest(s, tree, randomRay(rng, tree.bounds()), 0, kInf));
  }
}

void compareAxisRays(const Scene& s, const KdTree& tree, int count, bool onGrid, uint32_t seed) {
  std::mt19937 rng(seed);
  for (int i = 0; i < count; ++i) {
    ASSERT_NO_FATAL_FAILURE(
        expectSameNearest(s, tree, axisRay(rng, tree.bounds(), onGrid), 0, kInf));
  }
}

// Walks the tree checking structure; returns the deepest leaf's depth.
int checkNode(const KdTree& tree, uint32_t index, const Aabb& box, int depth, size_t n,
              std::vector<int>& referenced) {
  const KdNode& node = tree.nodes()[index];
  if (node.isLeaf()) {
    EXPECT_LE(size_t(node.offset) + node.count(), tree.refs().size());
    for (uint32_t r : tree.refs().subspan(node.offset, node.count())) {
      EXPECT_LT(r, n);
      if (r >= n) continue;
      ++referenced[r];
    }
    return depth;
  }
  EXPECT_LT(node.children() + 1, tree.nodes().size());
  EXPECT_GT(node.children(), index);  // children after parents: no cycles
  EXPECT_GT(node.split, box.lo[node.axis()]);
  EXPECT_LT(node.split, box.hi[node.axis()]);
  Aabb below = box, above = box;
  below.hi[node.axis()] = above.lo[node.axis()] = node.split;
  return std::max(checkNode(tree, node.children(), below, depth + 1, n, referenced),
                  checkNode(tree, node.children() + 1, above, depth + 1, n, referenced));
}

void checkStructure(const KdTree& tree, std::span<const Aabb> boxes, int maxDepth) {
  ASSERT_FALSE(tree.empty());
  std::vector<int> referenced(boxes.size(), 0);
  const int depth = checkNode(tree, 0, tree.bounds(), 0, boxes.size(), referenced);
  EXPECT_EQ(depth, tree.depth());
  EXPECT_LE(depth, maxDepth);
  for (size_t i = 0; i < boxes.size(); ++i) EXPECT_GT(referenced[i], 0) << "primitive " << i;
}

// Whether the leaf holding point p lists primitive i. On a split plane
// either side may: boxes lying in or ending at a plane go to one side only.
bool listedAt(const KdTree& tree, uint32_t index, Vec3 p, uint32_t i) {
  const KdNode& n = tree.nodes()[index];
  if (n.isLeaf()) {
    auto refs = tree.refs().subspan(n.offset, n.count());
    return std::find(refs.begin(), refs.end(), i) != refs.end();
  }
  const float x = p[n.axis()];
  return (x <= n.split && listedAt(tree, n.children(), p, i)) ||
         (x >= n.split && listedAt(tree, n.children() + 1, p, i));
}

// Every leaf whose region contains a point of a primitive's box lists it.
void checkCoverage(const KdTree& tree, std::span<const Aabb> boxes, int samples, uint32_t seed) {
  std::mt19937 rng(seed);
  for (int s = 0; s < samples; ++s) {
    const uint32_t i = rng() % boxes.size();
    ASSERT_TRUE(listedAt(tree, 0, randomIn(rng, boxes[i]), i)) << "primitive " << i;
  }
}

int defaultDepthLimit(size_t n) {
  return std::min(KdTree::kMaxDepth, int(std::lround(8 + 1.3 * std::log2(double(n)))));
}

TEST(KdTree, EmptyTreeVisitsNothing) {
  const KdTree tree = KdTree::build({});
  EXPECT_TRUE(tree.empty());
  EXPECT_TRUE(tree.refs().empty());
  float tMax = kInf;
  int calls = 0;
  kdTraverse(tree, {{0, 0, 0}, {0, 0, 1}}, 0, tMax, [&](auto, float&) { return ++calls, false; });
  EXPECT_EQ(calls, 0);
  EXPECT_TRUE(KdTree::build(std::vector<Aabb>(3)).empty());  // only empty boxes
}

TEST(KdTree, OnePrimitiveIsOneLeaf) {
  const Aabb box{{-1, -1, -1}, {1, 1, 1}};
  const KdTree tree = KdTree::build(std::span(&box, 1));
  ASSERT_EQ(tree.nodes().size(), 1u);
  EXPECT_TRUE(tree.nodes()[0].isLeaf());
  ASSERT_EQ(tree.refs().size(), 1u);
  EXPECT_EQ(tree.refs()[0], 0u);
  EXPECT_EQ(tree.bounds().lo, box.lo);
  EXPECT_EQ(tree.bounds().hi, box.hi);
  float tMax = kInf;
  int calls = 0;
  kdTraverse(tree, {{0, 0, -5}, {0, 0, 1}}, 0, tMax, [&](auto refs, float&) {
    EXPECT_EQ(refs.size(), 1u);
    return ++calls, false;
  });
  EXPECT_EQ(calls, 1);
}

TEST(KdTree, SkipsEmptyAndNanBoxesButKeepsIndices) {
  std::vector<Aabb> boxes(5);
  boxes[3] = {{0, 0, 0}, {1, 1, 1}};
  boxes[1] = {Vec3{std::nanf("")}, Vec3{1}};
  const KdTree tree = KdTree::build(boxes);
  ASSERT_EQ(tree.refs().size(), 1u);
  EXPECT_EQ(tree.refs()[0], 3u);
}

TEST(KdTree, IdenticalBoxesMakeOneLeaf) {
  Scene s = randomSpheres(1, 0.5f, 1);
  s.boxes.assign(500, s.boxes[0]);
  s.hit = [one = s.hit](uint32_t, const Ray& ray, float tMin, float tMax, float& t) {
    return one(0, ray, tMin, tMax, t);
  };
  const KdTree tree = KdTree::build(s.boxes);
  ASSERT_EQ(tree.nodes().size(), 1u);  // no plane separates anything
  EXPECT_EQ(tree.refs().size(), 500u);
  compareRandomRays(s, tree, 200, 2);
}

TEST(KdTree, MatchesBruteForceOnRandomSpheres) {
  const Scene s = randomSpheres(3000, 0.05f, 3);
  const KdTree tree = KdTree::build(s.boxes);
  checkStructure(tree, s.boxes, defaultDepthLimit(s.boxes.size()));
  checkCoverage(tree, s.boxes, 3000, 4);
  compareRandomRays(s, tree, 5000, 5);
}

TEST(KdTree, MatchesBruteForceOnLargeOverlappingSpheres) {
  // Big spheres straddle many planes: hits beyond a leaf must not end the walk.
  Scene s = randomSpheres(400, 0.4f, 6);
  const KdTree tree = KdTree::build(s.boxes);
  checkStructure(tree, s.boxes, defaultDepthLimit(s.boxes.size()));
  checkCoverage(tree, s.boxes, 3000, 7);
  compareRandomRays(s, tree, 4000, 8);
}

TEST(KdTree, MatchesBruteForceOnRandomTriangles) {
  const Scene s = randomTriangles(3000, 0.08f, 9);
  const KdTree tree = KdTree::build(s.boxes);
  checkStructure(tree, s.boxes, defaultDepthLimit(s.boxes.size()));
  checkCoverage(tree, s.boxes, 3000, 10);
  compareRandomRays(s, tree, 5000, 11);
  compareAxisRays(s, tree, 3000, false, 12);
}

TEST(KdTree, FlatBoxesOfAxisAlignedTriangles) {
  const Scene s = flatTriangles(1500, 13);
  const KdTree tree = KdTree::build(s.boxes);
  checkStructure(tree, s.boxes, defaultDepthLimit(s.boxes.size()));
  checkCoverage(tree, s.boxes, 3000, 14);
  EXPECT_GT(tree.nodes().size(), 100u);  // planar boxes still get separated
  compareRandomRays(s, tree, 4000, 15);
  compareAxisRays(s, tree, 4000, false, 16);
  compareAxisRays(s, tree, 4000, true, 17);  // origins on the planes of the triangles
}

TEST(KdTree, AllBoxesInOnePlane) {
  std::vector<std::array<Vec3, 3>> tris;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j)
      tris.push_back(
          {Vec3{float(i), float(j), 2}, Vec3{i + 1.0f, float(j), 2}, Vec3{float(i), j + 1.0f, 2}});
  const Scene s = triangles(std::move(tris));
  const KdTree tree = KdTree::build(s.boxes);
  EXPECT_EQ(tree.bounds().lo.z, tree.bounds().hi.z);
  checkStructure(tree, s.boxes, defaultDepthLimit(s.boxes.size()));
  EXPECT_GT(tree.nodes().size(), 100u);
  compareRandomRays(s, tree, 3000, 18);
  compareAxisRays(s, tree, 2000, true, 19);
}

TEST(KdTree, RaysLyingInSplitPlanes) {
  // Closed boxes on an integer grid: axis-parallel rays along shared faces
  // hit boxes on both sides of a plane and must find the nearer one.
  const Scene s = gridBoxes(800, 20);
  const KdTree tree = KdTree::build(s.boxes);
  checkStructure(tree, s.boxes, defaultDepthLimit(s.boxes.size()));
  compareAxisRays(s, tree, 6000, true, 21);
  compareRandomRays(s, tree, 2000, 22);
}

TEST(KdTree, HitBeyondTheLeafDoesNotEndTheWalk) {
  // A slanted triangle spans the whole scene in x; the ray meets it first in
  // the leaf where it enters, at x = 9, but a small triangle at x = 5 is nearer.
  std::vector<std::array<Vec3, 3>> tris = {
      {Vec3{0, -5, -5}, Vec3{0, 5, -5}, Vec3{10, 0, 5}},
      {Vec3{5, -0.5f, 3.5f}, Vec3{5, 0.5f, 3.5f}, Vec3{5, 0, 4.5f}}};
  for (int i = 0; i < 200; ++i) {  // clutter around the ray, so that x gets split often
    const float x = 0.05f * float(i);
    for (float dy : {-0.1f, 0.1f})
      for (float dz : {-0.1f, 0.1f})
        tris.push_back(
            {Vec3{x, dy, 4 + dz}, Vec3{x + 0.04f, dy, 4 + dz}, Vec3{x, dy * 1.2f, 4 + dz * 1.2f}});
  }
  const Scene s = triangles(std::move(tris));
  const KdTree tree = KdTree::build(s.boxes);
  ASSERT_GT(tree.nodes().size(), 20u);
  const Ray ray{{-1, 0, 4}, {1, 0, 0}};
  const Nearest got = kdNearest(tree, s, ray, 0, kInf);
  EXPECT_EQ(got.prim, 1);
  EXPECT_FLOAT_EQ(got.t, 6);
  expectSameNearest(s, tree, ray, 0, kInf);
}

TEST(KdTree, RaysStartingInsideAndShortTMax) {
  const Scene s = randomSpheres(2000, 0.06f, 23);
  const KdTree tree = KdTree::build(s.boxes);
  std::mt19937 rng(24);
  std::uniform_real_distribution<float> u(0, 1);
  for (int i = 0; i < 3000; ++i) {
    const Ray ray{randomIn(rng, tree.bounds()), randomDir(rng)};
    const float tMin = u(rng) < 0.5f ? 0.0f : 0.1f * u(rng);
    const float nearest = bruteNearest(s, ray, tMin, kInf).t;
    // Cut short before, at and after the nearest hit, and far beyond.
    for (float tMax : {nearest * 0.5f, nearest, nearest * 1.5f, 0.3f * u(rng), kInf}) {
      if (std::isnan(tMax) || tMax < tMin) continue;
      ASSERT_NO_FATAL_FAILURE(expectSameNearest(s, tree, ray, tMin, tMax));
    }
  }
}

TEST(KdTree, RaysMissingTheBoundsVisitNoLeaf) {
  const Scene s = randomSpheres(500, 0.05f, 25);
  const KdTree tree = KdTree::build(s.boxes);
  const Ray rays[] = {{{5, 5, 5}, {1, 0, 0}},       // beside, going away
                      {{5, 0, 0}, {1, 0, 0}},       // in front, going away
                      {{-5, 3, 0}, {1, 0, 0}},      // parallel, above the box
                      {{0, 0, -5}, {0, -0.0f, 1}},  // through, but cut short below
                      {{-5, -5, 0}, normalize(Vec3{1, -1, 0})}};
  for (const Ray& ray : rays) {
    float tMax = &ray == &rays[3] ? 1.0f : kInf;
    int calls = 0;
    kdTraverse(tree, ray, 0, tMax, [&](auto, float&) { return ++calls, false; });
    EXPECT_EQ(calls, 0);
  }
}

// Region of every non-empty leaf, by its offset into refs() (unique for those).
void leafRegions(const KdTree& tree, uint32_t index, const Aabb& box,
                 std::map<uint32_t, Aabb>& out) {
  const KdNode& n = tree.nodes()[index];
  if (n.isLeaf()) {
    if (n.count() > 0) out[n.offset] = box;
    return;
  }
  Aabb below = box, above = box;
  below.hi[n.axis()] = above.lo[n.axis()] = n.split;
  leafRegions(tree, n.children(), below, out);
  leafRegions(tree, n.children() + 1, above, out);
}

TEST(KdTree, LeavesComeFrontToBack) {
  const Scene s = randomSpheres(2000, 0.05f, 26);
  const KdTree tree = KdTree::build(s.boxes);
  std::map<uint32_t, Aabb> regions;
  leafRegions(tree, 0, tree.bounds(), regions);
  std::mt19937 rng(27);
  for (int i = 0; i < 1000; ++i) {
    const Ray ray = randomRay(rng, tree.bounds());
    float tMax = kInf, last = -kInf;
    kdTraverse(tree, ray, 0, tMax, [&](std::span<const uint32_t> refs, float&) {
      if (refs.empty()) return false;
      const Aabb& region = regions.at(uint32_t(refs.data() - tree.refs().data()));
      float t0 = 0, t1 = kInf;
      EXPECT_TRUE(clipToBox(region, ray, t0, t1));
      EXPECT_GE(t0, last - 1e-5f);
      last = t0;
      return false;
    });
  }
}

TEST(KdTree, AnyHitStopsAtOnce) {
  const Scene s = randomSpheres(2000, 0.05f, 28);
  const KdTree tree = KdTree::build(s.boxes);
  float tMax = kInf;
  int calls = 0;
  kdTraverse(tree, {{0, 0, -5}, {0, 0, 1}}, 0, tMax, [&](auto refs, float&) {
    ++calls;
    return !refs.empty();
  });
  EXPECT_GE(calls, 1);
  int leaves = 0;
  tMax = kInf;
  kdTraverse(tree, {{0, 0, -5}, {0, 0, 1}}, 0, tMax, [&](auto, float&) { return ++leaves, false; });
  EXPECT_LT(calls, leaves);
}

TEST(KdTree, DepthOptionIsRespected) {
  const Scene s = randomSpheres(5000, 0.02f, 29);
  KdOptions o;
  o.maxDepth = 5;
  const KdTree shallow = KdTree::build(s.boxes, o);
  checkStructure(shallow, s.boxes, 5);
  EXPECT_EQ(shallow.depth(), 5);
  compareRandomRays(s, shallow, 500, 30);
  o.maxDepth = 1000;  // capped
  const KdTree deep = KdTree::build(s.boxes, o);
  checkStructure(deep, s.boxes, KdTree::kMaxDepth);
}

TEST(KdTree, LeafSizeOptionIsRespected) {
  const Scene s = randomSpheres(64, 0.01f, 31);
  KdOptions o;
  o.maxLeafSize = 64;
  EXPECT_EQ(KdTree::build(s.boxes, o).nodes().size(), 1u);
  o.maxLeafSize = 1;
  EXPECT_GT(KdTree::build(s.boxes, o).nodes().size(), 1u);
}

TEST(KdTree, SahVisitsFewLeavesOnTenThousandSpheres) {
  const Scene s = randomSpheres(10000, 0.02f, 32);
  const KdTree tree = KdTree::build(s.boxes);
  checkStructure(tree, s.boxes, defaultDepthLimit(s.boxes.size()));
  std::mt19937 rng(33);
  KdTraversalStats stats;
  const int rays = 2000;
  uint64_t tests = 0;
  for (int i = 0; i < rays; ++i) {
    const Ray ray = randomRay(rng, tree.bounds());
    kdNearest(tree, s, ray, 0, kInf, &stats);
    float tMax = kInf;
    kdTraverse(tree, ray, 0, tMax, [&](std::span<const uint32_t> refs, float& tFar) {
      for (uint32_t r : refs) {
        float t;
        ++tests;
        if (s.hit(r, ray, 0, tFar, t) && t < tFar) tFar = t;
      }
      return false;
    });
  }
  const double leaves = double(stats.leaves) / rays, perRay = double(tests) / rays;
  EXPECT_LT(leaves, 60.0) << "leaves per ray";
  EXPECT_LT(perRay, 100.0) << "primitive tests per ray, of 10000";
  EXPECT_LT(double(stats.nodes) / rays, 200.0) << "inner nodes per ray";
}

}  // namespace
}  // namespace paprsek
