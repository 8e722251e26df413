// Constructive solid geometry (thesis 2.6): span combination and CSG solids.

#include "render/geometry/csg.h"

#include <gtest/gtest.h>

#include <limits>

#include "render/geometry/transformed.h"

#include "geometry_expect.h"

namespace paprsek {
namespace {

using namespace testing_support;

/// Span ends as (enter, exit) pairs, for whole-list comparisons.
std::vector<std::pair<float, float>> ends(const SpanList& spans) {
  std::vector<std::pair<float, float>> out;
  for (const Span& s : spans) out.emplace_back(s.enter.t, s.exit.t);
  return out;
}

using Ends = std::vector<std::pair<float, float>>;

SpanList spansOf(const Shape& s, const Ray& r) {
  SpanList out;
  TraceCounters c;
  s.asSolid()->spans(r, out, c);
  return out;
}

std::optional<Hit> hit(const Shape& s, const Ray& r, float tMin = 0, float tMax = kInf) {
  TraceCounters c;
  return s.intersect(r, tMin, tMax, c);
}

/// A span list from (enter, exit) pairs; normals -x on entry, +x on exit,
/// as for a ray along +x.
SpanList make(const Ends& e) {
  SpanList out;
  for (auto [a, b] : e) out.push_back({Hit{a, {-1, 0, 0}, {}, 1, 0}, Hit{b, {1, 0, 0}, {}, 1, 0}});
  return out;
}

// Unit spheres at x = 0 and x = 1, seen by a ray along +x from x = -5:
// A = [4, 6], B = [5, 7].
class TwoSpheres : public ::testing::Test {
 protected:
  ShapePtr a = std::make_shared<Sphere>(Vec3{0, 0, 0}, 1, 1);
  ShapePtr b = std::make_shared<Sphere>(Vec3{1, 0, 0}, 1, 2);
  Ray ray{{-5, 0, 0}, {1, 0, 0}};
};

TEST_F(TwoSpheres, Union) {
  Csg u(CsgOp::Union, a, b);
  SpanList sp = spansOf(u, ray);
  EXPECT_EQ(ends(sp), (Ends{{4, 7}}));
  EXPECT_VEC3_NEAR(sp[0].enter.normal, (Vec3{-1, 0, 0}), kEps);
  EXPECT_EQ(sp[0].enter.material, 1u);
  EXPECT_VEC3_NEAR(sp[0].exit.normal, (Vec3{1, 0, 0}), kEps);
  EXPECT_EQ(sp[0].exit.material, 2u);
  EXPECT_FLOAT_EQ(hit(u, ray)->t, 4);
}

TEST_F(TwoSpheres, Intersection) {
  Csg i(CsgOp::Intersection, a, b);
  SpanList sp = spansOf(i, ray);
  EXPECT_EQ(ends(sp), (Ends{{5, 6}}));
  EXPECT_EQ(sp[0].enter.material, 2u);  // enters through B at x = 0
  EXPECT_VEC3_NEAR(sp[0].enter.normal, (Vec3{-1, 0, 0}), kEps);
  EXPECT_EQ(sp[0].exit.material, 1u);  // leaves through A at x = 1
  EXPECT_VEC3_NEAR(sp[0].exit.normal, (Vec3{1, 0, 0}), kEps);
}

TEST_F(TwoSpheres, DifferenceFlipsTheSubtrahendsNormals) {
  Csg d(CsgOp::Difference, a, b);
  SpanList sp = spansOf(d, ray);
  EXPECT_EQ(ends(sp), (Ends{{4, 5}}));
  EXPECT_VEC3_NEAR(sp[0].enter.normal, (Vec3{-1, 0, 0}), kEps);
  // Leaves where B begins: B's entry normal (-1, 0, 0) flipped, pointing
  // out of A - B.
  EXPECT_EQ(sp[0].exit.material, 2u);
  EXPECT_VEC3_NEAR(sp[0].exit.normal, (Vec3{1, 0, 0}), kEps);

  Csg reverse(CsgOp::Difference, b, a);
  SpanList rs = spansOf(reverse, ray);
  EXPECT_EQ(ends(rs), (Ends{{6, 7}}));
  EXPECT_VEC3_NEAR(rs[0].enter.normal, (Vec3{-1, 0, 0}), kEps);  // A's exit, flipped
  auto h = hit(reverse, ray);
  ASSERT_TRUE(h);
  EXPECT_FLOAT_EQ(h->t, 6);
  EXPECT_VEC3_NEAR(h->normal, (Vec3{-1, 0, 0}), kEps);
}

TEST_F(TwoSpheres, RayStartingInsideTheSolidGetsItsExit) {
  Csg i(CsgOp::Intersection, a, b);
  auto h = hit(i, {{0.5f, 0, 0}, {1, 0, 0}});
  ASSERT_TRUE(h);
  EXPECT_FLOAT_EQ(h->t, 0.5f);
  EXPECT_VEC3_NEAR(h->normal, (Vec3{1, 0, 0}), kEps);
  // In A - B, looking back towards -x from inside the crescent.
  Csg d(CsgOp::Difference, a, b);
  auto back = hit(d, {{-0.5f, 0, 0}, {-1, 0, 0}});
  ASSERT_TRUE(back);
  EXPECT_FLOAT_EQ(back->t, 0.5f);
  EXPECT_VEC3_NEAR(back->normal, (Vec3{-1, 0, 0}), kEps);
  auto forward = hit(d, {{-0.5f, 0, 0}, {1, 0, 0}});
  ASSERT_TRUE(forward);
  EXPECT_FLOAT_EQ(forward->t, 0.5f);
  EXPECT_VEC3_NEAR(forward->normal, (Vec3{1, 0, 0}), kEps);
}

TEST_F(TwoSpheres, NestedUnionMinusSphere) {
  // (A u B) - C, C of radius 0.25 at x = 0.5: a hole at x in [0.25, 0.75].
  auto u = std::make_shared<Csg>(CsgOp::Union, a, b);
  auto c = std::make_shared<Sphere>(Vec3{0.5f, 0, 0}, 0.25f, 3);
  Csg nested(CsgOp::Difference, u, c);
  SpanList sp = spansOf(nested, ray);
  EXPECT_EQ(ends(sp), (Ends{{4, 5.25f}, {5.75f, 7}}));
  EXPECT_VEC3_NEAR(sp[0].exit.normal, (Vec3{1, 0, 0}), kEps);    // into the hole
  EXPECT_VEC3_NEAR(sp[1].enter.normal, (Vec3{-1, 0, 0}), kEps);  // out of the hole
  EXPECT_EQ(sp[1].enter.material, 3u);

  // From inside the hole the nearest surface is the hole's far wall.
  auto fromHole = hit(nested, {{0.5f, 0, 0}, {1, 0, 0}});
  ASSERT_TRUE(fromHole);
  EXPECT_FLOAT_EQ(fromHole->t, 0.25f);
  EXPECT_VEC3_NEAR(fromHole->normal, (Vec3{-1, 0, 0}), kEps);
  // From inside the solid part: the hole's near wall.
  auto fromSolid = hit(nested, {{-0.5f, 0, 0}, {1, 0, 0}});
  ASSERT_TRUE(fromSolid);
  EXPECT_FLOAT_EQ(fromSolid->t, 0.75f);
  EXPECT_VEC3_NEAR(fromSolid->normal, (Vec3{1, 0, 0}), kEps);
  // tMax before the first boundary.
  EXPECT_FALSE(hit(nested, ray, 0, 4));
  // Off the line of centres the hole is missed: y = 0.5 is outside C.
  EXPECT_EQ(spansOf(nested, {{-5, 0.5f, 0}, {1, 0, 0}}).size(), 1u);
}

TEST(Csg, BoxesAlongALine) {
  // A = [0, 2]^3, B = [1, 3] x [0, 2] x [0, 2]; along x at y = z = 1 from x = -1.
  auto a = std::make_shared<Box>(Vec3{0, 0, 0}, Vec3{2, 2, 2}, 0);
  auto b = std::make_shared<Box>(Vec3{1, 0, 0}, Vec3{3, 2, 2}, 0);
  Ray r{{-1, 1, 1}, {1, 0, 0}};
  EXPECT_EQ(ends(spansOf(Csg(CsgOp::Union, a, b), r)), (Ends{{1, 4}}));
  EXPECT_EQ(ends(spansOf(Csg(CsgOp::Intersection, a, b), r)), (Ends{{2, 3}}));
  EXPECT_EQ(ends(spansOf(Csg(CsgOp::Difference, a, b), r)), (Ends{{1, 2}}));
  EXPECT_EQ(ends(spansOf(Csg(CsgOp::Difference, b, a), r)), (Ends{{3, 4}}));
  // Apart: a union keeps both pieces.
  auto far = std::make_shared<Box>(Vec3{5, 0, 0}, Vec3{6, 2, 2}, 0);
  EXPECT_EQ(ends(spansOf(Csg(CsgOp::Union, a, far), r)), (Ends{{1, 3}, {6, 7}}));
  EXPECT_TRUE(spansOf(Csg(CsgOp::Intersection, a, far), r).empty());
  // Non-unit direction: the same points at half the t.
  Ray fast{{-1, 1, 1}, {2, 0, 0}};
  EXPECT_EQ(ends(spansOf(Csg(CsgOp::Difference, a, b), fast)), (Ends{{0.5f, 1}}));
}

TEST(Csg, HalfSpaceCutsABox) {
  // The box [-1, 1]^3 minus the half-space x < 0 (behind normal +x).
  auto box = std::make_shared<Box>(Vec3{-1, -1, -1}, Vec3{1, 1, 1}, 0);
  auto half = std::make_shared<Plane>(Vec3{0, 0, 0}, Vec3{1, 0, 0}, 1);
  Csg cut(CsgOp::Difference, box, half);
  SpanList sp = spansOf(cut, {{-5, 0, 0}, {1, 0, 0}});
  EXPECT_EQ(ends(sp), (Ends{{5, 6}}));
  EXPECT_VEC3_NEAR(sp[0].enter.normal, (Vec3{-1, 0, 0}), kEps);  // the cut face
  EXPECT_EQ(sp[0].enter.material, 1u);
  // Parallel to the plane inside the half-space: all cut away.
  EXPECT_TRUE(spansOf(cut, {{-0.5f, -5, 0}, {0, 1, 0}}).empty());
  EXPECT_EQ(ends(spansOf(cut, {{0.5f, -5, 0}, {0, 1, 0}})), (Ends{{4, 6}}));

  Csg keep(CsgOp::Intersection, box, half);  // the x < 0 half
  EXPECT_EQ(ends(spansOf(keep, {{-5, 0, 0}, {1, 0, 0}})), (Ends{{4, 5}}));
  EXPECT_VEC3_NEAR(keep.bounds().lo, (Vec3{-1, -1, -1}), 0);
  EXPECT_VEC3_NEAR(keep.bounds().hi, (Vec3{1, 1, 1}), 0);
}

TEST(Csg, TransformedSolidsCombine) {
  auto cube = std::make_shared<Box>(Vec3{-1, -1, -1}, Vec3{1, 1, 1}, 0);
  ShapePtr moved = transformShape(cube, Transform::translation({1, 0, 0}));
  Csg u(CsgOp::Union, cube, moved);
  EXPECT_EQ(ends(spansOf(u, {{-5, 0, 0}, {1, 0, 0}})), (Ends{{4, 7}}));
  // A CSG solid can itself be transformed and stays a solid.
  ShapePtr up = transformShape(std::make_shared<Csg>(CsgOp::Union, cube, moved),
                               Transform::translation({0, 10, 0}));
  ASSERT_NE(up->asSolid(), nullptr);
  EXPECT_EQ(ends(spansOf(*up, {{-5, 10, 0}, {1, 0, 0}})), (Ends{{4, 7}}));
}

TEST(Csg, RejectsOperandsThatAreNotSolids) {
  auto sphere = std::make_shared<Sphere>(Vec3{0, 0, 0}, 1, 0);
  auto tri = std::make_shared<Triangle>(
      std::array<Vec3, 3>{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}}, 0);
  EXPECT_THROW(Csg(CsgOp::Union, sphere, tri), std::invalid_argument);
  EXPECT_THROW(Csg(CsgOp::Union, tri, sphere), std::invalid_argument);
  EXPECT_THROW(Csg(CsgOp::Difference, sphere, nullptr), std::invalid_argument);
}

TEST(Csg, Bounds) {
  auto a = std::make_shared<Box>(Vec3{0, 0, 0}, Vec3{2, 2, 2}, 0);
  auto b = std::make_shared<Box>(Vec3{1, 1, 1}, Vec3{3, 3, 3}, 0);
  auto c = std::make_shared<Box>(Vec3{5, 5, 5}, Vec3{6, 6, 6}, 0);
  EXPECT_EQ(Csg(CsgOp::Union, a, b).bounds().lo, (Vec3{0, 0, 0}));
  EXPECT_EQ(Csg(CsgOp::Union, a, b).bounds().hi, (Vec3{3, 3, 3}));
  EXPECT_EQ(Csg(CsgOp::Intersection, a, b).bounds().lo, (Vec3{1, 1, 1}));
  EXPECT_EQ(Csg(CsgOp::Intersection, a, b).bounds().hi, (Vec3{2, 2, 2}));
  EXPECT_TRUE(Csg(CsgOp::Intersection, a, c).bounds().empty());
  EXPECT_EQ(Csg(CsgOp::Difference, a, b).bounds().hi, (Vec3{2, 2, 2}));
}

TEST(Csg, CountsOnlyThePrimitiveTests) {
  auto a = std::make_shared<Sphere>(Vec3{0, 0, 0}, 1, 0);
  auto b = std::make_shared<Sphere>(Vec3{1, 0, 0}, 1, 0);
  Csg u(CsgOp::Union, a, b);
  TraceCounters c;
  u.intersect({{-5, 0, 0}, {1, 0, 0}}, 0, kInf, c);
  EXPECT_EQ(c.intersectionTests, 2u);
  // An intersection or difference whose first operand is missed skips the second.
  Csg d(CsgOp::Difference, a, b);
  TraceCounters miss;
  d.intersect({{-5, 5, 0}, {1, 0, 0}}, 0, kInf, miss);
  EXPECT_EQ(miss.intersectionTests, 1u);
}

// ---------------------------------------------------------- combineSpans

TEST(CombineSpans, SeveralSpansAgainstOne) {
  SpanList a = make({{0, 1}, {2, 3}, {4, 5}}), b = make({{0.5f, 4.5f}});
  EXPECT_EQ(ends(combineSpans(CsgOp::Union, a, b)), (Ends{{0, 5}}));
  EXPECT_EQ(ends(combineSpans(CsgOp::Intersection, a, b)), (Ends{{0.5f, 1}, {2, 3}, {4, 4.5f}}));
  EXPECT_EQ(ends(combineSpans(CsgOp::Difference, a, b)), (Ends{{0, 0.5f}, {4.5f, 5}}));
  EXPECT_EQ(ends(combineSpans(CsgOp::Difference, b, a)), (Ends{{1, 2}, {3, 4}}));
  EXPECT_TRUE(combineSpans(CsgOp::Difference, a, a).empty());
  EXPECT_EQ(ends(combineSpans(CsgOp::Union, a, {})), ends(a));
  EXPECT_TRUE(combineSpans(CsgOp::Intersection, a, {}).empty());
  EXPECT_EQ(ends(combineSpans(CsgOp::Difference, a, {})), ends(a));
}

TEST(CombineSpans, DifferenceNormalsFromTheSubtrahendAreFlipped) {
  SpanList a = make({{0, 10}}), b = make({{2, 3}});
  SpanList d = combineSpans(CsgOp::Difference, a, b);
  ASSERT_EQ(ends(d), (Ends{{0, 2}, {3, 10}}));
  EXPECT_EQ(d[0].enter.normal, (Vec3{-1, 0, 0}));  // a's own
  EXPECT_EQ(d[0].exit.normal, (Vec3{1, 0, 0}));    // b's entry (-1, 0, 0) flipped
  EXPECT_EQ(d[1].enter.normal, (Vec3{-1, 0, 0}));  // b's exit (1, 0, 0) flipped
  EXPECT_EQ(d[1].exit.normal, (Vec3{1, 0, 0}));    // a's own
}

TEST(CombineSpans, TouchingSpansMergeAndClosureRules) {
  SpanList a = make({{0, 4}}), b = make({{4, 6}});
  EXPECT_EQ(ends(combineSpans(CsgOp::Union, a, b)), (Ends{{0, 6}}));
  EXPECT_EQ(ends(combineSpans(CsgOp::Intersection, a, b)), (Ends{{4, 4}}));
  SpanList d = combineSpans(CsgOp::Difference, a, b);
  EXPECT_EQ(ends(d), (Ends{{0, 4}}));
  EXPECT_EQ(d[0].exit.normal, (Vec3{1, 0, 0}));  // a's boundary wins the tie
  // A zero-length cut changes nothing; a zero-length piece of a survives
  // unless b covers it.
  EXPECT_EQ(ends(combineSpans(CsgOp::Difference, a, make({{2, 2}}))), (Ends{{0, 4}}));
  EXPECT_TRUE(combineSpans(CsgOp::Difference, make({{2, 2}}), a).empty());
  EXPECT_TRUE(combineSpans(CsgOp::Difference, make({{4, 4}}), b).empty());
  EXPECT_EQ(ends(combineSpans(CsgOp::Difference, make({{5, 5}}), a)), (Ends{{5, 5}}));
  EXPECT_EQ(ends(combineSpans(CsgOp::Union, make({{2, 2}}), a)), (Ends{{0, 4}}));
  // Cuts flush with a's ends leave nothing there, not points.
  EXPECT_EQ(ends(combineSpans(CsgOp::Difference, a, make({{0, 2}, {2.5f, 4}}))), (Ends{{2, 2.5f}}));
  EXPECT_TRUE(combineSpans(CsgOp::Difference, a, make({{-1, 5}})).empty());
  EXPECT_TRUE(combineSpans(CsgOp::Difference, a, make({{0, 4}})).empty());
}

TEST(CombineSpans, InfiniteSpans) {
  SpanList all = make({{-kInf, kInf}}), box = make({{1, 3}});
  EXPECT_EQ(ends(combineSpans(CsgOp::Difference, all, box)), (Ends{{-kInf, 1}, {3, kInf}}));
  EXPECT_EQ(ends(combineSpans(CsgOp::Intersection, all, box)), (Ends{{1, 3}}));
  EXPECT_EQ(ends(combineSpans(CsgOp::Union, make({{-kInf, 2}}), box)), (Ends{{-kInf, 3}}));
  EXPECT_EQ(ends(combineSpans(CsgOp::Intersection, make({{-kInf, 2}}), make({{1, kInf}}))),
            (Ends{{1, 2}}));
}

}  // namespace
}  // namespace paprsek
