// Shadow volumes of planes (FastScene::clearPlanes): a plane with the eye
// and the light on one side is skipped by that light's shadow rays, and
// one that can shadow a visible point never is.

#include <gtest/gtest.h>

#include "render/core/renderer.h"
#include "render/core/tracer.h"
#include "render/fast/fast_scene.h"
#include "render/geometry/primitives.h"

namespace paprsek {
namespace {

Material matte(float transparency = 0) {
  Material m;
  m.color = {0.8f, 0.7f, 0.6f};
  m.ambient = 0.2f;
  m.diffuse = 0.8f;
  m.transparency = transparency;
  m.ior = 1.0f;  // the ray goes straight on through a see-through plane
  return m;
}

/// A floor at y = 0 and a ceiling at y = 3, both facing into the room,
/// with a sphere on the floor, and a roof at y = 6 facing down; the
/// ceiling's material is `ceiling`.
Scene room(const Material& ceiling, Vec3 light) {
  Scene scene;
  scene.ambient = Color{0.5f};
  scene.materials = {matte(), ceiling};
  scene.objects = {{"floor", std::make_shared<Plane>(Vec3{0, 0, 0}, Vec3{0, 1, 0}, 0), {}},
                   {"ceiling", std::make_shared<Plane>(Vec3{0, 3, 0}, Vec3{0, -1, 0}, 1), {}},
                   {"roof", std::make_shared<Plane>(Vec3{0, 6, 0}, Vec3{0, -1, 0}, 0), {}},
                   {"ball", std::make_shared<Sphere>(Vec3{0, 1, 0}, 1.0f, 0), {}}};
  scene.lights = {{"l", light, {1, 1, 1}, 1, {}}};
  scene.camera = {{0, 1.5f, 6}, {0, 0.5f, 0}, {0, 1, 0}, 60};
  scene.maxDepth = 2;
  return scene;
}

uint64_t clearPlanesOf(const Scene& scene, Vec3 eye) {
  World world(scene, 0);
  FastScene fast(world, {});
  return fast.clearPlanes(eye, scene.lights.at(0).position);
}

TEST(ClearPlanes, ArePlanesWithTheEyeAndTheLightOnOneSide) {
  const Vec3 inside{0, 1.5f, 6};
  // Bits: floor, ceiling, roof. The light in the room: no plane can
  // shadow what the eye sees.
  EXPECT_EQ(clearPlanesOf(room(matte(), {2, 2.5f, 2}), inside), 0b111u);
  // Above the ceiling: the ceiling shadows the room.
  EXPECT_EQ(clearPlanesOf(room(matte(), {2, 5, 2}), inside), 0b101u);
  // The eye under the floor sees the floor from below, in the floor's shadow.
  EXPECT_EQ(clearPlanesOf(room(matte(), {2, 2.5f, 2}), {0, -1, 6}), 0b110u);
  // The eye closer to the floor than the rays' offsets: not known to be clear.
  EXPECT_EQ(clearPlanesOf(room(matte(), {2, 2.5f, 2}), {0, kRayEpsilon / 2, 6}), 0b110u);
  // Camera rays pass through a see-through ceiling to the roof above it.
  EXPECT_EQ(clearPlanesOf(room(matte(0.5f), {2, 2.5f, 2}), inside), 0b101u);
}

/// The fast tracer's picture with and without shadow volumes, of `scene`
/// from its camera.
struct Pictures {
  Image8 hinted, plain;
};

Pictures render(const Scene& s) {
  auto scene = std::make_shared<const Scene>(s);
  const CameraSpec& c = scene->camera;
  FrameRequest request{*Camera::lookAt(c.eye, c.target, c.up, c.fovY), {}, 0};
  request.settings.width = 96;
  request.settings.height = 64;
  request.settings.maxDepth = scene->maxDepth;
  request.settings.packetWidth = 16;
  auto pool = makeThreadPool(1);
  Pictures p;
  FrameBuffers out;
  for (auto [image, volumes] : {std::pair{&p.hinted, true}, std::pair{&p.plain, false}}) {
    request.settings.shadowVolumes = volumes;
    Renderer(scene).render(request, out, *pool);
    *image = out.image;
  }
  return p;
}

/// How many bytes of the two pictures differ.
size_t differences(const Pictures& p) {
  size_t n = 0;
  for (size_t i = 0; i < p.hinted.pixels.size(); ++i) n += p.hinted.pixels[i] != p.plain.pixels[i];
  return n;
}

/// The red channel at the middle of the bottom row: the floor in front of the ball.
int floorRed(const Image8& image) { return image.at(image.width / 2, image.height - 1)[0]; }

TEST(ClearPlanes, AVisibleShadowIsKept) {
  // The light above the ceiling: the floor lies in the ceiling's shadow.
  const Pictures above = render(room(matte(), {2, 5, 2}));
  EXPECT_EQ(differences(above), 0u);
  const int ambientOnly = int(0.8f * 0.2f * 0.5f * 255 + 0.5f);
  EXPECT_NEAR(floorRed(above.hinted), ambientOnly, 1);
  // The light in the room, under a see-through ceiling: the roof seen
  // through it is in its shadow, the floor is lit.
  const Pictures glass = render(room(matte(0.5f), {2, 2.5f, 2}));
  EXPECT_EQ(differences(glass), 0u);
  EXPECT_GT(floorRed(glass.hinted), ambientOnly + 20);
}

}  // namespace
}  // namespace paprsek
