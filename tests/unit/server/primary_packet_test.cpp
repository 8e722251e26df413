// The primary packet query (eye-at-origin kernels, screen-space tile
// lists, with and without precompute) against the single-ray query.

#include <gtest/gtest.h>

#include <random>

#include "render/core/thread_pool.h"
#include "render/core/tile.h"
#include "render/fast/fast_scene.h"
#include "render/fast/primary_frame.h"
#include "render/fast/primary_rays.h"
#include "render/geometry/primitives.h"
#include "render/scene/scene_loader.h"

#include "many_spheres.h"

namespace paprsek {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(PAPRSEK_SOURCE_DIR) / "scenes";
constexpr int kWidth = 320, kHeight = 240;

struct Mismatches {
  int lanes = 0, wrong = 0;
};

/// 4 x 4 pixel packets at random places, each inside one render tile.
void checkPackets(const FastScene& fast, const Camera& camera, const PrimaryFrame& frame,
                  Mismatches& m) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> tileX(0, kWidth / kTileSize - 1),
      tileY(0, kHeight / kTileSize - 1), corner(0, 3);
  TraceCounters c;
  for (int block = 0; block < 400; ++block) {
    const int bx = tileX(rng) * kTileSize + corner(rng) * 4;
    const int by = tileY(rng) * kTileSize + corner(rng) * 4;
    const vfloat<16> px([&](int lane) { return float(bx + lane % 4) + 0.5f; });
    const vfloat<16> py([&](int lane) { return float(by + lane / 4) + 0.5f; });
    RayPacket<16> packet = primaryRays<16>(camera, px, py, kWidth, kHeight);
    const PacketFootprint fp{int64_t(frame.tiles.tileAt(bx - bx % kTileSize, by - by % kTileSize)),
                             float(bx), float(by), float(bx + 4), float(by + 4)};
    fast.intersectPrimary(packet, vmask<16>(true), frame, fp, c);
    for (int lane = 0; lane < 16; ++lane) {
      PrimHit h;
      const bool found = fast.intersect(packet.ray(lane), 0, h, c);
      const bool same = found == (packet.prim[lane] != kNoPrimitive) &&
                        (!found || (h.prim == packet.prim[lane] &&
                                    std::fabs(h.t - packet.tMax[lane]) <= 1e-4f * h.t));
      ++m.lanes;
      m.wrong += !same;
    }
  }
}

class PrimaryPackets : public testing::TestWithParam<const char*> {};

/// Every switch of the primary query, with and without precompute.
void checkEverySwitch(const Scene& scene) {
  const World world(scene, 0.4);
  const CameraSpec& cs = scene.camera;
  const Camera camera = *Camera::lookAt(cs.eye, cs.target, cs.up, cs.fovY);
  for (bool precompute : {true, false}) {
    const FastScene fast(world, {AccelKind::Bvh, precompute});
    for (int mode = 0; mode < 4; ++mode) {
      RenderSettings s;
      s.width = kWidth, s.height = kHeight;
      s.precompute = precompute;
      s.eyeAtOrigin = mode & 1;
      s.screenBounds = mode & 2;
      PrimaryFrame frame;
      fast.preparePrimary(camera, s, frame);
      Mismatches m;
      checkPackets(fast, camera, frame, m);
      EXPECT_LE(m.wrong, m.lanes / 1000)
          << scene.name << ": precompute " << precompute << ", eye at origin " << s.eyeAtOrigin
          << ", screen bounds " << s.screenBounds;
    }
  }
}

TEST_P(PrimaryPackets, MatchSingleRaysWithEverySwitch) {
  checkEverySwitch(loadScene(kScenes / (std::string(GetParam()) + ".json")));
}

// Past fast::kManyPrimitives spheres the few lanes that reach a leaf are
// tested one by one against its spheres side by side.
TEST(PrimaryPackets, ManySmallSpheresMatchSingleRays) {
  checkEverySwitch(test::manySpheres(40000));
}

INSTANTIATE_TEST_SUITE_P(Shipped, PrimaryPackets,
                         testing::Values("spheres", "mirrors", "textured", "csg", "glass", "mesh"),
                         [](const auto& param) { return std::string(param.param); });

TEST(PrimaryPackets, ManySpheresGetTheSameEyeTermsOnAPool) {
  Scene scene;
  scene.materials.resize(1);
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> coordinate(-20, 20);
  for (int i = 0; i < 200000; ++i) {  // enough for the terms to be shared out
    SceneObject o;
    o.shape =
        std::make_shared<Sphere>(Vec3{coordinate(rng), coordinate(rng), coordinate(rng)}, 0.05f, 0);
    scene.objects.push_back(std::move(o));
  }
  // A triangle among them: a part of spheres only would take its spheres'
  // terms from their columns at each test instead.
  SceneObject triangle;
  triangle.shape =
      std::make_shared<Triangle>(std::array<Vec3, 3>{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}}, 0);
  scene.objects.push_back(std::move(triangle));
  World world(scene, 0);
  FastScene fast(world, {});
  auto camera = Camera::lookAt({0, 5, 40}, {0, 0, 0}, {0, 1, 0}, 50);
  RenderSettings s;
  s.eyeAtOrigin = true;
  PrimaryFrame alone, shared;
  fast.preparePrimary(*camera, s, alone);
  auto pool = makeThreadPool(2);
  fast.preparePrimary(*camera, s, shared, pool.get());
  ASSERT_EQ(alone.spheres[0].size(), 200000u);
  ASSERT_EQ(shared.spheres[0].size(), alone.spheres[0].size());
  for (size_t k = 0; k < alone.spheres[0].size(); ++k) {
    const fast::EyeSphere &a = alone.spheres[0][k], &b = shared.spheres[0][k];
    ASSERT_TRUE(a.p == b.p && a.c == b.c && a.r2 == b.r2) << "sphere " << k;
  }
}

TEST(PrimaryPackets, RaysFromElsewhereTakeTheGeneralPath) {
  const Scene scene = loadScene(kScenes / "mirrors.json");
  const World world(scene, 0);
  const FastScene fast(world, {});
  const CameraSpec& cs = scene.camera;
  const Camera camera = *Camera::lookAt(cs.eye, cs.target, cs.up, cs.fovY);
  const Camera moved = *Camera::lookAt(cs.eye + Vec3{0.5f, 0, 0}, cs.target, cs.up, cs.fovY);
  RenderSettings s;
  s.width = kWidth, s.height = kHeight;
  PrimaryFrame frame;
  fast.preparePrimary(camera, s, frame);
  Mismatches m;
  checkPackets(fast, moved, frame, m);  // the frame was made for another eye
  EXPECT_EQ(m.wrong, 0);
}

}  // namespace
}  // namespace paprsek
