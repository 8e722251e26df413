#include "probe/run.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

#include "render/texture/image_io.h"

namespace paprsek::probe {
namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

// A watching probe sends nothing for long stretches: ping this often.
constexpr Millis kKeepAlive{5000};

uint16_t findScene(const proto::Welcome& w, const std::string& scene) {
  for (size_t i = 0; i < w.scenes.size(); ++i)
    if (w.scenes[i].name == scene || std::to_string(i) == scene) return uint16_t(i);
  std::string names;
  for (const auto& s : w.scenes) names += (names.empty() ? "" : ", ") + s.name;
  throw std::invalid_argument("--scene: no scene '" + scene + "' on the server (" + names + ")");
}

Pose scenePose(const proto::SceneInfo& s) {
  const auto& c = s.camera;
  return {c.eye, {c.eye[0] + c.forward[0], c.eye[1] + c.forward[1], c.eye[2] + c.forward[2]}};
}

proto::WireCamera wireCamera(const Pose& p, const proto::WireCamera& base) {
  proto::WireCamera c = base;
  c.eye = p.eye;
  for (int i = 0; i < 3; ++i) c.forward[size_t(i)] = p.target[size_t(i)] - p.eye[size_t(i)];
  return c;
}

void saveFrame(const ReceivedFrame& f, size_t index, const std::string& dir) {
  Image8 image = f.picture();
  std::filesystem::create_directories(dir);
  writePng(std::filesystem::path(dir) / ("frame-" + std::to_string(index) + ".png"), image);
}

json errorJson(const std::string& kind, const std::string& text) {
  return {{"kind", kind}, {"text", text}};
}

/// The connection is gone: lost, or the server said it is shutting down.
bool connectionLost(const std::exception_ptr& e) {
  try {
    std::rethrow_exception(e);
  } catch (const ConnectionError&) {
    return true;
  } catch (const ServerError& s) {
    return s.error.code == proto::ErrorCode::ShuttingDown;
  } catch (...) {
    return false;
  }
}

class Runner {
 public:
  Runner(const RunOptions& o, Report& report) : o_(o), report_(report) {}

  void run() {
    client_ = std::make_unique<ProbeClient>(o_.client);
    lastFrameAt_ = Clock::now();
    report_.setWelcome(client_->welcome());
    const proto::Welcome& w = client_->welcome();
    scene_ = o_.scene ? findScene(w, *o_.scene) : w.currentScene;
    settings_ = o_.settings;
    setUp(o_.scene.has_value());
    ScriptRunner script(o_.script, o_.camera.value_or(scenePose(w.scenes[scene_])));
    loop(script);
  }

  void saveLast() {
    if (o_.saveLast && last_) saveFrame(*last_, report_.frames() - 1, o_.outDir);
  }

  void bye() {
    client_->bye();
    client_->connection().waitForClose(Millis(1000));
  }

  /// What the run measured as a whole, also when it ended in an error.
  void recordTotals() {
    if (!started_) return;
    report_.setElapsed(std::chrono::duration<double>(Clock::now() - *started_).count());
    if (client_) report_.setAssetBytes(client_->assets().bytesReceived());
  }

 private:
  /// Scene and settings for a new connection; the camera follows in loop().
  void setUp(bool selectScene) {
    if (selectScene) client_->selectScene(scene_);
    base_ = client_->welcome().scenes.at(scene_).camera;
    if (!settings_.empty()) client_->sendSettings(settings_);
    lastSent_.reset();
  }

  void reconnect(Clock::time_point stopAt) {
    auto deadline =
        std::min(stopAt, Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                            std::chrono::duration<double>(*o_.reconnectSeconds)));
    client_.reset();
    for (;;) {
      try {
        client_ = std::make_unique<ProbeClient>(o_.client);
        break;
      } catch (const ConnectionError&) {
        if (Clock::now() >= deadline) throw;
        std::this_thread::sleep_for(Millis(100));
      }
    }
    report_.addReconnect();
    setUp(true);
    lastFrameAt_ = Clock::now();
  }

  bool done(double t, bool scriptFinished) const {
    if (o_.frames && report_.frames() >= *o_.frames) return true;
    if (o_.seconds && t >= *o_.seconds) return true;
    return o_.endWithScript && scriptFinished;
  }

  void handleEvents(std::vector<ScriptStep>& events, ScriptRunner& script) {
    for (const ScriptStep& e : events) {
      if (e.kind == ScriptStep::Kind::Set) {
        client_->sendSettings({*e.setting});
        std::erase_if(settings_, [&](const auto& s) { return s.key == e.setting->key; });
        settings_.push_back(*e.setting);
      }
      if (e.kind != ScriptStep::Kind::Scene) continue;
      scene_ = findScene(client_->welcome(), e.scene);
      client_->selectScene(scene_);
      base_ = client_->welcome().scenes[scene_].camera;
      script.resetPose(scenePose(client_->welcome().scenes[scene_]));
      lastSent_.reset();  // the new scene's camera goes out at once
    }
    events.clear();
  }

