// Analytic primitives and transformed shapes: exact hits, misses, tangents,
// rays from inside, range limits and non-unit directions.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "render/geometry/primitives.h"
#include "render/geometry/transformed.h"

#include "geometry_expect.h"

namespace paprsek {
namespace {

using namespace testing_support;

SpanList spansOf(const Solid& s, const Ray& r) {
  SpanList out;
  TraceCounters c;
  s.spans(r, out, c);
  return out;
}

std::optional<Hit> hit(const Shape& s, const Ray& r, float tMin = 0, float tMax = kInf) {
  TraceCounters c;
  return s.intersect(r, tMin, tMax, c);
}

bool occluded(const Shape& s, const Ray& r, float tMin = 0, float tMax = kInf) {
  TraceCounters c;
  return s.occluded(r, tMin, tMax, c);
}

// ---------------------------------------------------------------- Sphere

TEST(Sphere, HitFromOutsideHasKnownTNormalAndUv) {
  Sphere s({0, 0, 0}, 1, 7);
  auto h = hit(s, {{0, 0, -5}, {0, 0, 1}});
  ASSERT_TRUE(h);
  EXPECT_FLOAT_EQ(h->t, 4);
  EXPECT_VEC3_NEAR(h->normal, (Vec3{0, 0, -1}), kEps);
  EXPECT_UV_NEAR(h->uv, (Vec2{0.25f, 0.5f}), kEps);  // -z is a quarter turn from +x
  EXPECT_EQ(h->material, 7u);
  EXPECT_EQ(h->object, 0u);
}

TEST(Sphere, UvFollowsLongitudeAndLatitude) {
  Sphere s({0, 0, 0}, 1, 0);
  auto px = hit(s, {{5, 0, 0}, {-1, 0, 0}});
  auto pz = hit(s, {{0, 0, 5}, {0, 0, -1}});
  auto top = hit(s, {{0.001f, 5, 0}, {0, -1, 0}});
  auto bottom = hit(s, {{0.001f, -5, 0}, {0, 1, 0}});
  ASSERT_TRUE(px && pz && top && bottom);
  EXPECT_UV_NEAR(px->uv, (Vec2{0, 0.5f}), kEps);
  EXPECT_UV_NEAR(pz->uv, (Vec2{0.75f, 0.5f}), kEps);
  EXPECT_NEAR(top->uv.y, 1, 1e-3);
  EXPECT_NEAR(bottom->uv.y, 0, 1e-3);
}

TEST(Sphere, OffCentreSphere) {
  Sphere s({1, 2, 3}, 2, 0);
  auto h = hit(s, {{1, 2, -7}, {0, 0, 1}});
  ASSERT_TRUE(h);
  EXPECT_FLOAT_EQ(h->t, 8);
  EXPECT_VEC3_NEAR(h->normal, (Vec3{0, 0, -1}), kEps);
  Aabb b = s.bounds();
  EXPECT_EQ(b.lo, (Vec3{-1, 0, 1}));
  EXPECT_EQ(b.hi, (Vec3{3, 4, 5}));
}

TEST(Sphere, Miss) {
  Sphere s({0, 0, 0}, 1, 0);
  Ray r{{0, 2, -5}, {0, 0, 1}};
  EXPECT_FALSE(hit(s, r));
  EXPECT_FALSE(occluded(s, r));
  EXPECT_TRUE(spansOf(s, r).empty());
}

TEST(Sphere, TangentTouchesWithAZeroLengthSpan) {
  Sphere s({0, 0, 0}, 1, 0);
  Ray r{{1, 0, -5}, {0, 0, 1}};
  auto h = hit(s, r);
  ASSERT_TRUE(h);
  EXPECT_FLOAT_EQ(h->t, 5);
  EXPECT_VEC3_NEAR(h->normal, (Vec3{1, 0, 0}), kEps);
  EXPECT_TRUE(occluded(s, r));
  SpanList sp = spansOf(s, r);
  ASSERT_EQ(sp.size(), 1u);
  EXPECT_FLOAT_EQ(sp[0].enter.t, 5);
  EXPECT_FLOAT_EQ(sp[0].exit.t, 5);
}

TEST(Sphere, RayFromInsideGetsTheExit) {
  Sphere s({0, 0, 0}, 1, 0);
  Ray r{{0, 0, 0}, {0, 0, 1}};
  auto h = hit(s, r);
  ASSERT_TRUE(h);
  EXPECT_FLOAT_EQ(h->t, 1);
  EXPECT_VEC3_NEAR(h->normal, (Vec3{0, 0, 1}), kEps);  // outward
  SpanList sp = spansOf(s, r);
  ASSERT_EQ(sp.size(), 1u);
  EXPECT_FLOAT_EQ(sp[0].enter.t, -1);
  EXPECT_FLOAT_EQ(sp[0].exit.t, 1);
  EXPECT_VEC3_NEAR(sp[0].enter.normal, (Vec3{0, 0, -1}), kEps);
  EXPECT_VEC3_NEAR(sp[0].exit.normal, (Vec3{0, 0, 1}), kEps);
}

TEST(Sphere, HitsBehindTheOriginAreIgnored) {
  Sphere s({0, 0, 0}, 1, 0);
  Ray r{{0, 0, 5}, {0, 0, 1}};
  EXPECT_FALSE(hit(s, r));
  EXPECT_FALSE(occluded(s, r));
  SpanList sp = spansOf(s, r);  // the whole line still reports them
  ASSERT_EQ(sp.size(), 1u);
  EXPECT_FLOAT_EQ(sp[0].enter.t, -6);
  EXPECT_FLOAT_EQ(sp[0].exit.t, -4);
}

TEST(Sphere, RangeIsExclusiveAtBothEnds) {
  Sphere s({0, 0, 0}, 1, 0);
  Ray r{{0, 0, -5}, {0, 0, 1}};
  EXPECT_FALSE(hit(s, r, 0, 3.9f));
  EXPECT_FALSE(hit(s, r, 0, 4));  // t == tMax is outside
  EXPECT_FALSE(occluded(s, r, 0, 4));
  EXPECT_FLOAT_EQ(hit(s, r, 0, 4.5f)->t, 4);
  EXPECT_FLOAT_EQ(hit(s, r, 4, kInf)->t, 6);  // t == tMin is outside: the far side
  EXPECT_FALSE(hit(s, r, 6, kInf));
}

TEST(Sphere, NonUnitDirectionGivesTheSamePoint) {
  Sphere s({0, 0, 0}, 1, 0);
  Ray r{{0, 0, -5}, {0, 0, 2.5f}};
  auto h = hit(s, r);
  ASSERT_TRUE(h);
  EXPECT_FLOAT_EQ(h->t, 1.6f);
  EXPECT_VEC3_NEAR(r.at(h->t), (Vec3{0, 0, -1}), kEps);
  EXPECT_VEC3_NEAR(h->normal, (Vec3{0, 0, -1}), kEps);
  SpanList sp = spansOf(s, r);
  ASSERT_EQ(sp.size(), 1u);
  EXPECT_FLOAT_EQ(sp[0].exit.t, 2.4f);
}

TEST(Sphere, DirectIntersectAgreesWithSpans) {
  Sphere s({0.3f, -0.2f, 0.1f}, 1.3f, 0);
  std::mt19937 rng(1234);
  std::uniform_real_distribution<float> pos(-3, 3), dir(-2, 2), tmin(-1, 2);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    Ray r{{pos(rng), pos(rng), pos(rng)}, {dir(rng), dir(rng), dir(rng)}};
    if (i % 2) r.dir = (s.center() + Vec3{dir(rng), dir(rng), dir(rng)} * 0.7f - r.origin) * 0.6f;
    const float lo = tmin(rng);
    TraceCounters c;
    auto direct = s.intersect(r, lo, kInf, c);
    auto viaSpans = s.Solid::intersect(r, lo, kInf, c);
    ASSERT_EQ(direct.has_value(), viaSpans.has_value()) << i;
    EXPECT_EQ(s.occluded(r, lo, kInf, c), direct.has_value()) << i;
    if (!direct) continue;
    ++hits;
    EXPECT_EQ(direct->t, viaSpans->t) << i;
    EXPECT_EQ(direct->normal, viaSpans->normal) << i;
    EXPECT_NEAR(length(direct->normal), 1, 1e-5);
  }
  EXPECT_GT(hits, 600);  // the sample is not all misses
}

TEST(Sphere, EveryQueryCountsOneTest) {
  Sphere s({0, 0, 0}, 1, 0);
  Ray r{{0, 0, -5}, {0, 0, 1}};
  TraceCounters c;
  s.intersect(r, 0, kInf, c);
  s.occluded(r, 0, kInf, c);
  SpanList sp;
  s.spans(r, sp, c);
  EXPECT_EQ(c.intersectionTests, 3u);
}

// ----------------------------------------------------------------- Plane

TEST(Plane, HitHasKnownTNormalAndUv) {
  Plane p({0, 0, 0}, {0, 2, 0}, 3, Vec3{1, 0, 0});  // normal gets normalised
  auto h = hit(p, {{2, 5, 3}, {0, -1, 0}});
  ASSERT_TRUE(h);
  EXPECT_FLOAT_EQ(h->t, 5);
  EXPECT_EQ(h->normal, (Vec3{0, 1, 0}));
  // uAxis = +x, vAxis = normal x uAxis = -z.
  EXPECT_UV_NEAR(h->uv, (Vec2{2, -3}), kEps);
  EXPECT_EQ(h->material, 3u);
}

TEST(Plane, UvIsMeasuredFromThePointAlongTheProjectedAxis) {
  Plane p({1, 1, 1}, {0, 0, 1}, 0, Vec3{1, 0, 5});  // u axis projected onto the plane: +x
  auto h = hit(p, {{4, 3, 10}, {0, 0, -2}});
  ASSERT_TRUE(h);
  EXPECT_FLOAT_EQ(h->t, 4.5f);
  EXPECT_UV_NEAR(h->uv, (Vec2{3, 2}), kEps);  // vAxis = z x x = +y
}

TEST(Plane, DefaultTangentsAreOrthonormal) {
  Plane p({0, 0, 0}, {1, 2, 3}, 0);
  const Vec3 n = normalize(Vec3{1, 2, 3});
  auto atPoint = hit(p, {n * 5, -n});  // lands on the plane's point: uv (0, 0)
  ASSERT_TRUE(atPoint);
  EXPECT_NEAR(atPoint->t, 5, 1e-5);
  EXPECT_UV_NEAR(atPoint->uv, (Vec2{0, 0}), 1e-5);
  // uv is an isometry of the plane: distances carry over.
  Ray r{{5, 5, 5}, -n};
  auto h = hit(p, r);
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, dot(Vec3{5, 5, 5}, n), 1e-4);
  EXPECT_NEAR(std::hypot(h->uv.x, h->uv.y), length(r.at(h->t)), 1e-4);
}

