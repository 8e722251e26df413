// Motion offsets at known times, and motions as the scene loader reads them.

#include "render/scene/motion.h"

#include <gtest/gtest.h>

#include "render/scene/scene_loader.h"

namespace paprsek {
namespace {

void expectNear(Vec3 a, Vec3 b, float tolerance = 1e-5f) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

Motion orbit() {
  Motion m;
  m.kind = Motion::Kind::Orbit;
  m.center = {0, 0, 0};
  m.axis = {0, 1, 0};
  m.period = 4;
  return m;
}

TEST(Motion, OrbitTurnsRightHandedAboutTheAxis) {
  Motion m = orbit();
  Vec3 rest{1, 0, 0};
  expectNear(m.offset(rest, 0), {0, 0, 0});
  expectNear(m.offset(rest, 1), {-1, 0, -1});  // a quarter turn about +y: (0, 0, -1)
  expectNear(m.offset(rest, 2), {-2, 0, 0});
  expectNear(m.offset(rest, 4), {0, 0, 0});
}

TEST(Motion, OrbitAboutAnOffCentreAxisWithPhase) {
  Motion m = orbit();
  m.center = {5, 7, 0};  // the axis is the vertical line through (5, *, 0)
  m.phase = 0.5f;
  Vec3 rest{6, 0, 0};
  expectNear(m.offset(rest, 0), {-2, 0, 0});  // half a turn already at time 0
  expectNear(m.offset(rest, 2), {0, 0, 0});
}

TEST(Motion, OscillateIsASineAlongTheDirection) {
  Motion m;
  m.kind = Motion::Kind::Oscillate;
  m.axis = {0, 0, 1};
  m.amplitude = 3;
  m.period = 4;
  m.phase = 0.25f;
  Vec3 rest{1, 2, 3};  // the offset does not depend on it
  expectNear(m.offset(rest, 0), {0, 0, 3});
  expectNear(m.offset(rest, 1), {0, 0, 0});
  expectNear(m.offset(rest, 2), {0, 0, -3});
  expectNear(m.offset(rest, 4e6 + 2), {0, 0, -3}, 1e-4f);  // precise at large times
}

TEST(Motion, LightPositionFollowsItsMotion) {
  PointLight light;
  light.position = {1, 0, 0};
  light.motion = orbit();
  expectNear(light.positionAt(1), {0, 0, -1});
  light.motion.reset();
  EXPECT_EQ(light.positionAt(1), (Vec3{1, 0, 0}));
}

TEST(Motion, LoaderNormalisesAxisAndDirection) {
  Scene s = parseScene(R"({"objects": [], "lights": [
      {"position": [1, 0, 0], "motion": {"type": "orbit", "center": [0, 0, 0], "axis": [0, 5, 0],
                                         "period": 4}},
      {"position": [0, 0, 0], "motion": {"type": "oscillate", "direction": [0, 0, -2],
                                         "period": 2}}]})",
                       "m.json", "");
  const Motion& o = *s.lights[0].motion;
  EXPECT_EQ(o.axis, (Vec3{0, 1, 0}));
  expectNear(s.lights[0].positionAt(1), {0, 0, -1});
  const Motion& w = *s.lights[1].motion;
  EXPECT_EQ(w.axis, (Vec3{0, 0, -1}));
  EXPECT_EQ(w.amplitude, 1);  // default
  EXPECT_EQ(w.phase, 0);
  expectNear(s.lights[1].positionAt(0.5), {0, 0, -1});  // a quarter period: the peak
}

}  // namespace
}  // namespace paprsek
