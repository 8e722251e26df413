// Issue 7's deadlines: a slow sender is closed at the message deadline, a
// silent client at the idle timeout, and pings keep a healthy idle session
// open. The limits are server flags in milliseconds, so these run quickly.

#include <gtest/gtest.h>

#include <thread>

#include "harness.h"
#include "raw_bytes.h"

namespace paprsek::test {
namespace {

using Clock = std::chrono::steady_clock;
using proto::ErrorCode;

/// Sends `bytes` from `from` on one at a time, `gap` apart, until an Error
/// comes back; the Error, if any.
std::optional<proto::Error> trickle(probe::Connection& c, const std::vector<uint8_t>& bytes,
                                    size_t from, Millis gap) {
  try {
    c.send(std::span<const uint8_t>(bytes).first(from));
    for (size_t i = from; i < bytes.size(); ++i) {
      c.send(std::span<const uint8_t>(&bytes[i], 1));
      if (auto m = c.receive(gap))
        if (auto* e = std::get_if<proto::Error>(&*m)) return *e;
    }
  } catch (const probe::ConnectionError&) {
  }
  return std::nullopt;
}

TEST(Deadlines, SlowSenderIsClosedAtTheMessageDeadline) {
  ServerProcess server({"--message-timeout", "400"});
  ProbeClient client(clientOptions(server));
  auto start = Clock::now();
  // A header at one byte per 150 ms would take 1.8 s.
  auto e = trickle(client.connection(), proto::encode(proto::Ping{1}), 0, Millis(150));
  ASSERT_TRUE(e) << "no Error for a slow sender";
  EXPECT_EQ(e->code, ErrorCode::Timeout);
  EXPECT_EQ(e->text, "message not complete within 400 ms (slow sender)");
  auto took = Clock::now() - start;
  EXPECT_GE(took, Millis(350));
  EXPECT_LT(took, Millis(1500));
  EXPECT_TRUE(client.connection().waitForClose(Millis(3000)));
}

TEST(Deadlines, SlowPayloadIsNamedByItsType) {
  ServerProcess server({"--message-timeout", "400"});
  ProbeClient client(clientOptions(server));
  auto settings = proto::encode(proto::SetSettings{1, quietSettings()});
  auto e = trickle(client.connection(), settings, proto::kHeaderSize, Millis(100));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, ErrorCode::Timeout);
  EXPECT_EQ(e->text, "SetSettings: message not complete within 400 ms (slow sender)");
}

TEST(Deadlines, SlowHeaderBeforeItsTypeIsKnown) {
  ServerProcess server({"--message-timeout", "300"});
  ProbeClient client(clientOptions(server));
  std::vector<uint8_t> one{proto::encode(proto::Ping{1})[0]};
  client.connection().send(one);  // a first byte, then nothing
  auto e = errorThenClose(client.connection(), Millis(3000));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, ErrorCode::Timeout);
  EXPECT_EQ(e->text, "message not complete within 300 ms (slow sender)");
}

TEST(Deadlines, SilentClientIsClosedAfterTheIdleTimeout) {
  ServerProcess server({"--idle-timeout", "400"});
  ProbeClient client(clientOptions(server));
  auto start = Clock::now();
  auto e = errorThenClose(client.connection(), Millis(3000));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, ErrorCode::Timeout);
  EXPECT_EQ(e->text, "no message for 400 ms (idle; a Ping keeps a session open)");
  EXPECT_GE(Clock::now() - start, Millis(350));
}

TEST(Deadlines, PingsKeepAnIdleSessionOpen) {
  ServerProcess server({"--idle-timeout", "400"});
  ProbeClient client(clientOptions(server));
  for (int i = 0; i < 8; ++i) {  // 1.6 s, four idle timeouts
    client.ping(uint64_t(i));
    auto pong = client.nextPong(Millis(200));
    ASSERT_TRUE(pong) << "no Pong " << i;
    EXPECT_EQ(pong->token, uint64_t(i));
    std::this_thread::sleep_for(Millis(200 - 1));
  }
}

TEST(Deadlines, AStreamingClientIsNeverIdle) {
  // Its acks are messages: frames keep flowing well past the timeout.
  ServerProcess server({"--idle-timeout", "300"});
  ProbeClient client(clientOptions(server));
  auto s = quietSettings();
  s[2] = {proto::SettingKey::AnimationPaused, false};
  client.sendSettings(s);
  client.sendCamera(sceneCamera(client, 1));
  auto until = Clock::now() + Millis(1200);
  int frames = 0;
  while (Clock::now() < until)
    if (client.nextFrame(Millis(500))) ++frames;
  EXPECT_GT(frames, 5);
}

TEST(Deadlines, TheHandshakeDeadlineCoversASlowHello) {
  ServerProcess server({"--handshake-timeout", "300", "--message-timeout", "5000"});
  probe::Connection c("127.0.0.1", server.port(), Millis(2000));
  std::vector<uint8_t> hello = proto::encode(proto::Hello{});
  c.send(std::span<const uint8_t>(hello).first(5));
  auto e = errorThenClose(c, Millis(3000));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, ErrorCode::Timeout);
  EXPECT_EQ(e->text, "no handshake within 300 ms");
}

TEST(Deadlines, LimitFlagsAreChecked) {
  ChildProcess server(PAPRSEK_SERVER_BIN, {"--port", "0", "--idle-timeout", "0"});
  EXPECT_NE(server.wait(Millis(10000)), 0);
  EXPECT_NE(server.stderrText().find("--idle-timeout"), std::string::npos) << server.stderrText();
}

}  // namespace
}  // namespace paprsek::test