TEST(Plane, ParallelBehindAndRangeMisses) {
  Plane p({0, 0, 0}, {0, 1, 0}, 0);
  EXPECT_FALSE(hit(p, {{0, 1, 0}, {1, 0, 0}}));    // parallel
  EXPECT_FALSE(hit(p, {{0, -1, 0}, {0, -1, 0}}));  // plane behind the origin
  EXPECT_FALSE(hit(p, {{0, 5, 0}, {0, -1, 0}}, 0, 5));
  EXPECT_TRUE(hit(p, {{0, -1, 0}, {0, 1, 0}}));  // from behind: hit too
}

TEST(Plane, HalfSpaceSpans) {
  Plane p({0, 0, 0}, {0, 1, 0}, 0);
  SpanList down = spansOf(p, {{0, 5, 0}, {0, -1, 0}});  // enters, stays inside
  ASSERT_EQ(down.size(), 1u);
  EXPECT_FLOAT_EQ(down[0].enter.t, 5);
  EXPECT_EQ(down[0].enter.normal, (Vec3{0, 1, 0}));
  EXPECT_EQ(down[0].exit.t, kInf);

  SpanList up = spansOf(p, {{0, -1, 0}, {0, 2, 0}});  // inside until it leaves
  ASSERT_EQ(up.size(), 1u);
  EXPECT_EQ(up[0].enter.t, -kInf);
  EXPECT_FLOAT_EQ(up[0].exit.t, 0.5f);
  EXPECT_EQ(up[0].exit.normal, (Vec3{0, 1, 0}));

  SpanList inside = spansOf(p, {{0, -1, 0}, {1, 0, 0}});
  ASSERT_EQ(inside.size(), 1u);
  EXPECT_EQ(inside[0].enter.t, -kInf);
  EXPECT_EQ(inside[0].exit.t, kInf);
  EXPECT_TRUE(spansOf(p, {{0, 1, 0}, {1, 0, 0}}).empty());  // parallel, in front
  EXPECT_TRUE(spansOf(p, {{0, 0, 0}, {1, 0, 0}}).empty());  // in the plane itself
}

