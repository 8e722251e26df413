// The client's input side: keys, mouse and script steps become camera and
// settings changes, all through act() and send().

#include <GLFW/glfw3.h>

#include "app/client_app.h"
#include "net/clock.h"

namespace paprsek::client {
namespace {

constexpr float kLookDegreesPerPixel = 0.2f;
constexpr float kFlySpeed = 2.5f;  // scene units per second; Shift: 4x

}  // namespace

void ClientApp::onKey(int glfwKey, bool pressed) {
  if (!pressed) return;
  if (auto action = actionForKey(glfwKey)) act(*action);
}

void ClientApp::pressKey(int glfwKey) { onKey(glfwKey, true); }

void ClientApp::onMouseDrag(double dx, double dy) {
  float yaw = float(dx) * kLookDegreesPerPixel, pitch = -float(dy) * kLookDegreesPerPixel;
  if (camera_.orbiting())
    orbitBy(yaw, pitch);
  else
    lookBy(yaw, pitch);
}

void ClientApp::onScroll(double steps) {
  camera_.zoom(float(steps));
  cameraChanged();
}

void ClientApp::onResize(int width, int height) {
  // Ask for the new size once the user stops dragging the border.
  resizeDue_ = {width, height};
  resizeAt_ = std::chrono::steady_clock::now() + std::chrono::milliseconds(150);
}

void ClientApp::resizeWindow(int width, int height) {
  window_.setSize(width, height);
  // Due at once, so a script's next wait counts it; onResize brings the
  // size the window system actually made.
  onResize(width, height);
}

void ClientApp::cameraChanged() {
  link_.outgoing().setCamera(camera_.camera(), clientNowUs());
  link_.flush();
}

void ClientApp::flyFromHeldKeys(double seconds) {
  glm::vec3 move(0);
  move.x = float(window_.keyHeld(GLFW_KEY_D)) - float(window_.keyHeld(GLFW_KEY_A));
  move.y = float(window_.keyHeld(GLFW_KEY_E)) - float(window_.keyHeld(GLFW_KEY_Q));
  move.z = float(window_.keyHeld(GLFW_KEY_W)) - float(window_.keyHeld(GLFW_KEY_S));
  if (move == glm::vec3(0)) return;
  float speed = kFlySpeed * (window_.shiftHeld() ? 4.0f : 1.0f);
  flyBy(move.x * speed * float(seconds), move.y * speed * float(seconds),
        move.z * speed * float(seconds));
}

void ClientApp::flyBy(float right, float up, float forward) {
  camera_.fly({right, up, forward});
  cameraChanged();
}

void ClientApp::lookBy(float yawDeg, float pitchDeg) {
  camera_.look(yawDeg, pitchDeg);
  cameraChanged();
}

void ClientApp::orbitBy(float yawDeg, float pitchDeg) {
  camera_.orbit(yawDeg, pitchDeg);
  cameraChanged();
}

void ClientApp::setFov(float degrees) {
  proto::WireCamera c = camera_.camera();
  c.fovY = degrees;
  camera_.reset(c);
  cameraChanged();
}

void ClientApp::changeSetting(const proto::SettingEntry& entry) { send({entry}); }

void ClientApp::saveScreenshot(const std::string& path) { shotsDue_.push_back(path); }

void ClientApp::quit() { quitting_ = true; }

void ClientApp::send(const std::vector<proto::SettingEntry>& entries) {
  settings_.apply(entries);
  link_.outgoing().changeSettings(entries);
  link_.flush();
  std::string line = "sent";
  for (const auto& e : entries)
    line += " " + std::string(proto::findSetting(uint16_t(e.key))->name) + "=" +
            proto::valueText(e.value);
  printEvent(line);
}

void ClientApp::apply(const Change& change) {
  if (auto* entries = std::get_if<std::vector<proto::SettingEntry>>(&change))
    send(*entries);
  else
    notice(std::get<Unavailable>(change).text, false);
}

void ClientApp::switchScene(size_t index) {
  if (!welcome_ || index >= welcome_->scenes.size()) {
    notice("the server has " + std::to_string(welcome_ ? welcome_->scenes.size() : 0) +
               " scenes, no scene " + std::to_string(index + 1),
           false);
    return;
  }
  scene_ = uint16_t(index);
  link_.outgoing().selectScene(scene_);
  camera_.reset(welcome_->scenes[index].camera);  // the scene's own view
  cameraChanged();
}

void ClientApp::act(Action action) {
  bool serverHasGrid = welcome_ && (welcome_->capabilities & proto::kCapGrid);
  switch (action) {
    case Action::Quit:
      quitting_ = true;
      break;
    case Action::Help:
      showHelp_ = !showHelp_;
      break;
    case Action::Scene1:
      switchScene(0);
      break;
    case Action::Scene2:
      switchScene(1);
      break;
    case Action::Scene3:
      switchScene(2);
      break;
    case Action::Textures:
      apply(settings_.toggle("textures"));
      break;
    case Action::CycleGrid:
      apply(settings_.cycleGrid());
      break;
    case Action::GridLines:
      gridLines_ = !gridLines_;
      for (auto& [mode, view] : views_) view->showGridLines(gridLines_);
      if (!serverHasGrid) notice("grid lines show in grid mode, which this server lacks", false);
      break;
    case Action::ToggleMode:
      apply(settings_.toggleMode(serverHasGrid));
      break;
    case Action::DepthUp:
      apply(settings_.stepDepth(+1));
      break;
    case Action::DepthDown:
      apply(settings_.stepDepth(-1));
      break;
    case Action::Refinement:
      apply(settings_.toggle("refinement"));
      break;
    case Action::Pause:
      apply(settings_.toggle("animation_paused"));
      break;
    case Action::Screenshot:
      saveScreenshot("paprsek-" + std::to_string(clientNowUs() / 1000) + ".png");
      break;
    case Action::Fullscreen:
      window_.toggleFullscreen();
      break;
    case Action::Orbit:
      camera_.setOrbiting(!camera_.orbiting());
      break;
    case Action::SettingsPanel:
      showPanel_ = !showPanel_;
      break;
    case Action::ResetCamera:
      if (welcome_ && scene_ < welcome_->scenes.size()) {
        camera_.reset(welcome_->scenes[scene_].camera);
        cameraChanged();
      }
      break;
  }
}

}  // namespace paprsek::client
