// Packet queries on every lane width against the single-ray queries.

#include <gtest/gtest.h>

#include <random>

#include "render/core/camera.h"
#include "render/fast/fast_scene.h"
#include "render/scene/scene_loader.h"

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
void checkScene(const char* name) {
  Scene scene = loadScene(kScenes / (std::string(name) + ".json"));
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

TYPED_TEST(PacketQueries, AgreeWithSingleRays) {
  for (const char* name : {"spheres", "mirrors", "textured", "csg", "glass", "mesh"})
    checkScene<TypeParam::value>(name);
}

}  // namespace
}  // namespace paprsek