TEST(Plane, IntersectAgreesWithSpans) {
  Plane p({0, 1, 0}, {0.3f, 1, -0.2f}, 0);
  for (Ray r :
       {Ray{{0, 5, 0}, {0.1f, -1, 0.2f}}, Ray{{0, -5, 0}, {0, 3, 0}}, Ray{{1, 2, 3}, {0, 1, 0}}}) {
    TraceCounters c;
    auto direct = p.intersect(r, 0, kInf, c);
    auto viaSpans = p.Solid::intersect(r, 0, kInf, c);
    ASSERT_EQ(direct.has_value(), viaSpans.has_value());
    if (direct) {
      EXPECT_EQ(direct->t, viaSpans->t);
    }
  }
  EXPECT_FALSE(p.bounds().isFinite());
}

TEST(Shapes, OnlyPlanesAndTrianglesMapTextureCoordinatesPlanarly) {
  // Their coordinates are affine over one plane, so perspective-correct
  // interpolation is exact between any two points (the adaptive grid).
  auto plane = std::make_shared<Plane>(Vec3{0, 1, 0}, Vec3{0, 1, 0}, 0);
  EXPECT_TRUE(plane->planarMapping());
  EXPECT_TRUE(transformShape(plane, Transform::translation({1, 2, 3}))->planarMapping());
  EXPECT_TRUE(Triangle({Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}}, 0).planarMapping());
  EXPECT_FALSE(Sphere({0, 0, 0}, 1, 0).planarMapping());
  EXPECT_FALSE(Box({0, 0, 0}, {1, 1, 1}, 0).planarMapping());  // six faces
}

