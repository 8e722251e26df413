// Issue 7's table, the framing half: lengths that wrap, caps for every
// type, empty payloads for every type, counts that overflow, unknown types,
// truncation and fragmentation. Each refusal is an Error naming the type,
// then a close, and never disturbs another client.

#include <gtest/gtest.h>

#include <thread>

#include "harness.h"
#include "raw_bytes.h"

namespace paprsek::test {
namespace {

using proto::Direction;
using proto::ErrorCode;
using proto::MessageType;
using proto::MessageTypeInfo;
using proto::SettingKey;

/// A client past the handshake sends `bytes`; returns the Error it gets.
std::optional<proto::Error> refusal(uint16_t port, const std::vector<uint8_t>& bytes) {
  probe::ClientOptions o;
  o.port = port;
  ProbeClient client(o);
  client.connection().send(bytes);
  return errorThenClose(client.connection());
}

/// A bystander streaming small frames, to show others are unaffected.
struct Bystander {
  explicit Bystander(const ServerProcess& server) : client(clientOptions(server)) {
    auto s = quietSettings();
    s[2] = {SettingKey::AnimationPaused, false};
    client.sendSettings(s);
    client.sendCamera(sceneCamera(client, 1));
  }
  bool streams() { return client.nextFrame(Millis(3000)).has_value(); }
  ProbeClient client;
};

std::vector<const MessageTypeInfo*> clientTypes() {
  std::vector<const MessageTypeInfo*> out;
  for (const MessageTypeInfo& t : proto::messageTypes())
    if (t.direction == Direction::ClientToServer) out.push_back(&t);
  return out;
}

TEST(Limits, LengthThatWouldWrapIsRefusedBeforeAllocation) {
  ServerProcess server;
  Bystander bystander(server);
  for (MessageType type : {MessageType::SetSettings, MessageType::Ping, MessageType::Bye}) {
    auto e = refusal(server.port(), rawHeader(uint16_t(type), 0xFFFFFFFFu));
    ASSERT_TRUE(e);
    EXPECT_EQ(e->code, ErrorCode::Oversized);
    EXPECT_NE(e->text.find("payload length 4294967295 over the cap"), std::string::npos) << e->text;
  }
  EXPECT_TRUE(bystander.streams());
}

TEST(Limits, OneOverTheCapIsRefusedForEveryType) {
  ServerProcess server;
  Bystander bystander(server);
  for (const MessageTypeInfo& t : proto::messageTypes()) {
    auto e = refusal(server.port(), rawHeader(uint16_t(t.type), t.maxPayload + 1));
    ASSERT_TRUE(e) << t.name;
    if (t.direction == Direction::ClientToServer) {
      EXPECT_EQ(e->code, ErrorCode::Oversized) << t.name;
      EXPECT_EQ(e->text, std::string(t.name) + ": payload length " +
                             std::to_string(t.maxPayload + 1) + " over the cap of " +
                             std::to_string(t.maxPayload));
    } else {
      EXPECT_EQ(e->code, ErrorCode::UnknownType) << t.name << ": " << e->text;
    }
    EXPECT_EQ(e->messageType, uint16_t(t.type));
    ASSERT_TRUE(bystander.streams()) << "bystander stalled after " << t.name;
  }
}

TEST(Limits, EmptyPayloadOfEveryTypeIsHandledWithoutStall) {
  ServerProcess server;
  for (const MessageTypeInfo* t : clientTypes()) {
    probe::ClientOptions o;
    o.port = server.port();
    ProbeClient client(o);
    auto start = std::chrono::steady_clock::now();
    client.connection().send(rawHeader(uint16_t(t->type), 0));
    if (t->type == MessageType::Bye) {
      EXPECT_TRUE(client.connection().waitForClose(Millis(3000)));  // a valid Bye
    } else {
      auto e = errorThenClose(client.connection());
      ASSERT_TRUE(e) << t->name;
      bool expected = e->code == ErrorCode::Malformed || e->code == ErrorCode::UnexpectedMessage;
      EXPECT_TRUE(expected) << t->name << ": " << e->text;
      EXPECT_EQ(e->text.rfind(t->name, 0), 0u) << e->text;
    }
    EXPECT_LT(std::chrono::steady_clock::now() - start, Millis(2500)) << t->name;
  }
}

TEST(Limits, CountThatWouldOverflowIsRefused) {
  ServerProcess server;
  // 65535 entries x 11 bytes would be 720885 bytes: the count is refused
  // before any entry is read or reserved.
  std::vector<uint8_t> m = rawHeader(uint16_t(MessageType::SetSettings), 6);
  proto::WireWriter w(m);
  w.u32(1);
  w.u16(0xFFFF);
  auto e = refusal(server.port(), m);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, ErrorCode::Malformed);
  EXPECT_EQ(e->text, "SetSettings: 65535 entries over the limit of 64");
}

TEST(Limits, UnknownTypesAreRefusedAndNamed) {
  ServerProcess server;
  for (uint16_t type : {uint16_t(0x0000), uint16_t(0x0016), uint16_t(0x7FFF), uint16_t(0xFFFF)}) {
    auto e = refusal(server.port(), rawHeader(type, 0));
    ASSERT_TRUE(e);
    EXPECT_EQ(e->code, ErrorCode::UnknownType);
    EXPECT_EQ(e->text, proto::messageTypeName(type) + ": unknown message type");
  }
}

TEST(Limits, TruncatedMessageIsNeverAppliedAndTheSessionIsFreed) {
  ServerProcess server;
  ProbeClient watcher(clientOptions(server));
  watcher.sendSettings(quietSettings());
  watcher.sendCamera(sceneCamera(watcher, 1));
  auto before = watcher.nextFrame(Millis(5000));
  ASSERT_TRUE(before);
  {
    ProbeClient cut(clientOptions(server));
    cut.sendSettings(quietSettings());
    cut.sendCamera(sceneCamera(cut, 1));
    ASSERT_TRUE(cut.nextFrame(Millis(5000)));
    std::vector<uint8_t> m =
        proto::encode(proto::SetSettings{9, {{SettingKey::Width, int64_t(200)}}});
    m.resize(m.size() - 5);  // end of stream in the middle of the value
    cut.connection().send(m);
    cut.connection().shutdownSend();
    // Until the close: only frames of the settings that arrived whole.
    try {
      while (auto f = cut.nextFrame(Millis(2000))) EXPECT_EQ(f->info.width, 160);
    } catch (const probe::ConnectionError&) {
    }
  }
  // The server forgets the session: the watcher's frames count 1 client.
  watcher.sendCamera(shiftedCamera(watcher, 1, 0.1f));
  auto freed = frameWhere(watcher, [&](const ReceivedFrame& f) {
    watcher.sendCamera(shiftedCamera(watcher, 1, 0.1f));
    return statInt(f, proto::StatKey::Clients) == 1;
  });
  EXPECT_TRUE(freed);
}

/// Hello, settings, camera as one byte string.
std::vector<uint8_t> sessionBytes() {
  std::vector<uint8_t> all;
  for (auto m :
       {proto::encode(proto::Hello{proto::kProtocolVersion, proto::kCapJpeg, "frag"}),
        proto::encode(proto::SetSettings{5, quietSettings(96, 64)}),
        proto::encode(proto::SetCamera{3, 0, proto::WireCamera{}}), proto::encode(proto::Ping{42})})
    all.insert(all.end(), m.begin(), m.end());
  return all;
}

/// Reads until a frame and the Pong have come; checks what they carry.
void expectFrameAndPong(probe::Connection& c) {
  bool frame = false, pong = false;
  auto deadline = std::chrono::steady_clock::now() + Millis(8000);
  while (!(frame && pong) && std::chrono::steady_clock::now() < deadline) {
    auto m = c.receive(Millis(200));
    if (!m) continue;
    ASSERT_FALSE(std::holds_alternative<proto::Error>(*m)) << std::get<proto::Error>(*m).text;
    if (auto* f = std::get_if<proto::Frame>(&*m)) {
      EXPECT_EQ(f->info.settingsSequence, 5u);
      EXPECT_EQ(f->info.cameraSequence, 3u);
      EXPECT_EQ(f->info.width, 96);
      frame = true;
    }
    if (auto* p = std::get_if<proto::Pong>(&*m)) pong = p->token == 42;
  }
  EXPECT_TRUE(frame);
  EXPECT_TRUE(pong);
}

TEST(Limits, OneByteWritesGiveTheSameResult) {
  ServerProcess server;
  probe::Connection c("127.0.0.1", server.port(), Millis(2000));
  for (uint8_t byte : sessionBytes()) {
    c.send(std::span<const uint8_t>(&byte, 1));
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  expectFrameAndPong(c);
}

TEST(Limits, ManyMessagesInOneWriteGiveTheSameResult) {
  ServerProcess server;
  probe::Connection c("127.0.0.1", server.port(), Millis(2000));
  c.send(sessionBytes());
  expectFrameAndPong(c);
}

}  // namespace
}  // namespace paprsek::test
