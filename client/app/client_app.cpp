#include "app/client_app.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <utility>

#include "app/stop_signal.h"
#include "net/clock.h"
#include "protocol/limits.h"
#include "protocol/stats.h"
#include "view/grid_frame_view.h"
#include "view/jpeg_frame_view.h"
#include "view/screenshot.h"

namespace paprsek::client {
namespace {

using Clock = std::chrono::steady_clock;

LinkOptions linkOptions(const ClientOptions& o) {
  LinkOptions l;
  l.host = o.host;
  l.port = o.port;
  l.token = o.token;
  l.pingInterval = Millis(o.pingMs);
  return l;
}

const char* kindName(proto::FrameKind kind) {
  switch (kind) {
    case proto::FrameKind::Draft:
      return "draft";
    case proto::FrameKind::Refined:
      return "refined";
    case proto::FrameKind::AntiAliased:
      return "anti-aliased";
  }
  return "?";
}

std::optional<int64_t> statInt(const proto::Stats& s, std::string_view name) {
  for (const proto::StatEntry& e : s.entries)
    if (proto::statName(e.key) == name && std::holds_alternative<int64_t>(e.value))
      return std::get<int64_t>(e.value);
  return std::nullopt;
}

}  // namespace

ClientApp::ClientApp(const ClientOptions& options)
    : options_(options),
      window_(options.width, options.height, options.fullscreen, options.vsync,
              "Paprsek - " + options.host + ":" + std::to_string(options.port)),
      link_(linkOptions(options)),
      server_(options.host + ":" + std::to_string(options.port)) {
  window_.setHandler(this);
  views_[proto::StreamMode::Jpeg] = std::make_unique<JpegFrameView>();
  auto grid = std::make_unique<GridFrameView>();
  gridView_ = grid.get();
  views_[proto::StreamMode::Grid] = std::move(grid);
  if (options.record) recorder_.emplace(*options.record);
  if (options.script) script_.emplace(loadInputScript(*options.script));
  showHud_ = options.hud;
  askForFrameSize(window_.framebufferWidth(), window_.framebufferHeight());
}

void ClientApp::askForFrameSize(int width, int height) {
  // Within what the protocol allows: a larger window shows the frame scaled.
  send({{proto::SettingKey::Width, int64_t(std::min(width, proto::kMaxFrameDimension))},
        {proto::SettingKey::Height, int64_t(std::min(height, proto::kMaxFrameDimension))}});
}

ClientApp::~ClientApp() { window_.setHandler(nullptr); }

void ClientApp::printEvent(const std::string& line) const {
  if (options_.events) std::cout << line << std::endl;
}

void ClientApp::notice(const std::string& text, bool error) {
  printEvent((error ? "error " : "notice ") + text);
  if (error) std::cerr << "paprsek-client: " << text << "\n";
  notices_.push_back({text, error});
  while (notices_.size() > 4) notices_.pop_front();
}

void ClientApp::handleEvents() {
  for (LinkEvent& e : link_.takeEvents()) {
    if (auto* c = std::get_if<event::Connected>(&e)) {
      onWelcome(*c);
    } else if (auto* s = std::get_if<event::StatusChanged>(&e)) {
      onStatus(s->status);
    } else if (auto* f = std::get_if<event::FrameArrived>(&e)) {
      onFrame(std::move(f->frame));
    } else if (auto* st = std::get_if<event::StatsArrived>(&e)) {
      onStats(st->stats);
    } else if (auto* p = std::get_if<event::PongArrived>(&e)) {
      hud_.pingMs = p->roundTripMs;
    } else if (auto* r = std::get_if<event::SettingsRefused>(&e)) {
      settings_.undo(r->entries);
      bool grid = false;
      for (const auto& entry : r->entries)
        grid |= entry.key == proto::SettingKey::StreamMode &&
                entry.value == proto::Value(int64_t(proto::StreamMode::Grid));
      notice(grid ? "grid mode is not available from this server yet: " + r->error.text
                  : "the server refused a setting: " + r->error.text,
             true);
    } else if (auto* t = std::get_if<event::TextureArrived>(&e)) {
      onTexture(*t);
    } else if (auto* pr = std::get_if<event::Problem>(&e)) {
      notice(pr->text, true);
    }
  }
}

void ClientApp::onWelcome(const event::Connected& c) {
  bool first = !welcome_;
  welcome_ = c.welcome;
  printEvent("welcome scenes=" + std::to_string(c.welcome.scenes.size()) +
             " current=" + std::to_string(c.welcome.currentScene) +
             " grid=" + ((c.welcome.capabilities & proto::kCapGrid) ? "yes" : "no"));
  if (!first) return;  // a reconnect: the link restores camera, settings and scene
  scene_ = c.welcome.currentScene;
  if (scene_ < c.welcome.scenes.size()) camera_.reset(c.welcome.scenes[scene_].camera);
  cameraChanged();
  if (options_.mode == "grid")
    apply(settings_.setMode(proto::StreamMode::Grid, c.welcome.capabilities & proto::kCapGrid));
}

void ClientApp::onStatus(const LinkStatus& s) {
  status_ = s;
  std::string line = std::string("state ") + linkStateName(s.state) + " " + s.detail;
  if (s.retryInMs > 0) line += " (retry in " + std::to_string(s.retryInMs) + " ms)";
  printEvent(line);
  if (s.state == LinkState::Refused && s.final) {
    std::cerr << "paprsek-client: refused by " << server_ << ": " << s.detail << "\n";
    exitCode_ = kExitRefused;
  }
}

void ClientApp::onFrame(ReceivedFrame frame) {
  metrics_.frameReceived(frame);
  if (recorder_) recorder_->write(frame);
  if (pending_) link_.outgoing().ack(pending_->connection, pending_->info.number);  // superseded
  pending_ = std::move(frame);
}

void ClientApp::onTexture(const event::TextureArrived& t) {
  if (recorder_) recorder_->write(t);
  gridView_->keepTextures(t.sceneIndex, t.textureCount);
  gridView_->setTexture(t.sceneIndex, t.textureId, *t.bitmap);
  const grid::TextureBitmap& b = *t.bitmap;
  printEvent("texture scene=" + std::to_string(t.sceneIndex) +
             " id=" + std::to_string(t.textureId) +
             (b.checker ? std::string(" checker")
                        : " size=" + std::to_string(b.width) + "x" + std::to_string(b.height)));
}

void ClientApp::showGridFacts(const ReceivedFrame& frame) {
  // A grid frame says its grid itself; a JPEG frame's comes with its stats.
  if (!frame.grid) return;
  hud_.gridWidth = frame.grid->baseWidth;
  hud_.gridHeight = frame.grid->baseHeight;
  hud_.gridDepth = frame.grid->depth;
}

void ClientApp::onStats(const proto::Stats& stats) {
  // Stats follow their frame, which is about to be shown.
  std::optional<int64_t> rays;
  for (const char* kind : {"primary_rays", "shadow_rays", "reflection_rays", "refraction_rays"})
    if (auto n = statInt(stats, kind)) rays = rays.value_or(0) + *n;
  hud_.rays = rays;
  hud_.intersectionTests = statInt(stats, "intersection_tests");
  // A grid frame's own grid stands unless its stats say otherwise.
  const bool gridShown = shown_ && shown_->mode == proto::StreamMode::Grid;
  auto gridStat = [&](std::optional<int64_t>& field, const char* name) {
    if (auto v = statInt(stats, name); v || !gridShown) field = v;
  };
  gridStat(hud_.gridWidth, "grid_width");
  gridStat(hud_.gridHeight, "grid_height");
  gridStat(hud_.gridDepth, "grid_depth");
  std::string line = "stats frame=" + std::to_string(stats.frameNumber);
  for (const proto::StatEntry& e : stats.entries)
    line += " " + proto::statName(e.key) + "=" + proto::valueText(e.value);
  printEvent(line);
}

void ClientApp::showNewest() {
  if (!pending_) return;
  ReceivedFrame frame = std::move(*pending_);
  pending_.reset();
  link_.outgoing().ack(frame.connection, frame.info.number);
  link_.flush();
  auto view = views_.find(frame.mode);
  FrameCost cost;
  try {
    if (view == views_.end()) throw FrameRejected("no view for this stream mode");
    view->second->present(frame, cost);
  } catch (const std::exception& e) {
    notice(std::string("frame rejected: ") + e.what(), true);
    return;
  }
  ++framesShown_;
  uint64_t now = clientNowUs();
  std::optional<double> latency = metrics_.frameShown(frame, now);
  const proto::FrameInfo& i = frame.info;
  hud_.cost.decodeMs = cost.decodeMs;
  hud_.cost.uploadMs = cost.uploadMs;
  hud_.kind = kindName(i.kind);
  hud_.frameWidth = i.width, hud_.frameHeight = i.height;
  hud_.renderMs = i.renderMs, hud_.encodeMs = i.encodeMs;
  hud_.mode = frame.mode == proto::StreamMode::Grid ? "grid" : "jpeg";
  showGridFacts(frame);
  hud_.scene =
      welcome_ && i.sceneIndex < welcome_->scenes.size() ? welcome_->scenes[i.sceneIndex].name : "";
  printEvent("frame number=" + std::to_string(i.number) + " mode=" + hud_.mode +
             " scene=" + std::to_string(i.sceneIndex) + " kind=" + kindName(i.kind) +
             " size=" + std::to_string(i.width) + "x" + std::to_string(i.height) + " camera=" +
             std::to_string(i.cameraSequence) + " settings=" + std::to_string(i.settingsSequence) +
             " bytes=" + std::to_string(frame.wireBytes) + " decode_ms=" +
             std::to_string(cost.decodeMs) + " upload_ms=" + std::to_string(cost.uploadMs) +
             (latency ? " latency_ms=" + std::to_string(*latency) : ""));
  frame.payload = {};
  frame.grid.reset();  // the view keeps what it needs
  shown_ = std::move(frame);
}

bool ClientApp::synced() const {
  if (!shown_ || resizeDue_) return false;  // a new size is about to be asked for
  const proto::FrameInfo& i = shown_->info;
  const OutgoingState& out = link_.outgoing();
  return i.cameraSequence >= out.cameraSequence() && i.settingsSequence >= out.settingsSequence() &&
         i.sceneIndex == scene_;
}

void ClientApp::drawFrame() {
  int w = window_.framebufferWidth(), h = window_.framebufferHeight();
  glViewport(0, 0, w, h);
  glClearColor(0.08f, 0.08f, 0.1f, 1);
  FrameView* view = shown_ ? views_.at(shown_->mode).get() : nullptr;
  clearAround(view ? view->shownRect(w, h) : ViewportRect{}, w, h);
  auto start = Clock::now();
  if (view) view->draw(w, h);
  hud_.cost.drawMs = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  // Screenshots are the picture alone, read before the HUD is drawn.
  for (const std::string& path : std::exchange(shotsDue_, {})) {
    try {
      savePng(path, readFramebuffer(w, h));
      printEvent("shot " + path);
    } catch (const std::exception& e) {
      notice(e.what(), true);
    }
  }
}

void ClientApp::drawUi() {
  window_.beginUi();
  uint64_t now = clientNowUs();
  hud_.clientFps = metrics_.clientFps(now);
  hud_.serverFps = metrics_.serverFps(now);
  hud_.bandwidthMBps = metrics_.bandwidthMBps(now);
  hud_.bytesPerFrame = metrics_.bytesPerFrame();
  hud_.latencyMs = metrics_.latencyMs();
  hud_.orbiting = camera_.orbiting();
  hud_.paused = settings_.boolValue("animation_paused", false);
  if (showHud_) drawHud(hud_);
  drawStatusBanner(status_, server_);
  drawHelp(&showHelp_);
  static const std::vector<proto::SceneInfo> kNoScenes;
  PanelChanges changes =
      panel_.draw(&showPanel_, settings_.values(), welcome_ ? welcome_->scenes : kNoScenes, scene_);
  if (!changes.settings.empty()) send(changes.settings);
  if (changes.scene) switchScene(*changes.scene);
  auto cutoff = Clock::now() - std::chrono::seconds(6);
  while (!notices_.empty() && notices_.front().shown < cutoff) notices_.pop_front();
  drawNotices(notices_);
  window_.endUi();
}

bool ClientApp::finished() const {
  if (quitting_ || window_.closing() || stopRequested()) return true;
  if (options_.frames && framesShown_ >= uint64_t(*options_.frames) &&
      (!script_ || script_->done()))
    return true;
  return status_.state == LinkState::Refused && status_.final && !options_.frames;
}

int ClientApp::run() {
  auto start = Clock::now(), last = start;
  while (!finished()) {
    bool idle = !pending_;
    window_.pollEvents(idle ? 0.004 : 0);
    handleEvents();
    showNewest();
    auto now = Clock::now();
    flyFromHeldKeys(std::chrono::duration<double>(now - last).count());
    last = now;
    if (resizeDue_ && now >= resizeAt_) {
      askForFrameSize(resizeDue_->first, resizeDue_->second);
      resizeDue_.reset();
    }
    if (script_) script_->tick(*this);
    drawFrame();
    drawUi();
    window_.swap();
    metrics_.frameDrawn(clientNowUs());
    if (options_.maxSeconds > 0 &&
        now - start > std::chrono::duration<double>(options_.maxSeconds)) {
      std::cerr << "paprsek-client: gave up after " << options_.maxSeconds << " s with "
                << framesShown_ << " frames shown\n";
      return kExitTimedOut;
    }
    if (status_.final && options_.frames) return exitCode_;
  }
  if (options_.screenshot) {
    saveScreenshot(*options_.screenshot);
    drawFrame();
  }
  return exitCode_;
}

}  // namespace paprsek::client
