#pragma once
// The client's keys: which key does what, with the names the help overlay
// and input scripts use. Flying keys (WASD, Q/E) are held, not actions.

#include <optional>
#include <span>
#include <string_view>

namespace paprsek::client {

enum class Action {
  Quit,           // Esc
  Help,           // H
  Scene1,         // 1
  Scene2,         // 2
  Scene3,         // 3
  Textures,       // T
  CycleGrid,      // M
  GridLines,      // G
  ToggleMode,     // Tab: jpeg / grid
  DepthUp,        // +
  DepthDown,      // -
  Refinement,     // R
  Pause,          // Space: the animation
  Screenshot,     // P
  Fullscreen,     // F11
  Orbit,          // O: orbit around the point ahead instead of flying
  SettingsPanel,  // F1
  ResetCamera,    // C: the scene's own camera
};

struct KeyBinding {
  int glfwKey;
  std::string_view name;         // as scripts write it: "M", "Tab", "F11"
  std::optional<Action> action;  // nothing for held flying keys
  std::string_view help;
};

/// Every key the client reacts to, in help order.
std::span<const KeyBinding> keyBindings();
/// The action of a GLFW key; nothing when the key has none.
std::optional<Action> actionForKey(int glfwKey);
/// A GLFW key by its name (case-insensitive); nothing for an unknown name.
std::optional<int> keyByName(std::string_view name);

}  // namespace paprsek::client
