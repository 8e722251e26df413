// Packet queries on every lane width against the single-ray queries.

#include <gtest/gtest.h>

#include <random>

#include "render/core/camera.h"
#include "render/core/tracer.h"
#include "render/fast/fast_scene.h"
#include "render/geometry/primitives.h"
#include "render/scene/scene_loader.h"

#include "many_spheres.h"

namespace paprsek {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(PAPRSEK_SOURCE_DIR) / "scenes";

template <int N>
struct Width {
  static constexpr int value = N;
};

template <class W>
class PacketQueries : public testing::Test {};
using Widths = testing::Types<Width<4>, Width<8>, Width<16>>;
TYPED_TEST_SUITE(PacketQueries, Widths);

/// Packets of pixel blocks from the scene camera, some lanes inactive,
/// against the same rays one by one.
template <int N>
void checkScene(const Scene& scene) {
  const std::string& name = scene.name;
  World world(scene, 0.7);
  FastScene fast(world, {});
  const CameraSpec& cs = scene.camera;
  auto camera = Camera::lookAt(cs.eye, cs.target, cs.up, cs.fovY);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> unit(0, 1);
  TraceCounters c;
  int lanes = 0, mismatches = 0;
  for (int block = 0; block < 300; ++block) {
    RayPacket<N> packet;
    vmask<N> active(false);
    float bx = unit(rng) * 300, by = unit(rng) * 220;
    for (int lane = 0; lane < N; ++lane) {
      packet.set(lane, camera->ray(bx + float(lane % 4) * 2, by + float(lane / 4) * 2, 320, 240));
      active[lane] = unit(rng) < 0.85f;
    }
    RayPacket<N> shadow = packet;
    fast.intersect(packet, active, c);
    for (int lane = 0; lane < N; ++lane) {
      if (!active[lane]) {
        EXPECT_EQ(packet.prim[lane], kNoPrimitive);
        continue;
      }
      ++lanes;
      PrimHit h;
      bool found = fast.intersect(packet.ray(lane), 0, h, c);
      bool same = found == (packet.prim[lane] != kNoPrimitive) &&
                  (!found || (h.prim == packet.prim[lane] &&
                              std::fabs(h.t - packet.tMax[lane]) <= 1e-5f * h.t));
      mismatches += !same;
      shadow.tMax[lane] = found ? h.t * 0.9f : 50.0f;
    }
    vmask<N> blocked = fast.occluded(shadow, active, c);
    for (int lane = 0; lane < N; ++lane)
      if (active[lane])
        EXPECT_EQ(bool(blocked[lane]), fast.occluded(shadow.ray(lane), 0, shadow.tMax[lane], c));
      else
        EXPECT_FALSE(blocked[lane]);
  }
  EXPECT_LE(mismatches, lanes / 1000) << name;
}

/// Shadow rays from the surfaces that pixel blocks see to the scene's first
/// light, as the shader casts them: the packet walks them from the light's
/// end (their ends lie closer together than their origins), and must find
/// them blocked as the single rays are, but for rounding at the very ends.
template <int N>
void checkShadowsToALight(const Scene& scene) {
  const std::string& name = scene.name;
  World world(scene, 0.7);
  FastScene fast(world, {});
  const Vec3 light = world.lights().at(0).position;
  const CameraSpec& cs = scene.camera;
  auto camera = Camera::lookAt(cs.eye, cs.target, cs.up, cs.fovY);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> unit(0, 1);
  TraceCounters c;
  int lanes = 0, blockedLanes = 0, mismatches = 0;
  for (int block = 0; block < 400; ++block) {
    RayPacket<N> primary, shadow;
    float bx = unit(rng) * 300, by = unit(rng) * 220;
    for (int lane = 0; lane < N; ++lane)
      primary.set(lane, camera->ray(bx + float(lane % 4), by + float(lane / 4), 320, 240));
    fast.intersect(primary, vmask<N>(true), c);
    const vmask<N> hit = toFloatMask<N>(primary.prim != kNoPrimitive);
    for (int lane = 0; lane < N; ++lane) {
      const Ray r = primary.ray(lane);
      const Vec3 from = r.origin + r.dir * (hit[lane] ? primary.tMax[lane] * 0.999f : 1.0f);
      const float distance = length(light - from);
      shadow.set(lane, {from, (light - from) / distance});
      shadow.tMax[lane] = distance * 0.999f;
    }
    const vmask<N> blocked = fast.occluded(shadow, hit, c);
    for (int lane = 0; lane < N; ++lane) {
      if (!hit[lane]) {
        EXPECT_FALSE(blocked[lane]);
        continue;
      }
      ++lanes;
      const bool alone = fast.occluded(shadow.ray(lane), 0, shadow.tMax[lane], c);
      blockedLanes += alone;
      mismatches += alone != bool(blocked[lane]);
    }
  }
  EXPECT_GT(blockedLanes, 0) << name;
  EXPECT_LT(blockedLanes, lanes) << name;
  EXPECT_LE(mismatches, lanes / 1000) << name << ": of " << lanes << " lanes";
}

/// The scene's first sphere, for lights placed at it.
const Sphere& firstSphere(const Scene& scene) {
  for (const SceneObject& o : scene.objects)
    if (auto* s = dynamic_cast<const Sphere*>(o.shape.get())) return *s;
  throw std::runtime_error("no sphere");
}

/// A 4 x 4 pixel block's primary hits from `camera` (at 320x240, the
/// block placed at random) and their shadow rays to `light` as the shader
/// casts them: from points up to kRayEpsilon off the surface, in the
/// direction from the surface point to the light. Returns the lanes that hit.
template <int N>
vmask<N> shadowsAsShaded(const FastScene& fast, const Camera& camera, Vec3 light, std::mt19937& rng,
                         RayPacket<N>& shadow) {
  std::uniform_real_distribution<float> unit(0, 1), signed1(-1, 1);
  RayPacket<N> primary;
  const float bx = unit(rng) * 300, by = unit(rng) * 220;
  for (int lane = 0; lane < N; ++lane)
    primary.set(lane, camera.ray(bx + float(lane % 4), by + float(lane / 4), 320, 240));
  TraceCounters c;
  fast.intersect(primary, vmask<N>(true), c);
  const vmask<N> hit = toFloatMask<N>(primary.prim != kNoPrimitive);
  for (int lane = 0; lane < N; ++lane) {
    const Ray r = primary.ray(lane);
    const Vec3 point = r.origin + r.dir * (hit[lane] ? float(primary.tMax[lane]) : 1.0f);
    const Vec3 off = normalize(Vec3{signed1(rng), signed1(rng), signed1(rng)});
    const float distance = length(light - point);
    shadow.set(lane, {point + off * (kRayEpsilon * unit(rng)), (light - point) / distance});
    shadow.tMax[lane] = distance - kRayEpsilon;
  }
  return hit;
}

/// Shadow volumes (ShadowHints::light) only skip tests that cannot block:
/// the same lanes are blocked with and without them, for rays cast as the
/// shader casts them (from points up to kRayEpsilon off the surface, in
/// the direction from the surface point to the light), with the light
/// where the scene has it, just outside a sphere and inside it. Fewer
/// primitives are tested with them.
template <int N>
void checkShadowVolumes(const char* name) {
  Scene scene = loadScene(kScenes / (std::string(name) + ".json"));
  const Sphere& sphere = firstSphere(scene);
  const Vec3 outward = normalize(Vec3{0.3f, 1, -0.2f});
  const Vec3 lights[] = {scene.lights.at(0).position,
                         sphere.center() + outward * (sphere.radius() * 1.002f),
                         sphere.center() + outward * (sphere.radius() * 0.5f)};
  const CameraSpec& cs = scene.camera;
  auto camera = Camera::lookAt(cs.eye, cs.target, cs.up, cs.fovY);
  std::mt19937 rng(11);
  for (const Vec3 light : lights) {
    scene.lights.at(0).position = light;
    World world(scene, 0);
    FastScene fast(world, {});
    TraceCounters plain, hinted;
    int lanes = 0, blockedLanes = 0, mismatches = 0;
    for (int block = 0; block < 300; ++block) {
      RayPacket<N> shadow;
      const vmask<N> hit = shadowsAsShaded(fast, *camera, light, rng, shadow);
      const vmask<N> without = fast.occluded(shadow, hit, plain);
      ShadowHints hints;
      hints.light = &light;
      const vmask<N> with = fast.occluded(shadow, hit, hinted, hints);
      for (int lane = 0; lane < N; ++lane) {
        lanes += hit[lane];
        blockedLanes += bool(without[lane]);
        mismatches += without[lane] != with[lane];
      }
    }
    EXPECT_EQ(mismatches, 0) << name << ": of " << lanes << " lanes";
    EXPECT_GT(blockedLanes, 0) << name;
    EXPECT_LT(hinted.intersectionTests, plain.intersectionTests) << name;
  }
}

TYPED_TEST(PacketQueries, ShadowVolumesKeepEveryBlockedLane) {
  for (const char* name : {"spheres", "mirrors"}) checkShadowVolumes<TypeParam::value>(name);
}

Scene shipped(const char* name) { return loadScene(kScenes / (std::string(name) + ".json")); }

/// Light buffers (ShadowHints::lightIndex) block the lanes the reference
/// world blocks, but for rounding at the rays' very ends, for rays cast as
/// the shader casts them, with the light where the scene has it and among
/// its spheres. With `fewerTests`, they test fewer spheres than the walk.
template <int N>
void checkLightBuffers(Scene scene, Vec3 among, bool fewerTests) {
  const CameraSpec& cs = scene.camera;
  auto camera = Camera::lookAt(cs.eye, cs.target, cs.up, cs.fovY);
  std::mt19937 rng(13);
  for (const Vec3 light : {scene.lights.at(0).position, among}) {
    scene.lights.at(0).position = light;
    World world(scene, 0);
    FastScene fast(world, {});
    TraceCounters walked, looked, reference;
    int lanes = 0, blockedLanes = 0, mismatches = 0;
    for (int block = 0; block < 300; ++block) {
      RayPacket<N> shadow;
      const vmask<N> hit = shadowsAsShaded(fast, *camera, light, rng, shadow);
      ShadowHints hints;
      hints.light = &light;
      fast.occluded(shadow, hit, walked, hints);
      hints.lightIndex = 0;
      const vmask<N> blocked = fast.occluded(shadow, hit, looked, hints);
      for (int lane = 0; lane < N; ++lane) {
        if (!hit[lane]) continue;
        const bool truth = world.occluded(shadow.ray(lane), 0, shadow.tMax[lane], reference);
        ++lanes, blockedLanes += truth, mismatches += truth != bool(blocked[lane]);
      }
    }
    EXPECT_LE(mismatches, lanes / 1000) << scene.name << ": of " << lanes << " lanes";
    EXPECT_GT(blockedLanes, lanes / 20) << scene.name;
    EXPECT_LT(blockedLanes, lanes) << scene.name;
    if (fewerTests) {
      EXPECT_LT(looked.intersectionTests, walked.intersectionTests) << scene.name;
    }
  }
}

TYPED_TEST(PacketQueries, LightBuffersKeepEveryBlockedLane) {
  // Scene 1's spheres are few and apart: the buffer tests more of them
  // than the walk, and costs less than its walk (paprsek-bench).
  checkLightBuffers<TypeParam::value>(shipped("spheres"), {0.3f, 0.5f, -4}, false);
  checkLightBuffers<TypeParam::value>(test::manySpheres(40000), {0.1f, 3, -6}, true);
}

TYPED_TEST(PacketQueries, ShadowRaysToALightAgreeWithSingleRays) {
  for (const char* name : {"spheres", "mirrors", "csg", "mesh"})
    checkShadowsToALight<TypeParam::value>(shipped(name));
}

TYPED_TEST(PacketQueries, AgreeWithSingleRays) {
  for (const char* name : {"spheres", "mirrors", "textured", "csg", "glass", "mesh"})
    checkScene<TypeParam::value>(shipped(name));
}

// Past fast::kManyPrimitives spheres the few lanes that reach a leaf are
// tested one by one against its spheres side by side.
TYPED_TEST(PacketQueries, ManySmallSpheresAgreeWithSingleRays) {
  const Scene scene = test::manySpheres(40000);
  checkScene<TypeParam::value>(scene);
  checkShadowsToALight<TypeParam::value>(scene);
}

}  // namespace
}  // namespace paprsek