  void loop(ScriptRunner& script) {
    const auto start = Clock::now();
    started_ = start;
    auto stopAt = o_.seconds ? start + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(*o_.seconds))
                             : Clock::time_point::max();
    std::vector<ScriptStep> events;
    for (;;) {
      double t = std::chrono::duration<double>(Clock::now() - start).count();
      ScriptRunner::State state = script.advance(t, events);
      if (done(t, state.finished)) break;
      try {
        handleEvents(events, script);
        step(state);
        checkFramesArrive(state);
      } catch (...) {
        if (!o_.reconnectSeconds || !connectionLost(std::current_exception())) throw;
        reconnect(stopAt);
      }
    }
  }

  void step(const ScriptRunner::State& state) {
    auto period = std::chrono::duration<double>(1.0 / o_.cameraRate);
    bool changed =
        !lastSent_ || state.pose.eye != lastSent_->eye || state.pose.target != lastSent_->target;
    if (changed && Clock::now() >= nextCamera_) {
      client_->sendCamera(wireCamera(state.pose, base_));
      lastSent_ = state.pose;
      nextCamera_ =
          std::max(nextCamera_ + std::chrono::duration_cast<Clock::duration>(period), Clock::now());
    }
    client_->keepAlive(kKeepAlive);
    auto wait =
        state.moving ? std::chrono::duration_cast<Millis>(nextCamera_ - Clock::now()) : Millis(50);
    receive(std::max(wait, Millis(1)));
  }

  /// Only a run that ends on its frame count can wait for ever: one with
  /// --seconds or a script to its end stops when it said it would.
  void checkFramesArrive(const ScriptRunner::State& state) const {
    if (!o_.frames || o_.seconds || o_.endWithScript) return;
    const double silent = std::chrono::duration<double>(Clock::now() - lastFrameAt_).count();
    if (silent < o_.frameTimeoutSeconds) return;
    std::string text = "no frame for " + secondsText(o_.frameTimeoutSeconds) + " after " +
                       std::to_string(report_.frames()) + " frames of " +
                       std::to_string(*o_.frames);
    if (!state.moving)
      text +=
          ": with the camera still, a scene that does not move gets its draft and refinements "
          "and then nothing new (use --path orbit, --seconds or fewer --frames)";
    throw std::runtime_error(text);
  }
  static std::string secondsText(double s) {
    std::string text = std::to_string(s);
    text.erase(text.find_last_not_of('0') + 1);
    if (text.back() == '.') text.pop_back();
    return text + " s";
  }

  void receive(Millis timeout) {
    auto frame = client_->nextFrame(timeout);
    if (!frame) return;
    lastFrameAt_ = Clock::now();
    size_t index = report_.frames();
    report_.add(*frame);
    if (std::find(o_.save.begin(), o_.save.end(), index) != o_.save.end())
      saveFrame(*frame, index, o_.outDir);
    last_ = std::move(frame);
  }

  const RunOptions& o_;
  Report& report_;
  std::unique_ptr<ProbeClient> client_;
  uint16_t scene_ = 0;
  std::vector<proto::SettingEntry> settings_;  // all sent so far, newest per key
  proto::WireCamera base_;
  std::optional<Pose> lastSent_;
  Clock::time_point nextCamera_ = Clock::now();
  Clock::time_point lastFrameAt_;  // or when the connection was made
  std::optional<Clock::time_point> started_;
  std::optional<ReceivedFrame> last_;
};

}  // namespace

Report runProbe(const RunOptions& options) {
  Report report;
  try {
    Runner runner(options, report);
    try {
      runner.run();
      runner.recordTotals();
      runner.saveLast();
    } catch (...) {
      runner.recordTotals();
      runner.saveLast();
      throw;
    }
    runner.bye();
  } catch (const ServerError& e) {
    report.setError({{"kind", "server"},
                     {"code", int(e.error.code)},
                     {"code_name", proto::errorCodeName(e.error.code)},
                     {"message_type", proto::messageTypeName(e.error.messageType)},
                     {"text", e.error.text}});
  } catch (const TokenRequired& e) {
    report.setError(errorJson("token_required", e.what()));
  } catch (const ConnectionError& e) {
    report.setError(errorJson("connection", e.what()));
  } catch (const proto::ProtocolError& e) {
    report.setError(errorJson("protocol", e.what()));
  } catch (const AssetError& e) {
    report.setError(errorJson("protocol", e.what()));
  } catch (const std::exception& e) {
    report.setError(errorJson("probe", e.what()));
  }
  return report;
}

}  // namespace paprsek::probe
