#pragma once
// Runs an input script (input/input_script.h) against the window, one step
// after another; waits hold the script until their condition is met.

#include <chrono>
#include <string>
#include <vector>

#include "input/input_script.h"
#include "protocol/settings.h"

namespace paprsek::client {

/// What a script can do and observe; the window implements it with the
/// same code paths as the user's input.
class ScriptTarget {
 public:
  virtual ~ScriptTarget() = default;
  virtual uint64_t framesShown() const = 0;
  /// A frame of the newest camera, settings and scene has been shown.
  virtual bool synced() const = 0;
  virtual void pressKey(int glfwKey) = 0;
  virtual void flyBy(float right, float up, float forward) = 0;
  virtual void lookBy(float yawDeg, float pitchDeg) = 0;
  virtual void orbitBy(float yawDeg, float pitchDeg) = 0;
  virtual void setFov(float degrees) = 0;
  virtual void resizeWindow(int width, int height) = 0;
  virtual void changeSetting(const proto::SettingEntry& entry) = 0;
  virtual void saveScreenshot(const std::string& path) = 0;
  virtual void quit() = 0;
};

class ScriptRunner {
 public:
  explicit ScriptRunner(std::vector<ScriptStep> steps) : steps_(std::move(steps)) {}
  /// Runs every step that is due now.
  void tick(ScriptTarget& target);
  bool done() const { return next_ >= steps_.size(); }

 private:
  /// True when the wait at the current step is over.
  bool waitOver(const ScriptStep& step, ScriptTarget& target);
  void run(const ScriptStep& step, ScriptTarget& target);

  std::vector<ScriptStep> steps_;
  size_t next_ = 0;
  bool waiting_ = false;  // the current step's wait has begun
  std::chrono::steady_clock::time_point waitStart_;
  uint64_t framesAtStart_ = 0;
};

}  // namespace paprsek::client