// -------------------------------------------------------------- Triangle

TEST(Triangle, HitHasKnownTNormalAndBarycentricUv) {
  Triangle tri({Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}}, 5);
  auto h = hit(tri, {{0.25f, 0.5f, 1}, {0, 0, -1}});
  ASSERT_TRUE(h);
  EXPECT_FLOAT_EQ(h->t, 1);
  EXPECT_EQ(h->normal, (Vec3{0, 0, 1}));
  EXPECT_UV_NEAR(h->uv, (Vec2{0.25f, 0.5f}), kEps);  // default uvs: (u, v) = barycentrics
  EXPECT_EQ(h->material, 5u);
}

TEST(Triangle, InterpolatesGivenUvs) {
  Triangle tri({Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}}, 0,
               std::array<Vec2, 3>{Vec2{1, 1}, Vec2{3, 1}, Vec2{1, 5}});
  auto h = hit(tri, {{0.25f, 0.5f, 1}, {0, 0, -1}});
  ASSERT_TRUE(h);
  EXPECT_UV_NEAR(h->uv, (Vec2{1.5f, 3}), kEps);
}

TEST(Triangle, DoubleSidedKeepsItsOwnNormal) {
  Triangle tri({Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}}, 0);
  auto h = hit(tri, {{0.25f, 0.25f, -2}, {0, 0, 1}});
  ASSERT_TRUE(h);
  EXPECT_FLOAT_EQ(h->t, 2);
  EXPECT_EQ(h->normal, (Vec3{0, 0, 1}));
}

TEST(Triangle, MissesOutsideParallelBehindAndPastTMax) {
  Triangle tri({Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}}, 0);
  EXPECT_FALSE(hit(tri, {{0.75f, 0.75f, 1}, {0, 0, -1}}));  // u + v > 1
  EXPECT_FALSE(hit(tri, {{-0.1f, 0.5f, 1}, {0, 0, -1}}));
  EXPECT_FALSE(hit(tri, {{0.2f, 0.2f, 1}, {1, 0, 0}}));    // parallel
  EXPECT_FALSE(hit(tri, {{0.2f, 0.2f, -1}, {0, 0, -1}}));  // behind
  EXPECT_FALSE(hit(tri, {{0.2f, 0.2f, 1}, {0, 0, -1}}, 0, 1));
  EXPECT_FALSE(occluded(tri, {{0.2f, 0.2f, 1}, {0, 0, -1}}, 0, 0.5f));
  EXPECT_TRUE(occluded(tri, {{0.2f, 0.2f, 1}, {0, 0, -1}}, 0, 1.5f));
}

TEST(Triangle, EdgeIsInclusive) {
  Triangle tri({Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}}, 0);
  EXPECT_TRUE(hit(tri, {{0.5f, 0, 1}, {0, 0, -1}}));
  EXPECT_TRUE(hit(tri, {{0, 0, 1}, {0, 0, -1}}));
}

TEST(Triangle, NonUnitDirectionGivesTheSamePoint) {
  Triangle tri({Vec3{0, 0, 0}, Vec3{2, 0, 0}, Vec3{0, 2, 0}}, 0);
  Ray r{{0.5f, 0.5f, 3}, {0.5f, 0, -4}};
  auto h = hit(tri, r);
  ASSERT_TRUE(h);
  EXPECT_FLOAT_EQ(h->t, 0.75f);
  EXPECT_VEC3_NEAR(r.at(h->t), (Vec3{0.875f, 0.5f, 0}), kEps);
}

TEST(Triangle, BoundsAndCount) {
  Triangle tri({Vec3{0, 3, 0}, Vec3{1, 0, -2}, Vec3{0, 1, 4}}, 0);
  EXPECT_EQ(tri.bounds().lo, (Vec3{0, 0, -2}));
  EXPECT_EQ(tri.bounds().hi, (Vec3{1, 3, 4}));
  TraceCounters c;
  tri.intersect({{5, 5, 5}, {1, 0, 0}}, 0, kInf, c);
  tri.occluded({{5, 5, 5}, {1, 0, 0}}, 0, kInf, c);
  EXPECT_EQ(c.intersectionTests, 2u);
}

// ------------------------------------------------------------------- Box

