// The fast tracer's scene queries against the reference World, ray by ray.

#include "render/fast/fast_scene.h"

#include <gtest/gtest.h>

#include <random>

#include "render/core/camera.h"
#include "render/core/tracer.h"
#include "render/scene/scene_loader.h"

#include "many_spheres.h"

namespace paprsek {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(PAPRSEK_SOURCE_DIR) / "scenes";
constexpr float kInf = std::numeric_limits<float>::infinity();

/// Rays through random pixels of the scene's camera, then random rays from
/// random points near the camera: a mix of coherent and incoherent rays.
std::vector<Ray> sampleRays(const Scene& scene, int count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0, 1), sym(-1, 1);
  const CameraSpec& c = scene.camera;
  auto camera = Camera::lookAt(c.eye, c.target, c.up, c.fovY);
  std::vector<Ray> rays;
  for (int i = 0; i < count / 2; ++i)
    rays.push_back(camera->ray(unit(rng) * 320, unit(rng) * 240, 320, 240));
  float spread = length(c.target - c.eye);
  while (int(rays.size()) < count) {
    Vec3 d{sym(rng), sym(rng), sym(rng)};
    if (dot(d, d) < 1e-3f) continue;
    Vec3 o =
        lerp(c.eye, c.target, unit(rng)) + Vec3{sym(rng), sym(rng), sym(rng)} * (0.3f * spread);
    rays.push_back({o, normalize(d)});
  }
  return rays;
}

struct Agreement {
  int rays = 0, hitMismatch = 0, objectMismatch = 0, tMismatch = 0, occludedMismatch = 0;
};

Agreement compare(const Scene& scene, double time, AccelKind accel, int rays = 4000) {
  World world(scene, time);
  FastScene fast(world, {accel});
  Agreement a;
  TraceCounters c;
  for (const Ray& ray : sampleRays(scene, rays, 7)) {
    ++a.rays;
    auto ref = world.intersect(ray, 0, kInf, c);
    PrimHit hit;
    bool found = fast.intersect(ray, 0, hit, c);
    if (found != ref.has_value()) {
      ++a.hitMismatch;
      continue;
    }
    if (found) {
      Hit h = fast.surface(ray, hit);
      if (h.object != ref->object) ++a.objectMismatch;
      if (std::fabs(h.t - ref->t) > 1e-4f * std::max(1.0f, ref->t)) ++a.tMismatch;
      if (h.object == ref->object && length(h.normal - ref->normal) > 1e-3f) ++a.tMismatch;
      float tMax = ref->t * 0.5f;
      if (fast.occluded(ray, 0, tMax, c) != world.occluded(ray, 0, tMax, c)) ++a.occludedMismatch;
    }
  }
  return a;
}

class FastSceneAgrees : public testing::TestWithParam<const char*> {};

TEST_P(FastSceneAgrees, WithTheReferenceWorld) {
  Scene scene = loadScene(kScenes / (std::string(GetParam()) + ".json"));
  for (double time : {0.0, 2.5}) {
    Agreement a = compare(scene, time, AccelKind::Bvh);
    // Ties between coincident surfaces may resolve differently; nothing else may.
    EXPECT_EQ(a.hitMismatch, 0) << "time " << time;
    EXPECT_LE(a.objectMismatch, a.rays / 1000) << "time " << time;
    EXPECT_LE(a.tMismatch, a.rays / 1000) << "time " << time;
    EXPECT_EQ(a.occludedMismatch, 0) << "time " << time;
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, FastSceneAgrees,
                         testing::Values("spheres", "mirrors", "textured", "csg", "glass", "mesh"),
                         [](const auto& param) { return std::string(param.param); });

// Past fast::kManyPrimitives spheres a ray tests a leaf's spheres side by
// side, from columns of their centres and radii: nearest hits, and shadow
// rays from them to the light, as the reference finds them.
TEST(FastScene, ManySmallSpheresAgreeWithTheReferenceWorld) {
  const Scene scene = test::manySpheres(40000);
  Agreement a = compare(scene, 0, AccelKind::Bvh, 1000);
  EXPECT_EQ(a.hitMismatch, 0);
  EXPECT_LE(a.objectMismatch, a.rays / 1000);
  EXPECT_LE(a.tMismatch, a.rays / 1000);
  EXPECT_EQ(a.occludedMismatch, 0);

  World world(scene, 0);
  FastScene fast(world, {});
  const Vec3 light = world.lights().at(0).position;
  TraceCounters c;
  int shadows = 0, blocked = 0, mismatches = 0;
  for (const Ray& ray : sampleRays(scene, 1000, 9)) {
    auto hit = world.intersect(ray, 0, kInf, c);
    if (!hit || hit->object == 0) continue;  // the floor
    const Vec3 from = ray.origin + ray.dir * hit->t + hit->normal * kRayEpsilon;
    const float distance = length(light - from);
    const Ray shadow{from, (light - from) / distance};
    const bool reference = world.occluded(shadow, 0, distance, c);
    ++shadows, blocked += reference;
    mismatches += fast.occluded(shadow, 0, distance, c) != reference;
  }
  EXPECT_GT(blocked, shadows / 10);
  EXPECT_LT(blocked, shadows);
  EXPECT_EQ(mismatches, 0) << "of " << shadows << " shadow rays";
}

TEST(FastScene, SharesTheStaticPartBetweenFrames) {
  Scene scene = loadScene(kScenes / "mirrors.json");
  World w0(scene, 0), w1(scene, 5);  // a quarter of the chrome ball's orbit
  FastScene f0(w0, {});
  FastScene f1(w1, {}, &f0);
  EXPECT_EQ(f0.primitiveCount(), f1.primitiveCount());
  // The moving sphere moved: a ray at its rest position now misses it.
  const Vec3 rest = static_cast<const Sphere&>(*scene.objects[5].shape).center();
  Ray down{rest + Vec3{0, 3, 0}, {0, -1, 0}};
  PrimHit h0, h1;
  TraceCounters c;
  ASSERT_TRUE(f0.intersect(down, 0, h0, c));
  ASSERT_TRUE(f1.intersect(down, 0, h1, c));
  EXPECT_EQ(f0.surface(down, h0).object, 5u);
  EXPECT_NE(f1.surface(down, h1).object, 5u);
}

TEST(FastScene, HasLightBuffersForManyStillSpheresAndStillLights) {
  auto buffered = [](const Scene& scene) {
    return FastScene(World(scene, 0), {}).lightBuffered(0);
  };
  EXPECT_TRUE(buffered(loadScene(kScenes / "spheres.json")));  // a thousand spheres
  EXPECT_TRUE(buffered(test::manySpheres(40000)));
  EXPECT_FALSE(buffered(loadScene(kScenes / "mirrors.json")));  // two spheres
  EXPECT_FALSE(buffered(loadScene(kScenes / "mesh.json")));     // triangles
  Scene moving = loadScene(kScenes / "spheres.json");
  moving.lights.at(0).motion = Motion{};
  EXPECT_FALSE(buffered(moving));
}

TEST(FastScene, BvhTestsFarFewerPrimitivesThanALinearScan) {
  Scene scene = loadScene(kScenes / "spheres.json");
  World world(scene, 0);
  FastScene fast(world, {});
  TraceCounters linear, bvh;
  for (const Ray& ray : sampleRays(scene, 1000, 3)) {
    world.intersect(ray, 0, kInf, linear);
    PrimHit h;
    fast.intersect(ray, 0, h, bvh);
  }
  EXPECT_LT(bvh.intersectionTests * 20, linear.intersectionTests);
}

}  // namespace
}  // namespace paprsek
