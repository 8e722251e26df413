// The reference tracer against the formulas of thesis chapter 2.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "render/core/renderer.h"
#include "render/core/tracer.h"
#include "render/geometry/primitives.h"

namespace paprsek {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

Material plain(Color color, float ambient, float diffuse, float specular = 0, float shininess = 1) {
  Material m;
  m.color = color;
  m.ambient = ambient, m.diffuse = diffuse, m.specular = specular, m.shininess = shininess;
  return m;
}

void expectColor(Color actual, Color expected, float tolerance = 1e-5f) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

Color trace(const Scene& scene, Ray ray, RenderSettings settings = {}) {
  World world(scene, 0);
  TraceCounters c;
  return traceRay(world, ray, 0, RayKind::Primary, settings, c);
}

TEST(Lighting, HeadOnSphereCentreIsAmbientPlusDiffusePlusSpecular) {
  Scene scene;
  scene.ambient = Color{0.1f};
  scene.materials = {plain({0.5f, 0.4f, 0.3f}, 0.2f, 0.7f, 0.3f, 10)};
  scene.objects = {{"ball", std::make_shared<Sphere>(Vec3{0, 0, 0}, 1.0f, 0), {}}};
  scene.lights = {{"l", {0, 0, 10}, {1, 1, 1}, 1, {}}};
  // Centre: n = L = V = +z, so n.L = 1 and R.V = 1:
  // I = 0.2 * 0.1 * b + 0.7 * b + 0.3 = 0.72 b + 0.3.
  Color expected = Color{0.5f, 0.4f, 0.3f} * 0.72f + Color{0.3f};
  expectColor(trace(scene, {{0, 0, 5}, {0, 0, -1}}), expected);

  // The renderer's centre pixel of an odd-sized image is the same ray.
  auto camera = Camera::lookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 40);
  FrameRequest request{*camera, {}, 0};
  request.settings.width = request.settings.height = 9;
  FrameBuffers out;
  auto pool = makeThreadPool(2);
  Renderer(std::make_shared<Scene>(scene)).render(request, out, *pool);
  const uint8_t* p = out.image.at(4, 4);
  EXPECT_EQ(p[0], toByte(expected.x));
  EXPECT_EQ(p[1], toByte(expected.y));
  EXPECT_EQ(p[2], toByte(expected.z));
}

TEST(Lighting, DiffuseFollowsTheCosineAndSpecularThePowerLaw) {
  Scene scene;
  scene.ambient = Color{0};
  scene.materials = {plain({1, 1, 1}, 0, 0.5f, 0.4f, 8)};
  scene.objects = {{"floor", std::make_shared<Plane>(Vec3{0, 0, 0}, Vec3{0, 1, 0}, 0), {}}};
  scene.lights = {{"l", {0, 4, 0}, {1, 0.5f, 0.25f}, 2, {}}};
  // Eye ray hits (0,0,0) at 45 degrees; light straight above: n.L = 1,
  // R_L = +y, V at 45 degrees: R.V = cos 45.
  Ray ray{{0, 3, 3}, normalize(Vec3{0, -1, -1})};
  float spec = 0.4f * std::pow(std::sqrt(0.5f), 8.0f);
  Color radiance = Color{1, 0.5f, 0.25f} * 2.0f;
  expectColor(trace(scene, ray), radiance * (0.5f + spec));
}

TEST(Lighting, ShadowedPointKeepsOnlyTheAmbientTerm) {
  Scene scene;
  scene.ambient = Color{0.25f};
  scene.materials = {plain({0.8f, 0.6f, 0.4f}, 0.5f, 0.9f), plain({1, 1, 1}, 1, 1)};
  scene.objects = {{"floor", std::make_shared<Plane>(Vec3{0, 0, 0}, Vec3{0, 1, 0}, 0), {}},
                   {"blocker", std::make_shared<Sphere>(Vec3{0, 2, 0}, 0.5f, 1), {}}};
  scene.lights = {{"l", {0, 5, 0}, {1, 1, 1}, 1, {}}};
  Ray ray{{3, 1, 0}, normalize(Vec3{-3, -1, 0})};  // reaches the floor at the origin
  Color ambientOnly = Color{0.8f, 0.6f, 0.4f} * (0.5f * 0.25f);
  expectColor(trace(scene, ray), ambientOnly);

  RenderSettings noShadows;
  noShadows.shadows = false;
  expectColor(trace(scene, ray, noShadows), ambientOnly + Color{0.8f, 0.6f, 0.4f} * 0.9f);
}