TEST(Box, EntersAndLeavesThroughKnownFaces) {
  Box b({0, 0, 0}, {2, 4, 6}, 9);
  Ray r{{-5, 1, 1.5f}, {1, 0, 0}};
  SpanList sp = spansOf(b, r);
  ASSERT_EQ(sp.size(), 1u);
  EXPECT_FLOAT_EQ(sp[0].enter.t, 5);
  EXPECT_EQ(sp[0].enter.normal, (Vec3{-1, 0, 0}));
  EXPECT_UV_NEAR(sp[0].enter.uv, (Vec2{0.25f, 0.25f}), kEps);  // -x face: (z, y)
  EXPECT_FLOAT_EQ(sp[0].exit.t, 7);
  EXPECT_EQ(sp[0].exit.normal, (Vec3{1, 0, 0}));
  EXPECT_UV_NEAR(sp[0].exit.uv, (Vec2{0.75f, 0.25f}), kEps);  // +x face: u reversed
  EXPECT_EQ(sp[0].enter.material, 9u);
  auto h = hit(b, r);
  ASSERT_TRUE(h);
  EXPECT_FLOAT_EQ(h->t, 5);
}

TEST(Box, FaceUvs) {
  Box b({0, 0, 0}, {2, 4, 6}, 0);
  auto front = hit(b, {{0.5f, 1, 10}, {0, 0, -1}});  // +z face: (x, y)
  ASSERT_TRUE(front);
  EXPECT_FLOAT_EQ(front->t, 4);
  EXPECT_EQ(front->normal, (Vec3{0, 0, 1}));
  EXPECT_UV_NEAR(front->uv, (Vec2{0.25f, 0.25f}), kEps);
  auto back = hit(b, {{0.5f, 1, -10}, {0, 0, 1}});  // -z face: u reversed
  ASSERT_TRUE(back);
  EXPECT_EQ(back->normal, (Vec3{0, 0, -1}));
  EXPECT_UV_NEAR(back->uv, (Vec2{0.75f, 0.25f}), kEps);
  auto top = hit(b, {{0.5f, 10, 1.5f}, {0, -1, 0}});  // +y face: (x reversed, z)
  ASSERT_TRUE(top);
  EXPECT_FLOAT_EQ(top->t, 6);
  EXPECT_EQ(top->normal, (Vec3{0, 1, 0}));
  EXPECT_UV_NEAR(top->uv, (Vec2{0.75f, 0.25f}), kEps);
  auto bottom = hit(b, {{0.5f, -10, 1.5f}, {0, 1, 0}});
  ASSERT_TRUE(bottom);
  EXPECT_EQ(bottom->normal, (Vec3{0, -1, 0}));
  EXPECT_UV_NEAR(bottom->uv, (Vec2{0.25f, 0.25f}), kEps);
}

TEST(Box, MissesAndParallelOutside) {
  Box b({0, 0, 0}, {2, 4, 6}, 0);
  EXPECT_FALSE(hit(b, {{-5, 5, 1}, {1, 0, 0}}));  // parallel, above the slab
  EXPECT_FALSE(hit(b, {{-5, 1, 1}, {1, 2, 0}}));  // leaves y before reaching x
  EXPECT_TRUE(spansOf(b, {{-5, 5, 1}, {1, 0, 0}}).empty());
}

TEST(Box, TouchingAnEdgeIsAZeroLengthSpan) {
  Box b({0, 0, 0}, {2, 4, 6}, 0);
  SpanList sp = spansOf(b, {{-1, 1, 3}, {1, -1, 0}});  // through the edge x = y = 0
  ASSERT_EQ(sp.size(), 1u);
  EXPECT_FLOAT_EQ(sp[0].enter.t, 1);
  EXPECT_FLOAT_EQ(sp[0].exit.t, 1);
  SpanList along = spansOf(b, {{-5, 0, 0}, {1, 0, 0}});  // along an edge: closed box
  ASSERT_EQ(along.size(), 1u);
  EXPECT_FLOAT_EQ(along[0].enter.t, 5);
  EXPECT_FLOAT_EQ(along[0].exit.t, 7);
}

TEST(Box, RayFromInsideGetsTheExit) {
  Box b({0, 0, 0}, {2, 4, 6}, 0);
  Ray r{{1, 2, 3}, {0, 1, 0}};
  auto h = hit(b, r);
  ASSERT_TRUE(h);
  EXPECT_FLOAT_EQ(h->t, 2);
  EXPECT_EQ(h->normal, (Vec3{0, 1, 0}));
  SpanList sp = spansOf(b, r);
  ASSERT_EQ(sp.size(), 1u);
  EXPECT_FLOAT_EQ(sp[0].enter.t, -2);
}

