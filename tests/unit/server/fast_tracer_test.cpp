// The fast tracer's pictures against the reference tracer's: within 1/255
// per channel on at least 99.9% of pixels, for every shipped scene, lane
// width and acceleration structure.

#include <gtest/gtest.h>

#include <map>

#include "render/core/renderer.h"
#include "render/scene/scene_loader.h"

namespace paprsek {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(PAPRSEK_SOURCE_DIR) / "scenes";

struct Variant {
  int packetWidth;
  AccelKind accel;
  int samples;
};

/// Fraction of pixels with some channel more than 1/255 off.
double fractionOff(const Image8& a, const Image8& b) {
  size_t off = 0;
  for (size_t i = 0; i < a.pixels.size(); i += 3) {
    bool bad = false;
    for (size_t c = 0; c < 3; ++c) bad |= std::abs(int(a.pixels[i + c]) - int(b.pixels[i + c])) > 1;
    off += bad;
  }
  return double(off) / double(a.pixels.size() / 3);
}

/// The scene's own camera at 150x100 and time 1.3, with its recursion depth.
FrameRequest smallRequest(const Scene& scene) {
  const CameraSpec& c = scene.camera;
  FrameRequest request{*Camera::lookAt(c.eye, c.target, c.up, c.fovY), {}, 1.3};
  request.settings.width = 150;
  request.settings.height = 100;
  request.settings.maxDepth = scene.maxDepth;
  return request;
}

FrameBuffers referenceFrame(const std::shared_ptr<const Scene>& scene, FrameRequest request,
                            ThreadPool& pool) {
  request.settings.tracer = TracerKind::Reference;
  FrameBuffers reference;
  Renderer(scene).render(request, reference, pool);
  return reference;
}

class FastMatchesReference : public testing::TestWithParam<const char*> {};

TEST_P(FastMatchesReference, OnEveryVariant) {
  auto scene =
      std::make_shared<const Scene>(loadScene(kScenes / (std::string(GetParam()) + ".json")));
  FrameRequest request = smallRequest(*scene);
  auto pool = makeThreadPool(0);
  FrameBuffers reference = referenceFrame(scene, request, *pool);
  request.settings.tracer = TracerKind::Fast;
  for (Variant v : {Variant{1, AccelKind::Bvh, 1}, Variant{4, AccelKind::Bvh, 1},
                    Variant{8, AccelKind::Bvh, 1}, Variant{16, AccelKind::Bvh, 1},
                    Variant{16, AccelKind::KdTree, 1}, Variant{1, AccelKind::KdTree, 1}}) {
    request.settings.packetWidth = v.packetWidth;
    request.settings.accel = v.accel;
    FrameBuffers fast;
    Renderer(scene).render(request, fast, *pool);
    EXPECT_LE(fractionOff(fast.image, reference.image), 0.001)
        << GetParam() << ": packet width " << v.packetWidth << ", "
        << (v.accel == AccelKind::Bvh ? "BVH" : "KD-tree");
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, FastMatchesReference,
                         testing::Values("spheres", "mirrors", "textured", "csg", "glass", "mesh"),
                         [](const auto& param) { return std::string(param.param); });

TEST(FastTracer, AntiAliasedFramesMatchTheReferenceToo) {
  auto scene = std::make_shared<const Scene>(loadScene(kScenes / "csg.json"));
  const CameraSpec& c = scene->camera;
  FrameRequest request{*Camera::lookAt(c.eye, c.target, c.up, c.fovY), {}, 0};
  request.settings.width = 64;
  request.settings.height = 48;
  request.settings.samplesPerAxis = 3;
  request.settings.tracer = TracerKind::Reference;
  auto pool = makeThreadPool(0);
  FrameBuffers reference, fast;
  Renderer(scene).render(request, reference, *pool);
  request.settings.tracer = TracerKind::Fast;
  FrameStats stats = Renderer(scene).render(request, fast, *pool);
  EXPECT_EQ(stats.counters.primaryRays, 64u * 48u * 9u);
  EXPECT_LE(fractionOff(fast.image, reference.image), 0.001);
}

struct Rendered {
  Image8 image;
  FrameStats stats;
};

Rendered renderScene(const char* name, void (*tweak)(RenderSettings&)) {
  static std::map<std::string, std::shared_ptr<const Scene>> cache;
  auto& scene = cache[name];
  if (!scene)
    scene = std::make_shared<const Scene>(loadScene(kScenes / (std::string(name) + ".json")));
  const CameraSpec& c = scene->camera;
  FrameRequest request{*Camera::lookAt(c.eye, c.target, c.up, c.fovY), {}, 0};
  request.settings.width = 160;
  request.settings.height = 120;
  request.settings.maxDepth = scene->maxDepth;
  tweak(request.settings);
  auto pool = makeThreadPool(1);
  FrameBuffers out;
  FrameStats stats = Renderer(scene).render(request, out, *pool);
  return {out.image, stats};
}

// In the room of scene 2 (walls not skipped by shadow volumes) a shadowed
// packet is stopped by the cached sphere before the five walls are tried.
TEST(Techniques, ShadowCacheKeepsThePictureAndSavesTests) {
  Rendered on = renderScene("mirrors", [](RenderSettings& s) {
    s.shadowVolumes = false;
    s.shadowCache = true;
  });
  Rendered off = renderScene("mirrors", [](RenderSettings& s) {
    s.shadowVolumes = false;
    s.shadowCache = false;
  });
  EXPECT_EQ(on.image.pixels, off.image.pixels);
  EXPECT_EQ(on.stats.counters.shadowRays, off.stats.counters.shadowRays);
  EXPECT_LT(on.stats.counters.intersectionTests, off.stats.counters.intersectionTests);
}

// Scene 1's thousand spheres get a light buffer (render/fast/light_buffer.h);
// its shadow rays look them up there instead of walking the BVH, and find
// the same shadows but for rounding at their very ends.
TEST(Techniques, LightBuffersKeepThePicture) {
  Rendered on = renderScene("spheres", [](RenderSettings&) {});
  Rendered off = renderScene("spheres", [](RenderSettings& s) { s.lightBuffers = false; });
  EXPECT_LE(fractionOff(on.image, off.image), 0.0005);
  size_t same = 0;
  for (size_t i = 0; i < on.image.pixels.size(); ++i)
    same += on.image.pixels[i] == off.image.pixels[i];
  EXPECT_GE(double(same), 0.9995 * double(on.image.pixels.size()));
  EXPECT_EQ(on.stats.counters.shadowRays, off.stats.counters.shadowRays);
  // The buffer answered: its lists test other spheres than the walk's leaves.
  EXPECT_NE(on.stats.counters.intersectionTests, off.stats.counters.intersectionTests);
}

// Scene 2's lights are inside its room of planes: no wall can shadow them.
TEST(Techniques, ShadowVolumesKeepThePictureAndSkipTheWalls) {
  Rendered on = renderScene("mirrors", [](RenderSettings&) {});
  Rendered off = renderScene("mirrors", [](RenderSettings& s) { s.shadowVolumes = false; });
  EXPECT_EQ(on.image.pixels, off.image.pixels);
  EXPECT_EQ(on.stats.counters.shadowRays, off.stats.counters.shadowRays);
  // Five walls per shadow ray no longer tested.
  EXPECT_LT(on.stats.counters.intersectionTests + 4 * on.stats.counters.shadowRays,
            off.stats.counters.intersectionTests);
}

/// The per-frame techniques of thesis 3.1.1, 3.1.2 and 3.1.4, each off in turn.
struct Switches {
  const char* name;
  bool precompute, eyeAtOrigin, screenBounds;
};

constexpr Switches kSwitches[] = {{"all on", true, true, true},
                                  {"no precompute", false, true, true},
                                  {"no eye at origin", true, false, true},
                                  {"no screen bounds", true, true, false},
                                  {"all off", false, false, false}};

class SwitchesMatchReference : public testing::TestWithParam<const char*> {};

TEST_P(SwitchesMatchReference, OnAndOff) {
  auto scene =
      std::make_shared<const Scene>(loadScene(kScenes / (std::string(GetParam()) + ".json")));
  FrameRequest request = smallRequest(*scene);
  auto pool = makeThreadPool(0);
  FrameBuffers reference = referenceFrame(scene, request, *pool);
  request.settings.tracer = TracerKind::Fast;
  for (const Switches& v : kSwitches)
    for (int packetWidth : {16, 8}) {
      request.settings.precompute = v.precompute;
      request.settings.eyeAtOrigin = v.eyeAtOrigin;
      request.settings.screenBounds = v.screenBounds;
      request.settings.packetWidth = packetWidth;
      FrameBuffers fast;
      Renderer(scene).render(request, fast, *pool);
      EXPECT_LE(fractionOff(fast.image, reference.image), 0.001)
          << GetParam() << ": " << v.name << ", packet width " << packetWidth;
    }
}

INSTANTIATE_TEST_SUITE_P(ThesisScenes, SwitchesMatchReference,
                         testing::Values("spheres", "mirrors", "textured"),
                         [](const auto& param) { return std::string(param.param); });

// One renderer through frames that change camera and switches: the
// per-frame terms follow (Renderer keeps them while nothing changes).
TEST(Techniques, PerFrameTermsFollowTheCameraAndTheSwitches) {
  auto scene = std::make_shared<const Scene>(loadScene(kScenes / "spheres.json"));
  const CameraSpec& c = scene->camera;
  auto pool = makeThreadPool(1);
  Renderer kept(scene);
  for (int frame = 0; frame < 4; ++frame) {
    const Vec3 eye = c.eye + Vec3{float(frame % 2), 0, 0};
    FrameRequest request{*Camera::lookAt(eye, c.target, c.up, c.fovY), {}, 0};
    request.settings.width = 96;
    request.settings.height = 64;
    request.settings.maxDepth = scene->maxDepth;
    request.settings.screenBounds = frame < 2;
    request.settings.precompute = frame != 1;
    FrameBuffers again, fresh;
    kept.render(request, again, *pool);
    Renderer(scene).render(request, fresh, *pool);
    EXPECT_EQ(again.image.pixels, fresh.image.pixels) << "frame " << frame;
  }
}

// Scene 1's thousand spheres: a tile's primary packets test only the
// spheres projected onto it, not those of the BVH leaves their rays cross.
TEST(Techniques, ScreenBoundsKeepThePictureAndSaveTests) {
  Rendered on = renderScene("spheres", [](RenderSettings& s) { s.shadows = false; });
  Rendered off = renderScene("spheres", [](RenderSettings& s) {
    s.shadows = false;
    s.screenBounds = false;
  });
  EXPECT_LE(fractionOff(on.image, off.image), 0.001);
  EXPECT_EQ(on.stats.counters.primaryRays, off.stats.counters.primaryRays);
  EXPECT_LT(on.stats.counters.intersectionTests, off.stats.counters.intersectionTests);
}

// A reference frame moves the world but compiles no fast scene: the next
// fast frame must not reuse the one compiled for an earlier time.
TEST(FastTracer, SwitchingTracersMidAnimationKeepsTheFrameTime) {
  auto scene = std::make_shared<const Scene>(loadScene(kScenes / "mirrors.json"));
  ASSERT_TRUE(scene->animated());
  const CameraSpec& c = scene->camera;
  auto at = [&](double time, TracerKind tracer) {
    FrameRequest r{*Camera::lookAt(c.eye, c.target, c.up, c.fovY), {}, time};
    r.settings.width = 80;
    r.settings.height = 60;
    r.settings.maxDepth = scene->maxDepth;
    r.settings.tracer = tracer;
    return r;
  };
  auto pool = makeThreadPool(1);
  Renderer switching(scene);
  FrameBuffers out;
  switching.render(at(0, TracerKind::Fast), out, *pool);
  for (double time : {1.0, 2.0}) {
    switching.render(at(time, TracerKind::Reference), out, *pool);
    switching.render(at(time, TracerKind::Fast), out, *pool);
    FrameBuffers fresh;
    Renderer(scene).render(at(time, TracerKind::Fast), fresh, *pool);
    EXPECT_EQ(out.image.pixels, fresh.image.pixels) << "time " << time;
  }
  switching.render(at(3, TracerKind::Reference), out, *pool);
  switching.render(at(4, TracerKind::Fast), out, *pool);
  FrameBuffers fresh;
  Renderer(scene).render(at(4, TracerKind::Fast), fresh, *pool);
  EXPECT_EQ(out.image.pixels, fresh.image.pixels) << "time 4";
}

}  // namespace
}  // namespace paprsek
