// Shutdown while streaming, and the real paprsek-probe program.

#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "harness.h"
#include "render/texture/image_io.h"

namespace paprsek::test {
namespace {

using nlohmann::json;

TEST(Shutdown, SigtermWhileStreaming) {
  ServerProcess server;
  ProbeClient client(clientOptions(server));
  auto s = quietSettings();
  s[2] = {proto::SettingKey::AnimationPaused, false};
  client.sendSettings(s);
  client.sendCamera(sceneCamera(client, 1));
  ASSERT_TRUE(client.nextFrame(Millis(5000)));
  auto start = std::chrono::steady_clock::now();
  server.process().signal(SIGTERM);
  bool toldShutdown = false;
  try {
    while (client.nextFrame(Millis(3000))) {
    }
  } catch (const probe::ServerError& e) {
    toldShutdown = e.error.code == proto::ErrorCode::ShuttingDown;
  } catch (const probe::ConnectionError&) {
  }
  EXPECT_TRUE(toldShutdown);
  EXPECT_EQ(server.process().wait(Millis(5000)), 0) << server.process().stderrText();
  EXPECT_LT(std::chrono::steady_clock::now() - start, Millis(4000));
}

TEST(Shutdown, SigintWhenIdle) {
  ServerProcess server;
  server.process().signal(SIGINT);
  EXPECT_EQ(server.process().wait(Millis(5000)), 0);
}

json probeJson(uint16_t port, const std::vector<std::string>& args, int expectExit = 0) {
  ProbeRun run = runProbe(port, args);
  EXPECT_EQ(run.exitCode, expectExit) << run.output << run.errors;
  try {
    return json::parse(run.output);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not JSON: " << run.output << run.errors;
    return {};
  }
}

TEST(ProbeProgram, ReportsFramesAsJson) {
  ServerProcess server;
  json r = probeJson(server.port(), {"--size", "160x120", "--frames", "6", "--json", "--frame-list",
                                     "--set", "animation_paused=false"});
  EXPECT_TRUE(r["error"].is_null());
  EXPECT_EQ(r["frames"], 6);
  EXPECT_GT(r["fps"].get<double>(), 0);
  EXPECT_EQ(r["latency_ms"]["count"], 1);  // one camera, many frames
  EXPECT_GT(r["bytes_per_frame"]["mean"].get<double>(), 100);
  EXPECT_EQ(r["server"]["scenes"][1], "mirrors");
  ASSERT_EQ(r["frame_list"].size(), 6u);
  EXPECT_EQ(r["frame_list"][0]["width"], 160);
  EXPECT_GT(r["frame_list"][0]["stats"]["shadow_rays"].get<int64_t>(), 0);
}

TEST(ProbeProgram, ScriptDrivesCameraSettingsAndScene) {
  ServerProcess server;
  auto path = std::filesystem::temp_directory_path() / ("probe-script-" + std::to_string(getpid()));
  std::ofstream(path) << "# a short tour\n"
                         "set shadows=false\n"
                         "orbit 0.4 period=4\n"
                         "set width=200\n"
                         "fly 0.3 to=0,2,4 look=0,1,-3\n"
                         "scene spheres\n"
                         "still 0.3\n";
  json r = probeJson(server.port(), {"--size", "160x120", "--script", path.string(), "--json",
                                     "--frame-list", "--set", "refinement=false"});
  std::filesystem::remove(path);
  ASSERT_TRUE(r["error"].is_null()) << r.dump();
  bool sawWide = false, sawSpheres = false;
  for (const json& f : r["frame_list"]) {
    if (f["settings_sequence"].get<int>() >= 2) {
      EXPECT_EQ(f["stats"]["shadow_rays"], 0);
    }
    sawWide |= f["width"] == 200;
    sawSpheres |= f["scene"] == 0;
  }
  EXPECT_TRUE(sawWide);
  EXPECT_TRUE(sawSpheres);
  EXPECT_GT(r["latency_ms"]["count"].get<int>(), 3);  // moving camera: many timed frames
}

TEST(ProbeProgram, SavesFramesAsPng) {
  ServerProcess server;
  auto dir = std::filesystem::temp_directory_path() / ("probe-out-" + std::to_string(getpid()));
  json r = probeJson(server.port(), {"--size", "160x120", "--frames", "2", "--save", "0,last",
                                     "--out", dir.string(), "--json"});
  EXPECT_TRUE(r["error"].is_null());
  Image8 first = readImage(dir / "frame-0.png");
  EXPECT_EQ(first.width, 160);
  EXPECT_EQ(first.height, 120);
  EXPECT_TRUE(std::filesystem::exists(dir / "frame-1.png"));
  std::filesystem::remove_all(dir);
}

TEST(ProbeProgram, TokenOutcomes) {
  ServerProcess server({"--token", "open sesame"});
  json none = probeJson(server.port(), {"--frames", "1", "--json"}, 1);
  EXPECT_EQ(none["error"]["kind"], "token_required");
  json wrong = probeJson(server.port(), {"--frames", "1", "--json", "--token", "nope"}, 1);
  EXPECT_EQ(wrong["error"]["kind"], "server");
  EXPECT_EQ(wrong["error"]["code"], int(proto::ErrorCode::AuthFailed));
  json right = probeJson(
      server.port(), {"--frames", "1", "--json", "--size", "160x120", "--token", "open sesame"});
  EXPECT_TRUE(right["error"].is_null());
  EXPECT_EQ(right["frames"], 1);
}

TEST(ProbeProgram, GivesUpWhenNoFrameComes) {
  ServerProcess server;
  // With the animation paused a still camera gets a draft and its two
  // refinements, then nothing new.
  json r = probeJson(server.port(),
                     {"--size", "160x120", "--frames", "10", "--frame-timeout", "1", "--set",
                      "animation_paused=true", "--json"},
                     1);
  EXPECT_EQ(r["error"]["kind"], "probe");
  EXPECT_EQ(r["frames"], 3);
  EXPECT_EQ(r["error"]["text"].get<std::string>().rfind(
                "no frame for 1 s after 3 frames of 10: with the camera still", 0),
            0u)
      << r.dump();
  EXPECT_GE(r["seconds"].get<double>(), 1.0);
}

TEST(ProbeProgram, TimedRunOutlastsTheFrameTimeout) {
  ServerProcess server;
  json r = probeJson(server.port(), {"--size", "160x120", "--seconds", "2", "--frame-timeout",
                                     "0.5", "--set", "animation_paused=true", "--json"});
  EXPECT_TRUE(r["error"].is_null()) << r.dump();
  EXPECT_EQ(r["frames"], 3);
  EXPECT_GE(r["seconds"].get<double>(), 2.0);
}

TEST(ProbeProgram, BadSettingIsAUsageError) {
  ServerProcess server;
  ProbeRun run = runProbe(server.port(), {"--set", "colour=red"});
  EXPECT_NE(run.exitCode, 0);
  EXPECT_NE(run.errors.find("unknown setting 'colour'"), std::string::npos) << run.errors;
}

}  // namespace
}  // namespace paprsek::test
