#pragma once
// The camera the user flies: mouse-look (yaw about the scene's up, pitch
// about the camera's right, kept off the poles), WASD/QE flying in the
// camera's frame, an orbit mode that circles a pivot ahead of the eye, and
// the scroll wheel for the field of view. Starts from, and resets to, the
// scene's own camera exactly as the server sent it.

#include <glm/vec3.hpp>

#include "protocol/camera.h"

namespace paprsek::client {

class CameraController {
 public:
  static constexpr float kMinFov = 10, kMaxFov = 120;  // degrees
  static constexpr float kMaxPitch = 89;               // degrees off the horizon
  static constexpr float kOrbitDistance = 5;           // scene units to the pivot

  void reset(const proto::WireCamera& camera);
  const proto::WireCamera& camera() const { return camera_; }

  /// Turns the view (degrees; positive yaw to the right, pitch up).
  void look(float yawDeg, float pitchDeg);
  /// Moves in the camera's frame: right, up (the scene's up), forward.
  void fly(glm::vec3 rightUpForward);
  /// Circles the pivot (degrees), keeping the eye's distance to it.
  void orbit(float yawDeg, float pitchDeg);
  /// Orbit mode: the pivot is the point `distance` ahead of the eye.
  void setOrbitPivot(float distance);
  /// Scroll steps: positive narrows the view (zooms in).
  void zoom(float steps);

  bool orbiting() const { return orbiting_; }
  void setOrbiting(bool on);

 private:
  glm::vec3 forward() const;
  void setForward(glm::vec3 f);

  proto::WireCamera camera_;
  glm::vec3 up_{0, 1, 0};  // the scene's up; yaw turns about it
  glm::vec3 pivot_{0};
  bool orbiting_ = false;
};

}  // namespace paprsek::client
