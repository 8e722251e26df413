#pragma once
// The probe's small camera script: one step per line, run in order.
//
//   still SECONDS                       hold the camera
//   orbit SECONDS [period=S] [center=X,Y,Z]
//                                       circle `center` (default: the
//                                       target), looking at it, S seconds a
//                                       turn (default SECONDS), at the
//                                       current radius and height
//   fly SECONDS to=X,Y,Z [look=X,Y,Z]   move the eye in a straight line,
//                                       looking at `look` (default: the
//                                       current target)
//   set NAME=VALUE                      change a setting (docs/PROTOCOL.md)
//   scene NAME                          switch scenes (and to its camera)
//
// '#' starts a comment. Steps with a duration take it in seconds.

#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "protocol/camera.h"
#include "protocol/settings.h"

namespace paprsek::probe {

struct Pose {
  proto::Vec3f eye{0, 0, 5};
  proto::Vec3f target{0, 0, 0};
};

struct ScriptStep {
  enum class Kind { Still, Orbit, Fly, Set, Scene };
  Kind kind = Kind::Still;
  double seconds = 0;
  double period = 0;          // orbit: seconds per turn
  proto::Vec3f to{}, look{};  // fly; look is also an orbit's centre
  bool hasLook = false;
  std::optional<proto::SettingEntry> setting;
  std::string scene;
};

/// Parses a script; throws std::invalid_argument naming the line.
std::vector<ScriptStep> parseScript(std::string_view text);

/// Walks a script in time: where the camera is and which instant steps
/// (set, scene) have come due.
class ScriptRunner {
 public:
  ScriptRunner(std::vector<ScriptStep> steps, Pose start);

  struct State {
    Pose pose;
    bool moving = false;
    bool finished = false;
  };
  /// Advances to `t` seconds from the start; instant steps passed on the
  /// way are appended to `events` in order.
  State advance(double t, std::vector<ScriptStep>& events);
  /// After a scene switch: continue from that scene's camera.
  void resetPose(Pose pose) { start_ = pose; }

 private:
  Pose poseIn(const ScriptStep& step, double local) const;
  Pose endOf(const ScriptStep& step) const { return poseIn(step, step.seconds); }

  std::vector<ScriptStep> steps_;
  size_t current_ = 0;
  double stepStart_ = 0;
  Pose start_;  // the pose at the current step's start
};

inline constexpr double kForever = std::numeric_limits<double>::infinity();

}  // namespace paprsek::probe
