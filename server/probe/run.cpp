#include "probe/run.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <thread>

#include "probe/jpeg_decode.h"
#include "render/texture/image_io.h"

namespace paprsek::probe {
namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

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
  Image8 image = decodeFrameJpeg(f.jpeg, f.info.width, f.info.height);
  std::filesystem::create_directories(dir);
  writePng(std::filesystem::path(dir) / ("frame-" + std::to_string(index) + ".png"), image);
}

json errorJson(const std::string& kind, const std::string& text) {
  return {{"kind", kind}, {"text", text}};
}

class Runner {
 public:
  Runner(const RunOptions& o, ProbeClient& client, Report& report)
      : o_(o), client_(client), report_(report) {}

  void run() {
    const proto::Welcome& w = client_.welcome();
    uint16_t scene = w.currentScene;
    if (o_.scene) {
      scene = findScene(w, *o_.scene);
      client_.selectScene(scene);
    }
    base_ = w.scenes[scene].camera;
    if (!o_.settings.empty()) client_.sendSettings(o_.settings);
    ScriptRunner script(o_.script, o_.camera.value_or(scenePose(w.scenes[scene])));
    loop(script);
  }

  void saveLast() {
    if (o_.saveLast && last_) saveFrame(*last_, report_.frames() - 1, o_.outDir);
  }

 private:
  bool done(double t, bool scriptFinished) const {
    if (o_.frames && report_.frames() >= *o_.frames) return true;
    if (o_.seconds && t >= *o_.seconds) return true;
    return o_.endWithScript && scriptFinished;
  }

  void handleEvents(std::vector<ScriptStep>& events, ScriptRunner& script) {
    for (const ScriptStep& e : events) {
      if (e.kind == ScriptStep::Kind::Set) client_.sendSettings({*e.setting});
      if (e.kind != ScriptStep::Kind::Scene) continue;
      uint16_t index = findScene(client_.welcome(), e.scene);
      client_.selectScene(index);
      base_ = client_.welcome().scenes[index].camera;
      script.resetPose(scenePose(client_.welcome().scenes[index]));
      lastSent_.reset();  // the new scene's camera goes out at once
    }
    events.clear();
  }

  void loop(ScriptRunner& script) {
    auto start = Clock::now();
    auto period = std::chrono::duration<double>(1.0 / o_.cameraRate);
    auto nextCamera = start;
    std::vector<ScriptStep> events;
    for (;;) {
      double t = std::chrono::duration<double>(Clock::now() - start).count();
      ScriptRunner::State state = script.advance(t, events);
      handleEvents(events, script);
      if (done(t, state.finished)) break;
      bool changed =
          !lastSent_ || state.pose.eye != lastSent_->eye || state.pose.target != lastSent_->target;
      if (changed && Clock::now() >= nextCamera) {
        client_.sendCamera(wireCamera(state.pose, base_));
        lastSent_ = state.pose;
        nextCamera += std::chrono::duration_cast<Clock::duration>(period);
        if (nextCamera < Clock::now()) nextCamera = Clock::now();
      }
      auto wait =
          state.moving ? std::chrono::duration_cast<Millis>(nextCamera - Clock::now()) : Millis(50);
      receive(std::max(wait, Millis(1)));
    }
    report_.setElapsed(std::chrono::duration<double>(Clock::now() - start).count());
  }

  void receive(Millis timeout) {
    auto frame = client_.nextFrame(timeout);
    if (!frame) return;
    size_t index = report_.frames();
    report_.add(*frame);
    if (std::find(o_.save.begin(), o_.save.end(), index) != o_.save.end())
      saveFrame(*frame, index, o_.outDir);
    last_ = std::move(frame);
  }

  const RunOptions& o_;
  ProbeClient& client_;
  Report& report_;
  proto::WireCamera base_;
  std::optional<Pose> lastSent_;
  std::optional<ReceivedFrame> last_;
};

}  // namespace

Report runProbe(const RunOptions& options) {
  Report report;
  try {
    ProbeClient client(options.client);
    report.setWelcome(client.welcome());
    Runner runner(options, client, report);
    try {
      runner.run();
      runner.saveLast();
    } catch (...) {
      runner.saveLast();
      throw;
    }
    client.bye();
    client.connection().waitForClose(Millis(1000));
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
  } catch (const std::exception& e) {
    report.setError(errorJson("probe", e.what()));
  }
  return report;
}

}  // namespace paprsek::probe
