#include "input/key_map.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <array>
#include <cctype>

namespace paprsek::client {
namespace {

using A = Action;

const std::array kBindings{
    KeyBinding{GLFW_KEY_ESCAPE, "Esc", A::Quit, "quit"},
    KeyBinding{GLFW_KEY_H, "H", A::Help, "show or hide this help"},
    KeyBinding{GLFW_KEY_1, "1", A::Scene1, "scene 1 (spheres)"},
    KeyBinding{GLFW_KEY_2, "2", A::Scene2, "scene 2 (mirrors)"},
    KeyBinding{GLFW_KEY_3, "3", A::Scene3, "scene 3 (textured)"},
    KeyBinding{GLFW_KEY_T, "T", A::Textures, "textures on or off"},
    KeyBinding{GLFW_KEY_M, "M", A::CycleGrid, "grid 20x15, 40x30, 80x60, 160x120"},
    KeyBinding{GLFW_KEY_G, "G", A::GridLines, "show the grid lines (grid mode)"},
    KeyBinding{GLFW_KEY_TAB, "Tab", A::ToggleMode, "stream mode jpeg or grid"},
    KeyBinding{GLFW_KEY_EQUAL, "+", A::DepthUp, "subdivision depth up"},
    KeyBinding{GLFW_KEY_KP_ADD, "KP+", A::DepthUp, "subdivision depth up"},
    KeyBinding{GLFW_KEY_MINUS, "-", A::DepthDown, "subdivision depth down"},
    KeyBinding{GLFW_KEY_KP_SUBTRACT, "KP-", A::DepthDown, "subdivision depth down"},
    KeyBinding{GLFW_KEY_R, "R", A::Refinement, "refinement of still pictures on or off"},
    KeyBinding{GLFW_KEY_SPACE, "Space", A::Pause, "pause or resume the animation"},
    KeyBinding{GLFW_KEY_P, "P", A::Screenshot, "save a screenshot (PNG)"},
    KeyBinding{GLFW_KEY_F11, "F11", A::Fullscreen, "full screen or window"},
    KeyBinding{GLFW_KEY_O, "O", A::Orbit, "orbit mode: drag circles the point ahead"},
    KeyBinding{GLFW_KEY_F1, "F1", A::SettingsPanel, "settings panel"},
    KeyBinding{GLFW_KEY_C, "C", A::ResetCamera, "back to the scene's camera"},
    KeyBinding{GLFW_KEY_W, "W", std::nullopt, "fly forward (hold; Shift: faster)"},
    KeyBinding{GLFW_KEY_S, "S", std::nullopt, "fly back"},
    KeyBinding{GLFW_KEY_A, "A", std::nullopt, "fly left"},
    KeyBinding{GLFW_KEY_D, "D", std::nullopt, "fly right"},
    KeyBinding{GLFW_KEY_Q, "Q", std::nullopt, "fly down"},
    KeyBinding{GLFW_KEY_E, "E", std::nullopt, "fly up"},
};

bool sameName(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(uint8_t(x)) == std::tolower(uint8_t(y));
         });
}

}  // namespace

std::span<const KeyBinding> keyBindings() { return kBindings; }

std::optional<Action> actionForKey(int glfwKey) {
  for (const KeyBinding& b : kBindings)
    if (b.glfwKey == glfwKey) return b.action;
  return std::nullopt;
}

std::optional<int> keyByName(std::string_view name) {
  for (const KeyBinding& b : kBindings)
    if (sameName(b.name, name)) return b.glfwKey;
  return std::nullopt;
}

}  // namespace paprsek::client
