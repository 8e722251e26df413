// Every kind of bad input gets an Error naming the message type and the
// problem, then a close; the server and its other clients carry on.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "harness.h"
#include "protocol/wire_writer.h"

namespace paprsek::test {
namespace {

using proto::ErrorCode;
using proto::MessageType;
using proto::SettingKey;

std::vector<uint8_t> header(uint16_t type, uint32_t length, uint32_t magic = proto::kMagic) {
  std::vector<uint8_t> b;
  proto::WireWriter w(b);
  w.u32(magic);
  w.u16(type);
  w.u16(0);
  w.u32(length);
  return b;
}

std::vector<uint8_t> withPayload(std::vector<uint8_t> h, size_t n) {
  h.resize(h.size() + n, 0);
  return h;
}

std::vector<uint8_t> camera(proto::WireCamera c) {
  return proto::encode(proto::SetCamera{1, 0, c});
}

std::vector<uint8_t> settings(SettingKey key, proto::Value v) {
  return proto::encode(proto::SetSettings{1, {{key, v}}});
}

/// A SetSettings with a raw key the codec would not write.
std::vector<uint8_t> unknownSetting() {
  std::vector<uint8_t> m = header(uint16_t(MessageType::SetSettings), 4 + 2 + 2 + 1 + 1);
  proto::WireWriter w(m);
  w.u32(1);
  w.u16(1);
  w.u16(0x0777);
  w.u8(1);
  w.u8(1);
  return m;
}

struct BadInput {
  const char* name;
  std::vector<uint8_t> bytes;
  ErrorCode code;
  const char* text;  // a fragment of the Error's text
};

void PrintTo(const BadInput& input, std::ostream* out) { *out << input.name; }

std::vector<BadInput> cases() {
  float nan = std::nanf("");
  float inf = std::numeric_limits<float>::infinity();
  proto::WireCamera nanEye, infUp, fovNegative, fov0, fov180, zeroForward;
  nanEye.eye[0] = nan;
  infUp.up[1] = inf;
  fovNegative.fovY = -30;
  fov0.fovY = 0;
  fov180.fovY = 180;
  zeroForward.forward = {0, 0, 0};
  return {
      {"OverTheCap", withPayload(header(uint16_t(MessageType::SetCamera), 100000), 0),
       ErrorCode::Oversized, "SetCamera: payload length 100000 over the cap of 52"},
      {"UnknownType", header(0x4242, 0), ErrorCode::UnknownType,
       "type 0x4242: unknown message type"},
      {"ServerType", header(uint16_t(MessageType::Welcome), 0), ErrorCode::UnknownType,
       "Welcome: a server-to-client message"},
      {"ServerTypeFromClient", header(uint16_t(MessageType::GridFrame), 0), ErrorCode::UnknownType,
       "GridFrame: a server-to-client message sent by the client"},
      {"BadMagic", header(uint16_t(MessageType::Ping), 8, 0x54544548), ErrorCode::BadHeader,
       "bad magic"},
      {"TruncatedPayload", withPayload(header(uint16_t(MessageType::SetCamera), 20), 20),
       ErrorCode::Malformed, "SetCamera: truncated"},
      {"ZeroLengthCamera", header(uint16_t(MessageType::SetCamera), 0), ErrorCode::Malformed,
       "SetCamera: truncated"},
      {"TrailingBytes", withPayload(header(uint16_t(MessageType::SetSettings), 8), 8),
       ErrorCode::Malformed, "SetSettings: 2 unexpected trailing bytes"},
      {"FixedSizeTooLong", withPayload(header(uint16_t(MessageType::FrameAck), 6), 6),
       ErrorCode::Oversized, "FrameAck: payload length 6 over the cap of 4"},
      {"NanCamera", camera(nanEye), ErrorCode::InvalidValue,
       "SetCamera: camera: eye is not finite"},
      {"InfUp", camera(infUp), ErrorCode::InvalidValue, "SetCamera: camera: up is not finite"},
      {"FovNegative", camera(fovNegative), ErrorCode::InvalidValue, "fov must be in (0, 180)"},
      {"FovZero", camera(fov0), ErrorCode::InvalidValue,
       "SetCamera: camera: fov must be in (0, 180)"},
      {"Fov180", camera(fov180), ErrorCode::InvalidValue, "fov must be in (0, 180)"},
      {"ZeroForward", camera(zeroForward), ErrorCode::InvalidValue, "forward has zero length"},
      {"SizeZero", settings(SettingKey::Width, int64_t(0)), ErrorCode::InvalidValue,
       "SetSettings: width: expected 1..4096, got 0"},
      {"SizeOverCap", settings(SettingKey::Height, int64_t(5000)), ErrorCode::InvalidValue,
       "SetSettings: height: expected 1..4096, got 5000"},
      {"BadEnum", settings(SettingKey::StreamMode, int64_t(7)), ErrorCode::InvalidValue,
       "SetSettings: stream_mode: expected 0..1 (jpeg, grid), got 7"},
      {"WrongValueType", settings(SettingKey::Shadows, 1.0), ErrorCode::InvalidValue,
       "SetSettings: shadows: expected a bool, got a float"},
      {"UnknownSetting", unknownSetting(), ErrorCode::InvalidValue,
       "SetSettings: unknown setting key 0x777"},
      {"SecondHello", proto::encode(proto::Hello{}), ErrorCode::UnexpectedMessage,
       "Hello: handshake already done"},
      {"AckOfNoFrame", proto::encode(proto::FrameAck{999}), ErrorCode::InvalidValue,
       "FrameAck: frame 999 is not in flight"},
      {"SceneOutOfRange", proto::encode(proto::SelectScene{500}), ErrorCode::InvalidValue,
       "SelectScene: scene 500 out of range"},
  };
}

void expectRefused(uint16_t port, const BadInput& input) {
  probe::ClientOptions o;
  o.port = port;
  ProbeClient client(o);
  client.connection().send(input.bytes);
  auto e = errorThenClose(client.connection());
  ASSERT_TRUE(e) << input.name;
  EXPECT_EQ(e->code, input.code) << input.name << ": " << e->text;
  EXPECT_NE(e->text.find(input.text), std::string::npos)
      << input.name << ": '" << e->text << "' lacks '" << input.text << "'";
}

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, ErrorThenClose) {
  ServerProcess server;
  expectRefused(server.port(), GetParam());
}

INSTANTIATE_TEST_SUITE_P(Cases, BadInputTest, ::testing::ValuesIn(cases()),
                         [](const auto& param) { return std::string(param.param.name); });

TEST(BadInput, OtherClientsCarryOn) {
  ServerProcess server;
  ProbeClient bystander(clientOptions(server));
  auto s = quietSettings();
  s[2] = {SettingKey::AnimationPaused, false};
  bystander.sendSettings(s);
  bystander.sendCamera(sceneCamera(bystander, 1));
  ASSERT_TRUE(bystander.nextFrame(Millis(5000)));
  for (const BadInput& input : cases()) {
    expectRefused(server.port(), input);
    ASSERT_TRUE(bystander.nextFrame(Millis(2000))) << "bystander stalled after " << input.name;
  }
  // Garbage that is not even a header, then a vanished peer.
  {
    probe::Connection raw("127.0.0.1", server.port(), Millis(2000));
    raw.send(std::vector<uint8_t>{1, 2, 3});
  }
  ASSERT_TRUE(bystander.nextFrame(Millis(2000)));
}

}  // namespace
}  // namespace paprsek::test