TEST(Lighting, PerfectMirrorShowsTheReflectedObjectsColour) {
  Scene scene;
  scene.ambient = Color{1};
  Material mirror = plain({1, 1, 1}, 0, 0);
  mirror.reflectivity = 1;
  scene.materials = {mirror, plain({0.9f, 0.1f, 0.2f}, 1, 0)};
  scene.objects = {{"mirror", std::make_shared<Plane>(Vec3{0, 0, -5}, Vec3{0, 0, 1}, 0), {}},
                   {"ball", std::make_shared<Sphere>(Vec3{0, 0, 3}, 1.0f, 1), {}}};
  expectColor(trace(scene, {{0, 0, 0}, {0, 0, -1}}), {0.9f, 0.1f, 0.2f});

  RenderSettings flat;
  flat.maxDepth = 0;  // no bounce: the mirror's own (black) colour
  expectColor(trace(scene, {{0, 0, 0}, {0, 0, -1}}, flat), {0, 0, 0});
}

/// Follows the tracer's own secondary rays through a solid: enter, then
/// leave by the far side. Returns the leaving ray.
Ray throughSolid(const Shape& solid, const Material& glass, Ray ray) {
  TraceCounters c;
  for (int i = 0; i < 2; ++i) {
    auto hit = solid.intersect(ray, 0, kInf, c);
    EXPECT_TRUE(hit);
    if (!hit) return ray;
    std::array<Bounce, 2> out;
    int n = secondaryRays(ray, *hit, glass, out);
    EXPECT_EQ(n, 1);
    EXPECT_EQ(out[0].kind, RayKind::Refraction);
    ray = out[0].ray;
  }
  return ray;
}

TEST(Refraction, SlabOffsetsTheRayByTheAnalyticAmount) {
  Material glass = plain({1, 1, 1}, 0, 0);
  glass.transparency = 1;
  glass.ior = 1.5f;
  const float d = 2.0f, theta = 0.6f;  // thickness, incidence angle (radians)
  Box slab({-100, -100, -d}, {100, 100, 0}, 0);
  Ray in{{0, 0, 5}, {std::sin(theta), 0, -std::cos(theta)}};
  Ray out = throughSolid(slab, glass, in);

  // Leaves parallel to the incoming ray ...
  EXPECT_NEAR(out.dir.x, in.dir.x, 1e-5);
  EXPECT_NEAR(out.dir.z, in.dir.z, 1e-5);
  // ... displaced sideways by d sin(theta - theta_t) / cos(theta_t).
  float thetaT = std::asin(std::sin(theta) / 1.5f);
  float expectedShift = d * std::sin(theta - thetaT) / std::cos(thetaT);
  Vec3 straight = in.at((5 + d) / std::cos(theta));  // where the unbent ray crosses z = -d
  Vec3 rel = out.origin - straight;
  float shift = length(rel - in.dir * dot(rel, in.dir));
  EXPECT_NEAR(shift, expectedShift, 2e-4);
  EXPECT_NEAR(out.origin.z, -d, 2e-4);
}

TEST(Refraction, TotalInternalReflectionPastTheCriticalAngle) {
  Material glass = plain({1, 1, 1}, 0, 0);
  glass.transparency = 0.8f;
  glass.reflectivity = 0.1f;
  glass.ior = 1.5f;
  // Inside the glass, going out through z = 0 (outward normal +z).
  float critical = std::asin(1 / 1.5f);
  for (float angle : {critical - 0.02f, critical + 0.02f}) {
    Ray ray{{0, 0, -1}, {std::sin(angle), 0, std::cos(angle)}};
    Hit hit;
    hit.t = 1 / std::cos(angle);
    hit.normal = {0, 0, 1};
    std::array<Bounce, 2> out;
    int n = secondaryRays(ray, hit, glass, out);
    if (angle < critical) {
      ASSERT_EQ(n, 2);
      EXPECT_EQ(out[0].kind, RayKind::Refraction);
      EXPECT_GT(out[0].ray.dir.z, 0);  // escapes
      EXPECT_FLOAT_EQ(out[1].weight, 0.1f);
    } else {
      ASSERT_EQ(n, 1);  // all of it reflects back into the glass
      EXPECT_EQ(out[0].kind, RayKind::Reflection);
      EXPECT_FLOAT_EQ(out[0].weight, 0.9f);
      EXPECT_LT(out[0].ray.dir.z, 0);
    }
  }
}

TEST(Refraction, SnellsLawInVectorForm) {
  // 30 degrees from air into glass: sin(theta_t) = sin(30) / 1.5.
  Vec3 d = normalize(Vec3{std::sin(0.5236f), -std::cos(0.5236f), 0});
  auto t = refractDirection(d, {0, 1, 0}, 1 / 1.5f);
  ASSERT_TRUE(t);
  EXPECT_NEAR(t->x, 0.5f / 1.5f, 1e-5);
  EXPECT_NEAR(length(*t), 1, 1e-6);
  EXPECT_FALSE(refractDirection(normalize(Vec3{0.9f, 0.2f, 0}), {0, -1, 0}, 1.5f));
}

}  // namespace
}  // namespace paprsek
