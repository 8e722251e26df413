#pragma once
// One probe run: connect, set settings and scene, drive the camera along
// the script, collect frames until the limit, save the chosen ones.

#include <optional>
#include <string>
#include <vector>

#include "probe/camera_script.h"
#include "probe/client.h"
#include "probe/report.h"

namespace paprsek::probe {

struct RunOptions {
  ClientOptions client;
  std::optional<std::string> scene;  // a name from Welcome, or an index
  std::optional<Pose> camera;        // default: the scene's
  std::vector<proto::SettingEntry> settings;
  std::vector<ScriptStep> script;  // empty: a still camera
  bool endWithScript = false;      // stop when the script ends
  std::optional<size_t> frames;
  std::optional<double> seconds;
  double cameraRate = 60;    // camera messages per second while moving
  std::vector<size_t> save;  // frame indices (arrival order) to save
  bool saveLast = false;
  std::string outDir = ".";
  /// When the connection is lost (or the server shuts down), keep trying to
  /// connect again for this many seconds, then carry on where it was.
  std::optional<double> reconnectSeconds;
  /// A run that ends on its frame count alone gives up, with an error, when
  /// no frame arrives for this many seconds: a still camera on a scene that
  /// does not move gets its draft and refinements and then nothing more,
  /// and a stalled server sends nothing.
  double frameTimeoutSeconds = 20;
};

/// Runs and reports; failures are in the report's error (and rethrown
/// never), so partial measurements survive.
Report runProbe(const RunOptions& options);

}  // namespace paprsek::probe