TEST(Box, BehindRangeAndNonUnitDirection) {
  Box b({0, 0, 0}, {2, 4, 6}, 0);
  EXPECT_FALSE(hit(b, {{1, 2, 10}, {0, 0, 1}}));
  Ray r{{-5, 1, 1.5f}, {1, 0, 0}};
  EXPECT_FALSE(hit(b, r, 0, 5));
  EXPECT_FLOAT_EQ(hit(b, r, 0, 5.001f)->t, 5);
  EXPECT_FLOAT_EQ(hit(b, r, 5, kInf)->t, 7);
  Ray scaled{{-5, 1, 1.5f}, {2, 0, 0}};
  auto h = hit(b, scaled);
  ASSERT_TRUE(h);
  EXPECT_FLOAT_EQ(h->t, 2.5f);
  EXPECT_VEC3_NEAR(scaled.at(h->t), (Vec3{0, 1, 1.5f}), kEps);
  TraceCounters c;
  b.intersect(r, 0, kInf, c);
  EXPECT_EQ(c.intersectionTests, 1u);
}

TEST(Box, CornersInEitherOrder) {
  Box b({2, 4, 6}, {0, 0, 0}, 0);
  EXPECT_EQ(b.bounds().lo, (Vec3{0, 0, 0}));
  EXPECT_EQ(b.bounds().hi, (Vec3{2, 4, 6}));
}

// -------------------------------------------------------------- Cylinder

TEST(Cylinder, SideHitHasKnownTNormalAndUv) {
  Cylinder c({0, 0, 0}, {0, 2, 0}, 1, 4);
  auto h = hit(c, {{5, 1, 0}, {-1, 0, 0}});
  ASSERT_TRUE(h);
  EXPECT_FLOAT_EQ(h->t, 4);
  EXPECT_VEC3_NEAR(h->normal, (Vec3{1, 0, 0}), kEps);
  EXPECT_UV_NEAR(h->uv, (Vec2{0, 0.5f}), kEps);
  EXPECT_EQ(h->material, 4u);
  SpanList sp = spansOf(c, {{0, 1.5f, -5}, {0, 0, 1}});
  ASSERT_EQ(sp.size(), 1u);
  EXPECT_FLOAT_EQ(sp[0].enter.t, 4);
  EXPECT_VEC3_NEAR(sp[0].enter.normal, (Vec3{0, 0, -1}), kEps);
  EXPECT_UV_NEAR(sp[0].enter.uv, (Vec2{0.25f, 0.75f}), kEps);  // like the sphere's longitude
  EXPECT_FLOAT_EQ(sp[0].exit.t, 6);
  EXPECT_UV_NEAR(sp[0].exit.uv, (Vec2{0.75f, 0.75f}), kEps);
}

TEST(Cylinder, CapHits) {
  Cylinder c({0, 0, 0}, {0, 2, 0}, 1, 0);
  SpanList sp = spansOf(c, {{0.5f, 5, 0}, {0, -1, 0}});
  ASSERT_EQ(sp.size(), 1u);
  EXPECT_FLOAT_EQ(sp[0].enter.t, 3);
  EXPECT_VEC3_NEAR(sp[0].enter.normal, (Vec3{0, 1, 0}), kEps);
  EXPECT_UV_NEAR(sp[0].enter.uv, (Vec2{0.75f, 0.5f}), kEps);
  EXPECT_FLOAT_EQ(sp[0].exit.t, 5);
  EXPECT_VEC3_NEAR(sp[0].exit.normal, (Vec3{0, -1, 0}), kEps);
  // Oblique: in through the top cap at (0.5, 2, 0), out through the side
  // at (1, 1.5, 0).
  SpanList oblique = spansOf(c, {{0, 2.5f, 0}, {1, -1, 0}});
  ASSERT_EQ(oblique.size(), 1u);
  EXPECT_FLOAT_EQ(oblique[0].enter.t, 0.5f);
  EXPECT_VEC3_NEAR(oblique[0].enter.normal, (Vec3{0, 1, 0}), kEps);
  EXPECT_FLOAT_EQ(oblique[0].exit.t, 1);
  EXPECT_VEC3_NEAR(oblique[0].exit.normal, (Vec3{1, 0, 0}), kEps);
  // Through the rim only: cap and side intervals just touch.
  SpanList rim = spansOf(c, {{0, 3, 0}, {1, -1, 0}});
  ASSERT_EQ(rim.size(), 1u);
  EXPECT_FLOAT_EQ(rim[0].enter.t, 1);
  EXPECT_FLOAT_EQ(rim[0].exit.t, 1);
  EXPECT_TRUE(spansOf(c, {{0, 3.5f, 0}, {1, -1, 0}}).empty());  // passes above the rim
}

TEST(Cylinder, MissesAboveBesideAndParallel) {
  Cylinder c({0, 0, 0}, {0, 2, 0}, 1, 0);
  EXPECT_FALSE(hit(c, {{5, 1, 2}, {-1, 0, 0}}));
  EXPECT_FALSE(hit(c, {{5, 3, 0}, {-1, 0, 0}}));
  EXPECT_FALSE(hit(c, {{2, -5, 0}, {0, 1, 0}}));  // parallel to the axis, outside
}

