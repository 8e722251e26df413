#include "render/core/camera.h"

#include <gtest/gtest.h>

#include <cmath>

#include "render/core/settings.h"

namespace paprsek {
namespace {

TEST(Camera, CentreRayLooksAtTarget) {
  auto cam = Camera::lookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 60);
  ASSERT_TRUE(cam);
  Ray r = cam->ray(50, 50, 100, 100);
  EXPECT_NEAR(r.dir.x, 0, 1e-6);
  EXPECT_NEAR(r.dir.y, 0, 1e-6);
  EXPECT_NEAR(r.dir.z, -1, 1e-6);
  EXPECT_EQ(r.origin, (Vec3{0, 0, 5}));
}

TEST(Camera, TopEdgeRaySpansHalfTheVerticalFov) {
  auto cam = Camera::lookAt({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 90);
  ASSERT_TRUE(cam);
  Ray r = cam->ray(100, 0, 200, 100);  // top edge, horizontal centre
  EXPECT_NEAR(r.dir.y / -r.dir.z, 1.0, 1e-5);  // tan(45 degrees)
  Ray side = cam->ray(200, 50, 200, 100);  // right edge: aspect 2
  EXPECT_NEAR(side.dir.x / -side.dir.z, 2.0, 1e-5);
}

TEST(Camera, RejectsDegenerateViews) {
  EXPECT_FALSE(Camera::lookAt({1, 1, 1}, {1, 1, 1}, {0, 1, 0}, 60));
  EXPECT_FALSE(Camera::lookAt({0, 0, 0}, {0, 5, 0}, {0, 1, 0}, 60));
  EXPECT_FALSE(Camera::lookAt({0, 0, 0}, {0, 0, 1}, {0, 1, 0}, 0));
  EXPECT_FALSE(Camera::lookAt({0, 0, 0}, {0, 0, 1}, {0, 1, 0}, 180));
  EXPECT_FALSE(Camera::lookAt({NAN, 0, 0}, {0, 0, 1}, {0, 1, 0}, 60));
  EXPECT_EQ(*Camera::lookAtError({0, 0, 0}, {0, 0, 1}, {0, 1, 0}, 0),
            "camera: fov must be in (0, 180) degrees");
}

TEST(RenderSettings, ValidationNamesTheField) {
  RenderSettings s;
  EXPECT_FALSE(s.validate());
  s.width = 0;
  EXPECT_EQ(*s.validate(), "width: expected 1..8192, got 0");
  s = {};
  s.maxDepth = 17;
  EXPECT_EQ(*s.validate(), "max depth: expected 0..16, got 17");
  s = {};
  s.samplesPerAxis = 0;
  EXPECT_EQ(*s.validate(), "samples per axis: expected 1..8, got 0");
}

}  // namespace
}  // namespace paprsek
