// The renderer's entry point: threading, cancellation, statistics, reuse.

#include "render/core/renderer.h"

#include <gtest/gtest.h>

#include "render/geometry/primitives.h"

namespace paprsek {
namespace {

std::shared_ptr<const Scene> twoBallScene() {
  auto scene = std::make_shared<Scene>();
  Material m;
  m.specular = 0.5f;
  m.reflectivity = 0.3f;
  scene->materials = {m};
  scene->objects = {{"a", std::make_shared<Sphere>(Vec3{-1, 0, 0}, 0.9f, 0), {}},
                    {"b", std::make_shared<Sphere>(Vec3{1, 0, 0}, 0.9f, 0), {}},
                    {"floor", std::make_shared<Plane>(Vec3{0, -1, 0}, Vec3{0, 1, 0}, 0), {}}};
  scene->lights = {{"l", {2, 5, 5}, {1, 1, 1}, 1, {}}};
  return scene;
}

FrameRequest request(int w, int h) {
  FrameRequest r{*Camera::lookAt({0, 1, 6}, {0, 0, 0}, {0, 1, 0}, 50), {}, 0};
  r.settings.width = w, r.settings.height = h;
  return r;
}

TEST(Renderer, PictureDoesNotDependOnThreadsOrPoolBackend) {
  auto scene = twoBallScene();
  FrameRequest req = request(67, 45);  // not a multiple of the tile size
  FrameBuffers one, tbb, plain;
  auto pool1 = makeThreadPool(1, PoolBackend::Tbb);
  auto pool2 = makeThreadPool(2, PoolBackend::Tbb);
  auto poolStd = makeThreadPool(3, PoolBackend::StdThread);
  Renderer(scene).render(req, one, *pool1);
  Renderer(scene).render(req, tbb, *pool2);
  Renderer(scene).render(req, plain, *poolStd);
  EXPECT_EQ(one.image.pixels, tbb.image.pixels);
  EXPECT_EQ(one.image.pixels, plain.image.pixels);
}

TEST(Renderer, CountsRaysByKind) {
  auto scene = twoBallScene();
  FrameRequest req = request(40, 30);
  req.settings.samplesPerAxis = 2;
  req.settings.tracer = TracerKind::Reference;
  FrameBuffers out;
  auto pool = makeThreadPool(2);
  FrameStats s = Renderer(scene).render(req, out, *pool);
  EXPECT_EQ(s.counters.primaryRays, 40u * 30u * 4u);
  EXPECT_GT(s.counters.shadowRays, 0u);
  EXPECT_GT(s.counters.reflectionRays, 0u);
  EXPECT_EQ(s.counters.refractionRays, 0u);
  // Nearest-hit rays of the linear reference path test all three objects;
  // shadow rays stop at the first occluder.
  EXPECT_GE(s.counters.intersectionTests,
            3 * (s.counters.primaryRays + s.counters.reflectionRays) + s.counters.shadowRays);
  EXPECT_FALSE(s.cancelled);
  EXPECT_EQ(s.width, 40);
  EXPECT_GE(s.totalMs, s.traceMs);

  req.settings.maxDepth = 0;
  req.settings.shadows = false;
  FrameStats flat = Renderer(scene).render(req, out, *pool);
  EXPECT_EQ(flat.counters.reflectionRays, 0u);
  EXPECT_EQ(flat.counters.shadowRays, 0u);
}

TEST(Renderer, CancelledFrameStopsEarly) {
  auto scene = twoBallScene();
  FrameBuffers out;
  auto pool = makeThreadPool(2);
  CancelToken cancel;
  cancel.cancel();
  std::atomic<size_t> tiles{0};
  FrameStats s = Renderer(scene).render(request(64, 64), out, *pool, &cancel, &tiles);
  EXPECT_TRUE(s.cancelled);
  EXPECT_EQ(s.counters.primaryRays, 0u);
  EXPECT_EQ(tiles.load(), 0u);
}

TEST(Renderer, ReportsProgressAndReusesBuffers) {
  auto scene = twoBallScene();
  Renderer renderer(scene);
  FrameBuffers out;
  auto pool = makeThreadPool(2);
  std::atomic<size_t> tiles{0};
  renderer.render(request(50, 40), out, *pool, nullptr, &tiles);
  EXPECT_EQ(tiles.load(), Renderer::tileCount(50, 40));
  EXPECT_EQ(Renderer::tileCount(50, 40), 4u * 3u);
  const uint8_t* before = out.image.pixels.data();
  renderer.render(request(50, 40), out, *pool);
  EXPECT_EQ(out.image.pixels.data(), before);  // same size: no reallocation
  renderer.render(request(20, 10), out, *pool);
  EXPECT_EQ(out.image.width, 20);
  EXPECT_EQ(out.image.pixels.size(), 20u * 10u * 3u);
}

TEST(Renderer, AnimationMovesObjectsWithTime) {
  auto scene = std::make_shared<Scene>(*twoBallScene());
  Motion m;
  m.kind = Motion::Kind::Oscillate;
  m.axis = {0, 1, 0};
  m.amplitude = 3;
  m.period = 4;
  scene->objects[0].motion = m;
  ASSERT_TRUE(scene->animated());
  Renderer renderer(scene);
  auto pool = makeThreadPool(1);
  FrameBuffers atRest, moved, again;
  renderer.render(request(32, 24), atRest, *pool);
  FrameRequest later = request(32, 24);
  later.time = 1;  // a quarter period: 3 units up
  renderer.render(later, moved, *pool);
  renderer.render(request(32, 24), again, *pool);
  EXPECT_NE(atRest.image.pixels, moved.image.pixels);
  EXPECT_EQ(atRest.image.pixels, again.image.pixels);
}

}  // namespace
}  // namespace paprsek