TEST(Cylinder, TangentTouchesWithAZeroLengthSpan) {
  Cylinder c({0, 0, 0}, {0, 2, 0}, 1, 0);
  Ray r{{5, 1, 1}, {-1, 0, 0}};
  SpanList sp = spansOf(c, r);
  ASSERT_EQ(sp.size(), 1u);
  EXPECT_FLOAT_EQ(sp[0].enter.t, 5);
  EXPECT_FLOAT_EQ(sp[0].exit.t, 5);
  auto h = hit(c, r);
  ASSERT_TRUE(h);
  EXPECT_VEC3_NEAR(h->normal, (Vec3{0, 0, 1}), kEps);
}

TEST(Cylinder, RayFromInsideBehindAndRange) {
  Cylinder c({0, 0, 0}, {0, 2, 0}, 1, 0);
  Ray up{{0, 1, 0}, {0, 1, 0}};
  auto h = hit(c, up);
  ASSERT_TRUE(h);
  EXPECT_FLOAT_EQ(h->t, 1);
  EXPECT_VEC3_NEAR(h->normal, (Vec3{0, 1, 0}), kEps);
  EXPECT_FLOAT_EQ(spansOf(c, up)[0].enter.t, -1);
  EXPECT_FALSE(hit(c, {{0, 5, 0}, {0, 1, 0}}));
  Ray r{{5, 1, 0}, {-1, 0, 0}};
  EXPECT_FALSE(hit(c, r, 0, 4));
  EXPECT_FLOAT_EQ(hit(c, r, 4, kInf)->t, 6);
}

TEST(Cylinder, NonUnitDirectionAndArbitraryAxis) {
  Cylinder c({1, 1, 1}, {1, 1, 5}, 0.5f, 0);  // along +z
  Ray r{{1, -4, 3}, {0, 4, 0}};
  auto h = hit(c, r);
  ASSERT_TRUE(h);
  EXPECT_FLOAT_EQ(h->t, 1.125f);
  EXPECT_VEC3_NEAR(r.at(h->t), (Vec3{1, 0.5f, 3}), kEps);
  EXPECT_VEC3_NEAR(h->normal, (Vec3{0, -1, 0}), kEps);
  EXPECT_NEAR(h->uv.y, 0.5f, kEps);
}

TEST(Cylinder, Bounds) {
  Cylinder upright({0, 0, 0}, {0, 2, 0}, 1, 0);
  EXPECT_VEC3_NEAR(upright.bounds().lo, (Vec3{-1, 0, -1}), kEps);
  EXPECT_VEC3_NEAR(upright.bounds().hi, (Vec3{1, 2, 1}), kEps);
  Cylinder diagonal({0, 0, 0}, {1, 1, 0}, 1, 0);
  const float e = std::sqrt(0.5f);
  EXPECT_VEC3_NEAR(diagonal.bounds().lo, (Vec3{-e, -e, -1}), kEps);
  EXPECT_VEC3_NEAR(diagonal.bounds().hi, (Vec3{1 + e, 1 + e, 1}), kEps);
}

// ------------------------------------------------------------- Transform

TEST(Transformed, IdentityReturnsTheSameShape) {
  auto s = std::make_shared<Sphere>(Vec3{0, 0, 0}, 1, 0);
  EXPECT_EQ(transformShape(s, Transform{}).get(), s.get());
}

TEST(Transformed, RotatedScaledTranslatedBoxMatchesHandComputation) {
  // Object box [-1, 1]^3, rotated 45 degrees about z, then stretched x2
  // along x (so the faces shear and normals need the inverse transpose),
  // then moved by (10, 0, 0).
  auto box = std::make_shared<Box>(Vec3{-1, -1, -1}, Vec3{1, 1, 1}, 2);
  Transform m = Transform::rotation({0, 0, 1}, 45)
                    .then(Transform::scaling({2, 1, 1}))
                    .then(Transform::translation({10, 0, 0}));
  ShapePtr placed = transformShape(box, m);
  ASSERT_NE(placed->asSolid(), nullptr);

  // The object's +x face: centre (1, 0, 0) -> (10 + sqrt 2, sqrt 1/2, 0);
  // normal (1, 0, 0) -> rotated (1, 1, 0)/sqrt 2 -> by S^-T (1/2, 1, 0)
  // direction, i.e. (1, 2, 0)/sqrt 5. A ray along -x at y = 0.5 meets that
  // face where (10 - sqrt 2 - t) + 2 (0.5 - sqrt 1/2) = 0.
  const float s2 = std::sqrt(2.0f);
  Ray r{{20, 0.5f, 0}, {-1, 0, 0}};
  auto h = hit(*placed, r);
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 11 - 2 * s2, 1e-4);
  EXPECT_VEC3_NEAR(h->normal, normalize(Vec3{1, 2, 0}), 1e-5);
  EXPECT_EQ(h->material, 2u);

  // Along that normal onto the face centre, with a non-unit direction.
  const Vec3 n = normalize(Vec3{1, 2, 0});
  const Vec3 centre{10 + s2, 1 / s2, 0};
  Ray onto{centre + n * 5, n * -2};
  auto c = hit(*placed, onto);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->t, 2.5f, 1e-4);
  EXPECT_VEC3_NEAR(onto.at(c->t), centre, 1e-4);
  EXPECT_VEC3_NEAR(c->normal, n, 1e-5);
  EXPECT_TRUE(occluded(*placed, onto, 0, 2.6f));
  EXPECT_FALSE(occluded(*placed, onto, 0, 2.4f));

  // Spans carry the world-space normals too; the exit is the object's +y
  // face, whose normal (0, 1, 0) becomes (-1, 2, 0)/sqrt 5.
  SpanList sp = spansOf(*placed->asSolid(), r);
  ASSERT_EQ(sp.size(), 1u);
  EXPECT_EQ(sp[0].enter.t, h->t);
  EXPECT_VEC3_NEAR(sp[0].enter.normal, n, 1e-5);
  EXPECT_NEAR(sp[0].exit.t, 9 + 2 * s2, 1e-4);
  EXPECT_VEC3_NEAR(sp[0].exit.normal, normalize(Vec3{-1, 2, 0}), 1e-5);
}

