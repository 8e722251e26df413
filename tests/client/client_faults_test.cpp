// The real paprsek-client against what a real server never sends: broken
// JPEGs, malformed frames, refusals; and replaying a recording.

#include <gtest/gtest.h>

#include <thread>

#include "client_harness.h"
#include "fake_server.h"
#include "net/recording.h"
#include "render/texture/image_io.h"

namespace paprsek::test {
namespace {

TEST(ClientFaults, BadFramesAreRejectedWhileTheClientKeepsRunning) {
  VirtualDisplay display;
  FakeServer server;
  ScratchDir dir("faults");
  ClientProcess client({"--port", std::to_string(server.port()), "--size", "64x48", "--frames", "1",
                        "--screenshot", dir / "shot.png"});
  auto first = server.accept(Millis(20000));
  ASSERT_TRUE(first && first->handshake(Millis(20000))) << client.log();
  // A valid message whose JPEG is garbage: rejected, connection kept.
  proto::Frame broken = flatFrame(1, 64, 48, 200);
  broken.jpeg.assign(500, 0x42);
  first->send(proto::encode(broken));
  ASSERT_NE(client.waitFor("error frame rejected: frame 1: JPEG header:"), "") << client.log();
  // A malformed message: the stream is out of step, so the client drops the
  // connection and dials again.
  std::vector<uint8_t> malformed = proto::encode(flatFrame(2, 64, 48, 200));
  malformed[proto::kHeaderSize + 23] = 0, malformed[proto::kHeaderSize + 24] = 0;  // width 0
  first->send(malformed);
  ASSERT_NE(client.waitFor("error bad message from the server: Frame: width"), "") << client.log();
  auto second = server.accept(Millis(10000));
  ASSERT_TRUE(second && second->handshake(Millis(10000))) << client.log();
  second->send(proto::encode(flatFrame(1, 64, 48, 90)));
  ASSERT_EQ(client.finish(), 0) << client.log();
  Image8 shot = readImage(dir / "shot.png");
  ASSERT_EQ(shot.width, 64);
  EXPECT_NEAR(shot.at(32, 24)[0], 90, 3);  // the good frame is shown
}

TEST(ClientFaults, AVersionRefusalIsShownAndEndsTheClient) {
  VirtualDisplay display;
  FakeServer server;
  ClientProcess client({"--port", std::to_string(server.port()), "--size", "64x48"});
  std::thread fake([&] {
    auto c = server.accept(Millis(20000));
    if (c && c->await<proto::Hello>(Millis(20000)))
      c->send(proto::encode(proto::Error{proto::ErrorCode::VersionMismatch, 1,
                                         "Hello: version 1 is not the server's version 2"}));
    std::this_thread::sleep_for(Millis(300));
  });
  int status = client.finish();
  fake.join();
  EXPECT_EQ(status, 4) << client.log();
  EXPECT_GE(
      findLine(client.lines(), "state refused Hello: version 1 is not the server's version 2"), 0)
      << client.log();
}

TEST(ClientFaults, ReplaysARecordingWithNoServerAndReportsTheCost) {
  VirtualDisplay display;
  ScratchDir dir("replay");
  {
    client::FrameRecorder recorder(dir / "frames.rec");
    for (uint32_t n = 1; n <= 4; ++n) {
      proto::Frame f = flatFrame(n, 160, 120, uint8_t(40 * n));
      recorder.write({f.info, proto::StreamMode::Jpeg, f.jpeg, 0, 0, 0});
    }
  }
  ChildProcess replay(PAPRSEK_CLIENT_BIN, {"--replay", dir / "frames.rec", "--frames", "10",
                                           "--screenshot", dir / "last.png"});
  std::string out = replay.readAll(Millis(30000));
  ASSERT_EQ(replay.wait(Millis(5000)), 0) << out << replay.stderrText();
  EXPECT_NE(out.find("replayed 10 frames of 160x120 (0 rejected)"), std::string::npos) << out;
  EXPECT_NE(out.find("total "), std::string::npos) << out;
  // Frame 10 is the second of the four recorded (grey 80).
  EXPECT_NEAR(readImage(dir / "last.png").at(80, 60)[1], 80, 3);
}

TEST(ClientFaults, ACutOffRecordingIsRefusedNamingTheFile) {
  ScratchDir dir("cutoff");
  {
    client::FrameRecorder recorder(dir / "cut.rec");
    proto::Frame f = flatFrame(1, 32, 32, 10);
    recorder.write({f.info, proto::StreamMode::Jpeg, f.jpeg, 0, 0, 0});
  }
  std::filesystem::resize_file(dir / "cut.rec", 60);
  try {
    client::readRecording(dir / "cut.rec");
    FAIL() << "a cut-off recording was read";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "--replay: " + dir / "cut.rec: the file ends inside a message (message at byte 0)");
  }
}

}  // namespace
}  // namespace paprsek::test
