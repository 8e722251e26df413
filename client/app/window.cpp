#include "app/window.h"

#include <epoxy/gl.h>
// GLFW after epoxy, which provides the GL declarations.
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <stdexcept>

namespace paprsek::client {
namespace {

std::string lastGlfwError;

void glfwError(int code, const char* text) {
  lastGlfwError = std::string(text) + " (GLFW error " + std::to_string(code) + ")";
}

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error(what + (lastGlfwError.empty() ? "" : ": " + lastGlfwError));
}

}  // namespace

Window::Window(int width, int height, bool fullscreen, bool vsync, const std::string& title) {
  glfwSetErrorCallback(glfwError);
  if (!glfwInit()) fail("cannot open a window (no display? run under xvfb-run)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_FALSE);
  // Nothing here tests depth or stencil. Without those buffers Mesa's
  // llvmpipe also draws a textured rectangle on its fast linear path: a
  // letterboxed JPEG frame then costs a fraction of its per-fragment path.
  glfwWindowHint(GLFW_DEPTH_BITS, 0);
  glfwWindowHint(GLFW_STENCIL_BITS, 0);
  GLFWmonitor* monitor = fullscreen ? glfwGetPrimaryMonitor() : nullptr;
  window_ = glfwCreateWindow(width, height, title.c_str(), monitor, nullptr);
  if (!window_) {
    glfwTerminate();
    fail("cannot create a " + std::to_string(width) + "x" + std::to_string(height) +
         " window with OpenGL 3.3 core");
  }
  windowedW_ = width, windowedH_ = height;
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(vsync ? 1 : 0);
  glfwSetWindowUserPointer(window_, this);
  // Ours first: ImGui's back end chains to callbacks installed before it.
  glfwSetKeyCallback(window_, keyCallback);
  glfwSetCursorPosCallback(window_, cursorCallback);
  glfwSetMouseButtonCallback(window_, buttonCallback);
  glfwSetScrollCallback(window_, scrollCallback);
  glfwSetFramebufferSizeCallback(window_, resizeCallback);
  glfwGetFramebufferSize(window_, &framebufferW_, &framebufferH_);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the user's files
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
}

Window::~Window() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window_);
  glfwTerminate();
}

Window& Window::of(GLFWwindow* w) { return *static_cast<Window*>(glfwGetWindowUserPointer(w)); }

void Window::keyCallback(GLFWwindow* w, int key, int, int action, int) {
  Window& self = of(w);
  if (action == GLFW_REPEAT || !self.handler_) return;
  if (ImGui::GetIO().WantCaptureKeyboard && ImGui::GetIO().WantTextInput) return;
  self.handler_->onKey(key, action == GLFW_PRESS);
}

void Window::cursorCallback(GLFWwindow* w, double x, double y) {
  Window& self = of(w);
  if (self.dragging_ && self.handler_) self.handler_->onMouseDrag(x - self.lastX_, y - self.lastY_);
  self.lastX_ = x, self.lastY_ = y;
}

void Window::buttonCallback(GLFWwindow* w, int button, int action, int) {
  Window& self = of(w);
  if (button != GLFW_MOUSE_BUTTON_LEFT && button != GLFW_MOUSE_BUTTON_RIGHT) return;
  self.dragging_ = action == GLFW_PRESS && !ImGui::GetIO().WantCaptureMouse;
  glfwGetCursorPos(w, &self.lastX_, &self.lastY_);
}

void Window::scrollCallback(GLFWwindow* w, double, double dy) {
  Window& self = of(w);
  if (self.handler_ && !ImGui::GetIO().WantCaptureMouse) self.handler_->onScroll(dy);
}

void Window::resizeCallback(GLFWwindow* w, int width, int height) {
  Window& self = of(w);
  self.framebufferW_ = width, self.framebufferH_ = height;
  if (self.handler_ && width > 0 && height > 0) self.handler_->onResize(width, height);
}

bool Window::closing() const { return glfwWindowShouldClose(window_); }
void Window::close() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void Window::pollEvents(double seconds) {
  if (seconds > 0)
    glfwWaitEventsTimeout(seconds);
  else
    glfwPollEvents();
}

void Window::beginUi() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void Window::endUi() {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void Window::swap() { glfwSwapBuffers(window_); }

void Window::toggleFullscreen() {
  if (glfwGetWindowMonitor(window_)) {
    glfwSetWindowMonitor(window_, nullptr, windowedX_, windowedY_, windowedW_, windowedH_, 0);
    return;
  }
  glfwGetWindowPos(window_, &windowedX_, &windowedY_);
  glfwGetWindowSize(window_, &windowedW_, &windowedH_);
  GLFWmonitor* monitor = glfwGetPrimaryMonitor();
  const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr;
  if (mode)
    glfwSetWindowMonitor(window_, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
}

void Window::setSize(int width, int height) { glfwSetWindowSize(window_, width, height); }

bool Window::keyHeld(int key) const { return glfwGetKey(window_, key) == GLFW_PRESS; }
bool Window::shiftHeld() const {
  return keyHeld(GLFW_KEY_LEFT_SHIFT) || keyHeld(GLFW_KEY_RIGHT_SHIFT);
}

}  // namespace paprsek::client
