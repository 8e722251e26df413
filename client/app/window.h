#pragma once
// The GLFW window with an OpenGL 3.3 core context and Dear ImGui on it.
// Input goes to an InputHandler, unless ImGui wants it.

#include <string>

struct GLFWwindow;
struct GLFWmonitor;

namespace paprsek::client {

class InputHandler {
 public:
  virtual ~InputHandler() = default;
  virtual void onKey(int glfwKey, bool pressed) = 0;
  virtual void onMouseDrag(double dx, double dy) = 0;
  virtual void onScroll(double steps) = 0;
  virtual void onResize(int framebufferWidth, int framebufferHeight) = 0;
};

class Window {
 public:
  /// Throws std::runtime_error when there is no display or no OpenGL 3.3.
  Window(int width, int height, bool fullscreen, bool vsync, const std::string& title);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  void setHandler(InputHandler* handler) { handler_ = handler; }
  bool closing() const;
  void close();
  /// Handles window events, waiting at most `seconds` for one.
  void pollEvents(double seconds);
  void beginUi();
  void endUi();  // draws the UI over the frame
  void swap();
  void toggleFullscreen();
  /// Asks for a window of `width x height` (screen coordinates); the
  /// handler's onResize follows when the window system has made it.
  void setSize(int width, int height);
  bool keyHeld(int glfwKey) const;
  bool shiftHeld() const;
  /// The size the window system last reported (asking it is a round trip
  /// to the X server, a tenth of a millisecond).
  int framebufferWidth() const { return framebufferW_; }
  int framebufferHeight() const { return framebufferH_; }

 private:
  static Window& of(GLFWwindow* w);
  static void keyCallback(GLFWwindow* w, int key, int scancode, int action, int mods);
  static void cursorCallback(GLFWwindow* w, double x, double y);
  static void buttonCallback(GLFWwindow* w, int button, int action, int mods);
  static void scrollCallback(GLFWwindow* w, double dx, double dy);
  static void resizeCallback(GLFWwindow* w, int width, int height);

  GLFWwindow* window_ = nullptr;
  InputHandler* handler_ = nullptr;
  bool dragging_ = false;
  double lastX_ = 0, lastY_ = 0;
  int windowedX_ = 0, windowedY_ = 0, windowedW_ = 0, windowedH_ = 0;
  int framebufferW_ = 0, framebufferH_ = 0;
};

}  // namespace paprsek::client
