#include "input/camera_controller.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/trigonometric.hpp>

namespace paprsek::client {
namespace {

glm::vec3 toGlm(const proto::Vec3f& v) { return {v[0], v[1], v[2]}; }
proto::Vec3f toWire(glm::vec3 v) { return {v.x, v.y, v.z}; }

/// `v` turned by yaw about `up` and pitch about the right vector, with the
/// pitch clamped so `v` never reaches `up` (forward and up must not align).
glm::vec3 turned(glm::vec3 v, glm::vec3 up, float yawDeg, float pitchDeg) {
  float length = glm::length(v);
  glm::vec3 f = v / length;
  float pitchNow = glm::degrees(std::asin(std::clamp(glm::dot(f, up), -1.0f, 1.0f)));
  float pitch =
      std::clamp(pitchNow + pitchDeg, -CameraController::kMaxPitch, CameraController::kMaxPitch) -
      pitchNow;
  glm::vec3 right = glm::normalize(glm::cross(f, up));
  glm::quat q =
      glm::angleAxis(glm::radians(-yawDeg), up) * glm::angleAxis(glm::radians(pitch), right);
  return q * v;
}

}  // namespace

void CameraController::reset(const proto::WireCamera& camera) {
  camera_ = camera;
  up_ = glm::normalize(toGlm(camera.up));
  if (orbiting_) setOrbitPivot(kOrbitDistance);
}

glm::vec3 CameraController::forward() const { return glm::normalize(toGlm(camera_.forward)); }

void CameraController::setForward(glm::vec3 f) {
  camera_.forward = toWire(glm::normalize(f));
  camera_.up = toWire(up_);
}

void CameraController::look(float yawDeg, float pitchDeg) {
  if (yawDeg == 0 && pitchDeg == 0) return;
  setForward(turned(forward(), up_, yawDeg, pitchDeg));
}

void CameraController::fly(glm::vec3 rightUpForward) {
  if (rightUpForward == glm::vec3(0)) return;
  glm::vec3 f = forward();
  glm::vec3 right = glm::normalize(glm::cross(f, up_));
  glm::vec3 move = right * rightUpForward.x + up_ * rightUpForward.y + f * rightUpForward.z;
  camera_.eye = toWire(toGlm(camera_.eye) + move);
  pivot_ += move;
}

void CameraController::orbit(float yawDeg, float pitchDeg) {
  if (yawDeg == 0 && pitchDeg == 0) return;
  glm::vec3 fromPivot = toGlm(camera_.eye) - pivot_;
  // Turning the eye's offset the opposite way keeps the pivot in view.
  glm::vec3 offset = -turned(-fromPivot, up_, yawDeg, pitchDeg);
  camera_.eye = toWire(pivot_ + offset);
  setForward(-offset);
}

void CameraController::setOrbitPivot(float distance) {
  pivot_ = toGlm(camera_.eye) + forward() * distance;
}

void CameraController::setOrbiting(bool on) {
  orbiting_ = on;
  if (on) setOrbitPivot(kOrbitDistance);
}

void CameraController::zoom(float steps) {
  camera_.fovY = std::clamp(camera_.fovY * std::pow(0.9f, steps), kMinFov, kMaxFov);
}

}  // namespace paprsek::client
