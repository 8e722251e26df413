#pragma once
// Scripted input (--script FILE), for automation and the tests: one step a
// line, run in order, each through the same path as the user's own input.
//
//   wait 0.5          seconds
//   frames 3          until 3 more frames are shown
//   synced            until a frame of the newest camera, settings and scene is shown
//   key M             press and release a key, by its help name (M, Tab, F11, Space, 1...)
//   move 0 0 0.5      fly: right, up, forward (scene units)
//   look 10 -5        turn: yaw right, pitch up (degrees)
//   orbit 30 0        circle the pivot ahead (degrees)
//   fov 45            set the field of view (degrees)
//   resize 800 600    resize the window (pixels): the server is asked for frames of its size
//   set shadows=false a protocol setting, by name (docs/PROTOCOL.md)
//   shot out.png      save the picture shown (without the HUD)
//   quit
//
// '#' starts a comment; blank lines are skipped.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace paprsek::client {

struct ScriptStep {
  enum class Kind { Wait, Frames, Synced, Key, Move, Look, Orbit, Fov, Resize, Set, Shot, Quit };
  Kind kind = Kind::Quit;
  double values[3] = {0, 0, 0};
  int key = 0;       // GLFW key, for Key
  std::string text;  // Set: "name=value"; Shot: the path
  int line = 0;
};

/// Throws std::invalid_argument "SOURCE:LINE: what was wrong".
std::vector<ScriptStep> parseInputScript(std::string_view text, std::string_view source);
std::vector<ScriptStep> loadInputScript(const std::filesystem::path& path);

}  // namespace paprsek::client
