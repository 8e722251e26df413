#pragma once
// The live client: one loop that takes the network thread's events, shows
// the newest frame, turns input (user or script) into camera and settings
// messages, and draws the HUD and panels. A frame's way through it:
// ServerLink (received) -> handleEvents -> showNewest (FrameView) -> draw.

#include <deque>
#include <map>
#include <memory>
#include <optional>

#include "app/frame_metrics.h"
#include "app/options.h"
#include "app/script_runner.h"
#include "app/settings_model.h"
#include "app/window.h"
#include "input/camera_controller.h"
#include "input/key_map.h"
#include "net/recording.h"
#include "net/server_link.h"
#include "view/frame_view.h"
#include "view/hud.h"
#include "view/overlays.h"
#include "view/settings_panel.h"

namespace paprsek::client {

class GridFrameView;

/// Exit statuses besides 0 (done) and 1 (error).
inline constexpr int kExitTimedOut = 3;  // --max-seconds passed first
inline constexpr int kExitRefused = 4;   // wrong version or token

class ClientApp final : public InputHandler, public ScriptTarget {
 public:
  explicit ClientApp(const ClientOptions& options);
  ~ClientApp() override;
  int run();

  // InputHandler
  void onKey(int glfwKey, bool pressed) override;
  void onMouseDrag(double dx, double dy) override;
  void onScroll(double steps) override;
  void onResize(int width, int height) override;

  // ScriptTarget
  uint64_t framesShown() const override { return framesShown_; }
  bool synced() const override;
  void pressKey(int glfwKey) override;
  void flyBy(float right, float up, float forward) override;
  void lookBy(float yawDeg, float pitchDeg) override;
  void orbitBy(float yawDeg, float pitchDeg) override;
  void setFov(float degrees) override;
  void resizeWindow(int width, int height) override;
  void changeSetting(const proto::SettingEntry& entry) override;
  void saveScreenshot(const std::string& path) override;
  void quit() override;

 private:
  void handleEvents();
  void onWelcome(const event::Connected& c);
  void onStatus(const LinkStatus& s);
  void onFrame(ReceivedFrame frame);
  void onStats(const proto::Stats& stats);
  void onTexture(const event::TextureArrived& texture);
  void showGridFacts(const ReceivedFrame& frame);
  void showNewest();
  void act(Action action);
  void apply(const Change& change);
  void send(const std::vector<proto::SettingEntry>& entries);
  void askForFrameSize(int width, int height);
  void switchScene(size_t index);
  void cameraChanged();
  void flyFromHeldKeys(double seconds);
  void drawFrame();
  void drawUi();
  void notice(const std::string& text, bool error);
  void printEvent(const std::string& line) const;
  bool finished() const;

  ClientOptions options_;
  Window window_;
  std::map<proto::StreamMode, std::unique_ptr<FrameView>> views_;
  GridFrameView* gridView_ = nullptr;  // views_'s grid view, which takes the scenes' textures
  ServerLink link_;
  std::optional<FrameRecorder> recorder_;
  std::optional<ScriptRunner> script_;
  CameraController camera_;
  SettingsModel settings_;
  SettingsPanel panel_;
  FrameMetrics metrics_;
  HudData hud_;
  LinkStatus status_;
  std::optional<proto::Welcome> welcome_;
  uint16_t scene_ = 0;
  std::optional<ReceivedFrame> pending_;  // newest received, not yet shown
  std::optional<ReceivedFrame> shown_;    // info of the frame on screen (payload dropped)
  std::deque<Notice> notices_;
  uint64_t framesShown_ = 0;
  std::vector<std::string> shotsDue_;
  bool showHelp_ = false, showPanel_ = false, showHud_ = true, quitting_ = false;
  bool gridLines_ = false;
  int exitCode_ = 0;
  std::optional<std::pair<int, int>> resizeDue_;
  std::chrono::steady_clock::time_point resizeAt_;
  std::string server_;
};

}  // namespace paprsek::client