TEST(Transformed, BoundsAreTheTransformedChildBounds) {
  auto box = std::make_shared<Box>(Vec3{-1, -1, -1}, Vec3{1, 1, 1}, 0);
  Transform m = Transform::scaling({2, 1, 0.5f})
                    .then(Transform::rotation({0, 0, 1}, 90))
                    .then(Transform::translation({10, 0, 0}));
  Aabb b = transformShape(box, m)->bounds();
  EXPECT_VEC3_NEAR(b.lo, (Vec3{9, -2, -0.5f}), 1e-5);
  EXPECT_VEC3_NEAR(b.hi, (Vec3{11, 2, 0.5f}), 1e-5);
  auto plane = std::make_shared<Plane>(Vec3{0, 0, 0}, Vec3{0, 1, 0}, 0);
  Aabb pb = transformShape(plane, Transform::rotation({1, 0, 0}, 30))->bounds();
  EXPECT_EQ(pb.lo, Aabb::infinite().lo);
  EXPECT_EQ(pb.hi, Aabb::infinite().hi);
}

TEST(Transformed, OpenShapesStayOpenAndNestedTransformsCompose) {
  auto tri = std::make_shared<Triangle>(
      std::array<Vec3, 3>{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}}, 0);
  ShapePtr once = transformShape(tri, Transform::translation({0, 0, 3}));
  EXPECT_EQ(once->asSolid(), nullptr);
  ShapePtr twice = transformShape(once, Transform::scaling({2, 2, 2}));
  auto h = hit(*twice, {{0.5f, 0.5f, 10}, {0, 0, -1}});
  ASSERT_TRUE(h);
  EXPECT_FLOAT_EQ(h->t, 4);  // the triangle now lies at z = 6
  EXPECT_VEC3_NEAR(h->normal, (Vec3{0, 0, 1}), kEps);
  // Undoing a transform gives the original shape back.
  EXPECT_EQ(transformShape(once, Transform::translation({0, 0, -3})).get(), tri.get());
}

TEST(Transformed, SphereScaledNonUniformlyHasEllipsoidNormals) {
  auto sphere = std::make_shared<Sphere>(Vec3{0, 0, 0}, 1, 0);
  ShapePtr ellipsoid = transformShape(sphere, Transform::scaling({2, 1, 1}));
  // The ellipsoid x^2/4 + y^2 = 1 at (sqrt 2, sqrt 1/2): gradient (x/4, y) ~ (1, 2).
  const float s2 = std::sqrt(2.0f);
  auto h = hit(*ellipsoid, {{s2, 5, 0}, {0, -1, 0}});
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 5 - 1 / s2, 1e-5);
  EXPECT_VEC3_NEAR(h->normal, normalize(Vec3{1, 2, 0}), 1e-5);
  TraceCounters c;
  ellipsoid->intersect({{s2, 5, 0}, {0, -1, 0}}, 0, kInf, c);
  EXPECT_EQ(c.intersectionTests, 1u);  // the wrapper is not a primitive test
}

TEST(Transformed, RejectsSingularTransformsAndNull) {
  auto sphere = std::make_shared<Sphere>(Vec3{0, 0, 0}, 1, 0);
  EXPECT_THROW(transformShape(sphere, Transform::scaling({1, 0, 1})), std::invalid_argument);
  EXPECT_THROW(transformShape(nullptr, Transform::translation({1, 0, 0})), std::invalid_argument);
}

}  // namespace
}  // namespace paprsek
