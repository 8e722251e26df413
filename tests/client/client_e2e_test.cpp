// The real paprsek-client against a real paprsek-server on loopback,
// under a virtual display: the picture, the keys, reconnection.

#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <iostream>

#include "client_harness.h"
#include "protocol/settings.h"
#include "render/texture/image_io.h"

namespace paprsek::test {
namespace {

// Still and small: paused at time 0, drafts only, 320x240.
constexpr const char* kQuiet =
    "set animation_paused=true\nset animation_time=0\nset refinement=false\n";

std::vector<std::string> clientArgs(uint16_t port, const std::string& script) {
  return {"--port", std::to_string(port), "--size", "320x240", "--script", script};
}

TEST(ClientEndToEnd, ThePictureMatchesTheServersReferenceRender) {
  VirtualDisplay display;
  TestServer server;
  ScratchDir dir("picture");
  writeFile(dir / "s.txt", std::string(kQuiet) + "synced\nshot " + dir / "client.png" + "\nquit\n");
  ClientProcess client(clientArgs(server.port(), dir / "s.txt"));
  ASSERT_EQ(client.finish(), 0) << client.log();
  ChildProcess render(PAPRSEK_RENDER_BIN, {PAPRSEK_SOURCE_DIR "/scenes/mirrors.json", "-o",
                                           dir / "reference.png", "--size", "320x240"});
  ASSERT_EQ(render.wait(Millis(60000)), 0) << render.stderrText();
  double db = psnr(readImage(dir / "client.png"), readImage(dir / "reference.png"));
  RecordProperty("psnr_db", std::to_string(db));
  EXPECT_GE(db, 33.0) << client.log();
  EXPECT_LT(db, 60.0);  // a JPEG, not the reference itself
}

/// The client in grid mode (Tab) shows scene `key` as the server's reference
/// render of it, within the grid's subsampling.
double gridModePsnr(const std::string& sceneKey, const std::string& sceneFile,
                    const std::string& stem) {
  VirtualDisplay display;
  TestServer server;
  ScratchDir dir(stem);
  writeFile(dir / "s.txt", std::string(kQuiet) + "key " + sceneKey + "\nkey Tab\nsynced\nshot " +
                               dir / "client.png" + "\nquit\n");
  ClientProcess client(clientArgs(server.port(), dir / "s.txt"));
  EXPECT_EQ(client.finish(), 0) << client.log();
  EXPECT_GE(findLine(client.lines(), "mode=grid"), 0) << client.log();
  EXPECT_EQ(findLine(client.lines(), "error "), -1) << client.log();
  ChildProcess render(PAPRSEK_RENDER_BIN, {PAPRSEK_SOURCE_DIR "/scenes/" + sceneFile, "-o",
                                           dir / "reference.png", "--size", "320x240"});
  EXPECT_EQ(render.wait(Millis(60000)), 0) << render.stderrText();
  double db = psnr(readImage(dir / "client.png"), readImage(dir / "reference.png"));
  std::cout << sceneFile << " in grid mode: PSNR " << db << " dB\n";
  return db;
}

TEST(ClientEndToEnd, GridModeShowsTheServersReferenceRender) {
  double db = gridModePsnr("2", "mirrors.json", "grid-mirrors");
  RecordProperty("psnr_db", std::to_string(db));
  EXPECT_GE(db, 30.0);
}

TEST(ClientEndToEnd, GridModeShowsATexturedSceneWithItsTextures) {
  double db = gridModePsnr("3", "textured.json", "grid-textured");
  RecordProperty("psnr_db", std::to_string(db));
  EXPECT_GE(db, 30.0);
}

TEST(ClientEndToEnd, AResizedWindowGetsFramesOfItsNewSizeFillingIt) {
  // 320x240 to 400x200 (another aspect ratio: an old frame would show
  // letterboxed), in JPEG and then in grid mode.
  VirtualDisplay display;
  TestServer server;
  ScratchDir dir("resize");
  writeFile(dir / "s.txt", std::string(kQuiet) + "synced\nresize 400 200\nsynced\nshot " +
                               dir / "jpeg.png" + "\nkey Tab\nsynced\nshot " + dir / "grid.png" +
                               "\nquit\n");
  ClientProcess client(clientArgs(server.port(), dir / "s.txt"));
  ASSERT_EQ(client.finish(), 0) << client.log();
  const auto& lines = client.lines();
  const int asked = findLine(lines, "sent width=400 height=200");
  ASSERT_GE(asked, 0) << client.log();
  EXPECT_GT(findLine(lines, "mode=jpeg scene=1 kind=draft size=400x200", asked), asked)
      << client.log();
  EXPECT_GT(findLine(lines, "mode=grid scene=1 kind=draft size=400x200", asked), asked)
      << client.log();
  EXPECT_EQ(findLine(lines, "error "), -1) << client.log();
  ChildProcess render(PAPRSEK_RENDER_BIN, {PAPRSEK_SOURCE_DIR "/scenes/mirrors.json", "-o",
                                           dir / "reference.png", "--size", "400x200"});
  ASSERT_EQ(render.wait(Millis(60000)), 0) << render.stderrText();
  const Image8 reference = readImage(dir / "reference.png");
  for (const char* mode : {"jpeg", "grid"}) {
    const Image8 shot = readImage(dir / "" + mode + ".png");
    EXPECT_EQ(shot.width, 400) << mode;
    EXPECT_EQ(shot.height, 200) << mode;
    const double db = psnr(shot, reference);  // the whole window: no bars, no stretched old frame
    std::cout << "resized window, " << mode << ": PSNR " << db << " dB\n";
    RecordProperty(std::string("psnr_db ") + mode, std::to_string(db));
    EXPECT_GE(db, 30.0) << mode;
  }
}

TEST(ClientEndToEnd, SceneTextureRefinementAndModeKeysTakeEffect) {
  VirtualDisplay display;
  TestServer server;
  ScratchDir dir("keys");
  writeFile(dir / "s.txt", std::string(kQuiet) + "key 3\nsynced\nshot " +
                               dir /
                                   "textured.png\n"
                                   "key T\nsynced\nshot " +
                               dir /
                                   "plain.png\n"
                                   "key 1\nsynced\nkey 2\nsynced\n"
                                   "key Tab\nsynced\nkey R\nsynced\nwait 1.5\nquit\n");
  ClientProcess client(clientArgs(server.port(), dir / "s.txt"));
  ASSERT_EQ(client.finish(), 0) << client.log();
  const auto& lines = client.lines();
  int textured = findLine(lines, "scene=2 ");
  int plain = findLine(lines, "sent textures=false", textured);
  int spheres = findLine(lines, "scene=0 ", plain);
  int mirrors = findLine(lines, "scene=1 ", spheres);
  int tab = findLine(lines, "sent stream_mode=", mirrors);
  int grid = findLine(lines, "mode=grid", tab);
  int refine = findLine(lines, "sent refinement=true", grid);
  // A refinement: full quality, or anti-aliased when that one came at once
  // and superseded it before it was shown (latest wins).
  int refined = std::max(findLine(lines, "kind=refined", refine),
                         findLine(lines, "kind=anti-aliased", refine));
  EXPECT_GE(textured, 0) << client.log();
  EXPECT_GT(plain, textured);
  EXPECT_GT(spheres, plain);
  EXPECT_GT(mirrors, spheres);
  EXPECT_GT(tab, mirrors) << client.log();
  EXPECT_GT(grid, tab) << client.log();  // Tab: the server streams the grid
  EXPECT_GT(refined, refine) << client.log();
  // Textures off changes the picture of the textured scene.
  EXPECT_LT(psnr(readImage(dir / "textured.png"), readImage(dir / "plain.png")), 30.0);
}

TEST(ClientEndToEnd, MCyclesTheServersGridSize) {
  ASSERT_NE(proto::findSetting("grid_width"), nullptr);
  VirtualDisplay display;
  TestServer server;
  ScratchDir dir("grid");
  // The session starts at 80x60: M goes to 160x120, then 20x15.
  writeFile(dir / "s.txt", std::string(kQuiet) + "synced\nkey M\nsynced\nkey M\nsynced\nquit\n");
  ClientProcess client(clientArgs(server.port(), dir / "s.txt"));
  ASSERT_EQ(client.finish(), 0) << client.log();
  const auto& lines = client.lines();
  int first = findLine(lines, "sent grid_width=160 grid_height=120 subsample=true");
  int second = findLine(lines, "sent grid_width=20 grid_height=15 subsample=true", first);
  ASSERT_GE(first, 0) << client.log();
  ASSERT_GT(second, first) << client.log();
  // The server renders with it: the statistics of the frames from the one
  // `synced` waited for on (the last shown) say so, when they report the
  // grid. Earlier frames' may still arrive after the change was sent.
  int shown = -1;
  for (int i = findLine(lines, "frame number=", second); i >= 0;
       i = findLine(lines, "frame number=", i + 1))
    shown = i;
  ASSERT_GE(shown, 0) << client.log();
  const uint64_t lastShown = numberAfter(lines[size_t(shown)], "frame number=");
  for (int i = findLine(lines, "stats frame=", second); i >= 0;
       i = findLine(lines, "stats frame=", i + 1)) {
    const std::string& line = lines[size_t(i)];
    if (numberAfter(line, "stats frame=") >= lastShown && line.find("grid_width=") != line.npos) {
      EXPECT_NE(line.find("grid_width=20"), std::string::npos) << line;
    }
  }
  EXPECT_EQ(findLine(lines, "error "), -1) << client.log();
}

TEST(ClientEndToEnd, AKilledAndRestartedServerIsReconnectedTo) {
  VirtualDisplay display;
  auto server = std::make_unique<TestServer>();
  uint16_t port = server->port();
  ScratchDir dir("reconnect");
  writeFile(dir / "s.txt", kQuiet);
  ClientProcess client(clientArgs(port, dir / "s.txt"));
  ASSERT_NE(client.waitFor("frame number="), "") << client.log();
  server->process().signal(SIGKILL);
  server->process().wait(Millis(5000));
  ASSERT_NE(client.waitFor("state reconnecting"), "") << client.log();
  server = std::make_unique<TestServer>(port);
  ASSERT_NE(client.waitFor("state connected"), "") << client.log();
  // Settings are restored: the first frame of the new session is still paused.
  ASSERT_NE(client.waitFor("frame number="), "") << client.log();
  client.process().signal(SIGTERM);
  EXPECT_EQ(client.finish(), 0) << client.log();
}

TEST(ClientEndToEnd, CameraToDisplayLatencyIsMeasuredPerCamera) {
  VirtualDisplay display;
  TestServer server;
  ScratchDir dir("latency");
  std::string script = std::string(kQuiet) + "synced\n";
  for (int i = 0; i < 5; ++i) script += "look 3 0\nsynced\n";
  writeFile(dir / "s.txt", script + "quit\n");
  ClientProcess client(clientArgs(server.port(), dir / "s.txt"));
  ASSERT_EQ(client.finish(), 0) << client.log();
  std::vector<double> latencies;
  for (const std::string& line : client.lines())
    if (auto at = line.find("latency_ms="); at != std::string::npos)
      latencies.push_back(std::stod(line.substr(at + 11)));
  // One per camera sent: the first and the five turns.
  ASSERT_GE(latencies.size(), 6u) << client.log();
  for (size_t i = 1; i < latencies.size(); ++i) {
    EXPECT_GT(latencies[i], 0.0);
    EXPECT_LT(latencies[i], 2000.0) << client.log();
  }
  RecordProperty("last_latency_ms", std::to_string(latencies.back()));
}

}  // namespace
}  // namespace paprsek::test
