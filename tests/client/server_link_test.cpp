// The network thread against an in-test fake server: handshake, pings,
// malformed frames, refusals, reconnection with the state restored.

#include "net/server_link.h"

#include <gtest/gtest.h>

#include <deque>
#include <thread>

#include "fake_server.h"

namespace paprsek::client {
namespace {

using test::FakeConnection;
using test::FakeServer;
using Clock = std::chrono::steady_clock;

LinkOptions fastOptions(const FakeServer& server) {
  LinkOptions o;
  o.port = server.port();
  o.pingInterval = Millis(100);
  o.backoffFirst = Millis(50);
  o.backoffMax = Millis(200);
  return o;
}

/// The next event of type T, those before it passed over. The link hands
/// over all its events at once: `pending` keeps those after it for the
/// next call.
template <class T>
std::optional<T> awaitEvent(ServerLink& link, std::deque<LinkEvent>& pending,
                            Millis timeout = Millis(3000)) {
  auto deadline = Clock::now() + timeout;
  while (true) {
    while (!pending.empty()) {
      LinkEvent e = std::move(pending.front());
      pending.pop_front();
      if (auto* t = std::get_if<T>(&e)) return *t;
    }
    if (Clock::now() >= deadline) return std::nullopt;
    for (LinkEvent& e : link.takeEvents()) pending.push_back(std::move(e));
    if (pending.empty()) std::this_thread::sleep_for(Millis(5));
  }
}

TEST(ServerLink, ConnectsSendsTheCameraAndPingsWhileIdle) {
  FakeServer server;
  ServerLink link(fastOptions(server));
  proto::WireCamera camera;
  camera.eye = {1, 2, 3};
  link.outgoing().setCamera(camera, 42);
  auto c = server.accept(Millis(3000));
  ASSERT_TRUE(c && c->handshake(Millis(3000)));
  std::deque<LinkEvent> pending;
  auto welcome = awaitEvent<event::Connected>(link, pending);
  ASSERT_TRUE(welcome);
  EXPECT_EQ(welcome->welcome.scenes.size(), 3u);
  auto sent = c->await<proto::SetCamera>(Millis(2000));
  ASSERT_TRUE(sent);
  EXPECT_EQ(sent->camera, camera);
  EXPECT_EQ(sent->clientTimeUs, 42u);
  // Idle now: a Ping every 100 ms keeps the session alive.
  int pings = 0;
  auto until = Clock::now() + Millis(700);
  while (Clock::now() < until)
    if (auto m = c->receive(Millis(50)); m && std::holds_alternative<proto::Ping>(*m)) ++pings;
  EXPECT_GE(pings, 4);
  EXPECT_LE(pings, 8);
}

TEST(ServerLink, AMalformedFrameIsAnErrorAndTheLinkReconnects) {
  FakeServer server;
  ServerLink link(fastOptions(server));
  auto c = server.accept(Millis(3000));
  ASSERT_TRUE(c && c->handshake(Millis(3000)));
  std::vector<uint8_t> bad = proto::encode(test::flatFrame(1, 64, 48, 128));
  bad[proto::kHeaderSize + 20] = 7;  // frame kind 7 does not exist
  c->send(bad);
  std::deque<LinkEvent> pending;
  auto problem = awaitEvent<event::Problem>(link, pending);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->text, "bad message from the server: Frame: kind: expected 0..2, got 7");
  // The link keeps running: it dials again and takes good frames.
  auto again = server.accept(Millis(3000));
  ASSERT_TRUE(again && again->handshake(Millis(3000)));
  again->send(proto::encode(test::flatFrame(1, 64, 48, 128)));
  auto frame = awaitEvent<event::FrameArrived>(link, pending);
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->frame.info.width, 64);
  EXPECT_EQ(frame->frame.connection, 2u);
}

TEST(ServerLink, AVersionRefusalIsFinal) {
  FakeServer server;
  ServerLink link(fastOptions(server));
  auto c = server.accept(Millis(3000));
  ASSERT_TRUE(c && c->await<proto::Hello>(Millis(3000)));
  c->send(proto::encode(proto::Error{proto::ErrorCode::VersionMismatch, 1,
                                     "Hello: version 1 is not the server's version 2"}));
  std::deque<LinkEvent> pending;
  std::optional<LinkStatus> refused;
  auto deadline = Clock::now() + Millis(3000);
  while (!refused && Clock::now() < deadline)
    if (auto s = awaitEvent<event::StatusChanged>(link, pending, Millis(100));
        s && s->status.state == LinkState::Refused)
      refused = s->status;
  ASSERT_TRUE(refused);
  EXPECT_TRUE(refused->final);
  EXPECT_EQ(refused->detail, "Hello: version 1 is not the server's version 2");
  EXPECT_EQ(server.accept(Millis(500)), nullptr);  // no retry
}

TEST(ServerLink, RefusedSettingsAreUndoneAndTheRestIsRestoredOnReconnect) {
  FakeServer server;
  ServerLink link(fastOptions(server));
  link.outgoing().changeSettings({{proto::SettingKey::Shadows, false}});
  link.outgoing().setCamera({}, 1);
  auto c = server.accept(Millis(3000));
  ASSERT_TRUE(c && c->handshake(Millis(3000)));
  auto first = c->await<proto::SetSettings>(Millis(2000));
  ASSERT_TRUE(first);
  proto::Frame f = test::flatFrame(1, 64, 48, 10);
  f.info.settingsSequence = first->sequence;  // the server applied shadows=false
  c->send(proto::encode(f));
  std::deque<LinkEvent> pending;
  ASSERT_TRUE(awaitEvent<event::FrameArrived>(link, pending));
  link.outgoing().changeSettings({{proto::SettingKey::StreamMode, int64_t(1)}});
  link.flush();
  auto grid = c->await<proto::SetSettings>(Millis(2000));
  ASSERT_TRUE(grid);
  c->send(proto::encode(proto::Error{proto::ErrorCode::Unsupported, 0x0011,
                                     "SetSettings: stream_mode grid is not offered yet"}));
  auto refused = awaitEvent<event::SettingsRefused>(link, pending);
  ASSERT_TRUE(refused);
  ASSERT_EQ(refused->entries.size(), 1u);
  EXPECT_EQ(refused->entries[0].key, proto::SettingKey::StreamMode);
  c.reset();
  // The new session gets shadows=false again, not the refused grid mode.
  auto again = server.accept(Millis(3000));
  ASSERT_TRUE(again && again->handshake(Millis(3000)));
  auto restored = again->await<proto::SetSettings>(Millis(2000));
  ASSERT_TRUE(restored);
  ASSERT_EQ(restored->entries.size(), 1u);
  EXPECT_EQ(restored->entries[0].key, proto::SettingKey::Shadows);
  EXPECT_EQ(restored->entries[0].value, proto::Value(false));
  EXPECT_TRUE(again->await<proto::SetCamera>(Millis(2000)));
}

TEST(ServerLink, AcksOnlyGoToTheConnectionThatBroughtTheFrame) {
  OutgoingState out;
  out.ack(1, 10);
  out.ack(2, 11);
  auto due = out.takeDue(2);
  ASSERT_EQ(due.size(), 1u);
  auto payload = std::span<const uint8_t>(due[0]).subspan(proto::kHeaderSize);
  EXPECT_EQ(
      std::get<proto::FrameAck>(proto::decodeClientMessage(proto::MessageType::FrameAck, payload))
          .frameNumber,
      11u);
}

}  // namespace
}  // namespace paprsek::client
