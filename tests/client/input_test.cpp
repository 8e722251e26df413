// Keys, the camera controller and input scripts.

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <cmath>

#include "input/camera_controller.h"
#include "input/input_script.h"
#include "input/key_map.h"

namespace paprsek::client {
namespace {

TEST(KeyMap, EveryThesisKeyHasItsAction) {
  EXPECT_EQ(actionForKey(GLFW_KEY_ESCAPE), Action::Quit);
  EXPECT_EQ(actionForKey(GLFW_KEY_M), Action::CycleGrid);
  EXPECT_EQ(actionForKey(GLFW_KEY_TAB), Action::ToggleMode);
  EXPECT_EQ(actionForKey(GLFW_KEY_3), Action::Scene3);
  EXPECT_EQ(actionForKey(GLFW_KEY_F11), Action::Fullscreen);
  EXPECT_EQ(actionForKey(GLFW_KEY_W), std::nullopt);  // held, not an action
  EXPECT_EQ(keyByName("tab"), GLFW_KEY_TAB);
  EXPECT_EQ(keyByName("Space"), GLFW_KEY_SPACE);
  EXPECT_EQ(keyByName("nope"), std::nullopt);
}

proto::WireCamera lookingDownZ() {
  proto::WireCamera c;
  c.eye = {0, 1, 5};
  c.forward = {0, 0, -1};
  c.up = {0, 1, 0};
  c.fovY = 60;
  return c;
}

TEST(CameraController, KeepsTheSceneCameraExactlyUntilMoved) {
  CameraController cc;
  proto::WireCamera c = lookingDownZ();
  c.forward = {0.1f, -0.2f, -3};  // not unit length: kept as sent
  cc.reset(c);
  cc.look(0, 0);
  cc.fly({0, 0, 0});
  EXPECT_EQ(cc.camera(), c);
}

TEST(CameraController, YawTurnsRightAndFlyingFollowsTheView) {
  CameraController cc;
  cc.reset(lookingDownZ());
  cc.look(90, 0);
  EXPECT_NEAR(cc.camera().forward[0], 1, 1e-5);
  EXPECT_NEAR(cc.camera().forward[2], 0, 1e-5);
  cc.fly({0, 0, 2});  // forward is now +x
  EXPECT_NEAR(cc.camera().eye[0], 2, 1e-5);
  EXPECT_NEAR(cc.camera().eye[2], 5, 1e-5);
  cc.fly({0, 1, 0});
  EXPECT_NEAR(cc.camera().eye[1], 2, 1e-5);
}

TEST(CameraController, PitchStopsShortOfThePoles) {
  CameraController cc;
  cc.reset(lookingDownZ());
  cc.look(0, 200);
  float pitch = std::asin(cc.camera().forward[1]) * 180 / float(M_PI);
  EXPECT_NEAR(pitch, CameraController::kMaxPitch, 1e-3);
  EXPECT_EQ(proto::cameraError(cc.camera()), std::nullopt);
}

TEST(CameraController, OrbitKeepsThePivotAheadAndItsDistance) {
  CameraController cc;
  cc.reset(lookingDownZ());
  cc.setOrbiting(true);  // pivot 5 ahead: (0, 1, 0)
  cc.orbit(90, 0);
  const auto& c = cc.camera();
  float distance = std::hypot(c.eye[0], c.eye[1] - 1, c.eye[2]);
  EXPECT_NEAR(distance, CameraController::kOrbitDistance, 1e-4);
  // Still looking at the pivot.
  EXPECT_NEAR(c.eye[0] + c.forward[0] * 5, 0, 1e-4);
  EXPECT_NEAR(c.eye[2] + c.forward[2] * 5, 0, 1e-4);
  EXPECT_GT(std::abs(c.eye[0]), 4.9f);  // moved a quarter circle
}

TEST(CameraController, ZoomNarrowsTheViewWithinLimits) {
  CameraController cc;
  cc.reset(lookingDownZ());
  cc.zoom(1);
  EXPECT_NEAR(cc.camera().fovY, 54, 1e-4);
  cc.zoom(-100);
  EXPECT_EQ(cc.camera().fovY, CameraController::kMaxFov);
}

TEST(InputScript, ParsesEveryStep) {
  auto steps = parseInputScript(
      "# a comment\nwait 0.5\nframes 3\nsynced\nkey M\nmove 0 0 1.5\nlook 10 -5\n"
      "orbit 30 0\nfov 45\nset shadows=false\nshot out.png\nresize 800 600\nquit\n",
      "s.txt");
  ASSERT_EQ(steps.size(), 12u);
  EXPECT_EQ(steps[0].kind, ScriptStep::Kind::Wait);
  EXPECT_EQ(steps[0].values[0], 0.5);
  EXPECT_EQ(steps[3].key, GLFW_KEY_M);
  EXPECT_EQ(steps[4].values[2], 1.5);
  EXPECT_EQ(steps[8].text, "shadows=false");
  EXPECT_EQ(steps[9].text, "out.png");
  EXPECT_EQ(steps[9].line, 11);
  EXPECT_EQ(steps[10].kind, ScriptStep::Kind::Resize);
  EXPECT_EQ(steps[10].values[0], 800);
  EXPECT_EQ(steps[10].values[1], 600);
}

std::string scriptError(const char* text) {
  try {
    parseInputScript(text, "s.txt");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(InputScript, ErrorsNameTheLineAndTheProblem) {
  EXPECT_EQ(scriptError("wait 1\njump 3\n"), "s.txt:2: unknown step 'jump'");
  EXPECT_EQ(scriptError("key Z\n"), "s.txt:1: unknown key 'Z'");
  EXPECT_EQ(scriptError("move 1 2\n"), "s.txt:1: 'move' takes 3 numbers, got 2");
  EXPECT_EQ(scriptError("wait soon\n"), "s.txt:1: 'soon' is not a number");
  EXPECT_EQ(scriptError("fov 0\n"), "s.txt:1: fov must be in (0, 180) degrees");
  EXPECT_EQ(scriptError("resize 800 0.5\n"),
            "s.txt:1: a window size must be whole pixels in 1..4096");
  EXPECT_EQ(scriptError("set warp=9\n").rfind("s.txt:1: ", 0), 0u);
}

}  // namespace
}  // namespace paprsek::client
