#include "app/script_runner.h"

namespace paprsek::client {

using Kind = ScriptStep::Kind;

bool ScriptRunner::waitOver(const ScriptStep& step, ScriptTarget& target) {
  if (!waiting_) {
    waiting_ = true;
    waitStart_ = std::chrono::steady_clock::now();
    framesAtStart_ = target.framesShown();
  }
  switch (step.kind) {
    case Kind::Wait:
      return std::chrono::steady_clock::now() - waitStart_ >=
             std::chrono::duration<double>(step.values[0]);
    case Kind::Frames:
      return target.framesShown() - framesAtStart_ >= uint64_t(step.values[0]);
    case Kind::Synced:
      return target.synced();
    default:
      return true;
  }
}

void ScriptRunner::run(const ScriptStep& s, ScriptTarget& target) {
  switch (s.kind) {
    case Kind::Key:
      target.pressKey(s.key);
      break;
    case Kind::Move:
      target.flyBy(float(s.values[0]), float(s.values[1]), float(s.values[2]));
      break;
    case Kind::Look:
      target.lookBy(float(s.values[0]), float(s.values[1]));
      break;
    case Kind::Orbit:
      target.orbitBy(float(s.values[0]), float(s.values[1]));
      break;
    case Kind::Fov:
      target.setFov(float(s.values[0]));
      break;
    case Kind::Resize:
      target.resizeWindow(int(s.values[0]), int(s.values[1]));
      break;
    case Kind::Set:
      target.changeSetting(proto::parseSettingText(s.text));
      break;
    case Kind::Shot:
      target.saveScreenshot(s.text);
      break;
    case Kind::Quit:
      target.quit();
      break;
    case Kind::Wait:
    case Kind::Frames:
    case Kind::Synced:
      break;
  }
}

void ScriptRunner::tick(ScriptTarget& target) {
  while (!done()) {
    const ScriptStep& step = steps_[next_];
    if (!waitOver(step, target)) return;
    waiting_ = false;
    ++next_;
    run(step, target);
    // A change takes effect in a later frame: the next wait starts after it.
    // A shot is of the next frame drawn, before any step after it.
    if (step.kind == Kind::Key || step.kind == Kind::Set || step.kind == Kind::Resize ||
        step.kind == Kind::Shot || step.kind == Kind::Quit)
      return;
  }
}

}  // namespace paprsek::client
