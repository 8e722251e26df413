// Every message type: round trip, every truncation, trailing bytes, an
// empty payload, and field validation.

#include <gtest/gtest.h>

#include <cmath>

#include "protocol/codec.h"
#include "protocol/stats.h"

namespace paprsek::proto {
namespace {

WireCamera camera() { return {{1, 2, 3}, {0, 0, -1}, {0, 1, 0}, 70}; }

std::vector<ClientMessage> clientSamples() {
  AuthResponse auth;
  for (size_t i = 0; i < auth.proof.size(); ++i) auth.proof[i] = uint8_t(i * 7);
  return {Hello{kProtocolVersion, kCapJpeg, "probe"},
          auth,
          SetCamera{42, 123456789, camera()},
          SetSettings{3,
                      {{SettingKey::Width, int64_t(320)},
                       {SettingKey::Shadows, false},
                       {SettingKey::AnimationTime, 2.5}}},
          SelectScene{2},
          FrameAck{17},
          Ping{99},
          Bye{}};
}

std::vector<ServerMessage> serverSamples() {
  AuthChallenge challenge;
  for (size_t i = 0; i < challenge.nonce.size(); ++i) challenge.nonce[i] = uint8_t(255 - i);
  Welcome welcome{kProtocolVersion,
                  kCapJpeg,
                  2,
                  1,
                  "srv",
                  {{"spheres", camera(), false}, {"mirrors", camera(), true}}};
  FrameInfo info{5, 42, 3, 123456789, FrameKind::Refined, 1, 160, 120, 2.5, 12.5f, 1.25f};
  Frame frame{info, {0xFF, 0xD8, 1, 2, 3, 0xFF, 0xD9}};
  Stats stats{5,
              {{uint16_t(StatKey::ShadowRays), int64_t(1234)},
               {uint16_t(StatKey::TraceMs), 3.5},
               {uint16_t(StatKey::Shadows), true},
               {0x7777, int64_t(1)}}};  // unknown keys are kept
  return {welcome,
          challenge,
          frame,
          stats,
          Pong{99, 1000},
          Error{ErrorCode::InvalidValue, uint16_t(MessageType::SetCamera), "SetCamera: bad"}};
}

std::span<const uint8_t> payloadOf(const std::vector<uint8_t>& m) {
  return std::span<const uint8_t>(m).subspan(kHeaderSize);
}

ErrorCode clientError(MessageType type, std::span<const uint8_t> payload) {
  try {
    decodeClientMessage(type, payload);
  } catch (const ProtocolError& e) {
    EXPECT_EQ(e.messageType(), uint16_t(type));
    EXPECT_EQ(std::string(e.what()).rfind(messageTypeName(type), 0), 0u) << e.what();
    return e.code();
  }
  return ErrorCode(0);
}

ErrorCode serverError(MessageType type, std::span<const uint8_t> payload) {
  try {
    decodeServerMessage(type, payload);
  } catch (const ProtocolError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(messageTypeName(type), 0), 0u) << e.what();
    return e.code();
  }
  return ErrorCode(0);
}

TEST(Messages, ClientMessagesRoundTrip) {
  for (const ClientMessage& m : clientSamples()) {
    auto bytes = encode(m);
    Header h = parseHeader(std::span<const uint8_t, kHeaderSize>(bytes.data(), kHeaderSize));
    const auto& info = checkHeader(h, Direction::ClientToServer);
    EXPECT_EQ(info.type, typeOf(m));
    EXPECT_EQ(h.length, bytes.size() - kHeaderSize);
    EXPECT_EQ(decodeClientMessage(info.type, payloadOf(bytes)), m) << info.name;
  }
}

TEST(Messages, ServerMessagesRoundTrip) {
  for (const ServerMessage& m : serverSamples()) {
    auto bytes = encode(m);
    Header h = parseHeader(std::span<const uint8_t, kHeaderSize>(bytes.data(), kHeaderSize));
    const auto& info = checkHeader(h, Direction::ServerToClient);
    EXPECT_EQ(info.type, typeOf(m));
    EXPECT_EQ(decodeServerMessage(info.type, payloadOf(bytes)), m) << info.name;
  }
}

TEST(Messages, FixedSizesMatchTheirCaps) {
  EXPECT_EQ(encode(SetCamera{}).size() - kHeaderSize,
            messageTypeInfo(MessageType::SetCamera).maxPayload);
  EXPECT_EQ(encode(AuthResponse{}).size() - kHeaderSize, 32u);
  EXPECT_EQ(encode(Bye{}).size(), kHeaderSize);
}

TEST(Messages, EveryTruncationOfAClientMessageIsRefused) {
  for (const ClientMessage& m : clientSamples()) {
    auto bytes = encode(m);
    auto payload = payloadOf(bytes);
    for (size_t n = 0; n < payload.size(); ++n)
      EXPECT_EQ(clientError(typeOf(m), payload.first(n)), ErrorCode::Malformed)
          << messageTypeName(typeOf(m)) << " cut to " << n << " bytes";
  }
}

TEST(Messages, EveryTruncationOfAServerMessageIsRefused) {
  for (const ServerMessage& m : serverSamples()) {
    auto bytes = encode(m);
    auto payload = payloadOf(bytes);
    // A Frame's JPEG is the rest of the payload: only the fixed part can be cut.
    size_t cuts = std::holds_alternative<Frame>(m) ? kFrameInfoSize + 1 : payload.size();
    for (size_t n = 0; n < cuts; ++n)
      EXPECT_EQ(serverError(typeOf(m), payload.first(n)), ErrorCode::Malformed)
          << messageTypeName(typeOf(m)) << " cut to " << n << " bytes";
  }
}

TEST(Messages, TrailingBytesAreRefused) {
  for (const ClientMessage& m : clientSamples()) {
    auto bytes = encode(m);
    bytes.push_back(0);
    EXPECT_EQ(clientError(typeOf(m), payloadOf(bytes)), ErrorCode::Malformed)
        << messageTypeName(typeOf(m));
  }
  for (const ServerMessage& m : serverSamples()) {
    if (std::holds_alternative<Frame>(m)) continue;  // trailing bytes are JPEG
    auto bytes = encode(m);
    bytes.push_back(0);
    EXPECT_EQ(serverError(typeOf(m), payloadOf(bytes)), ErrorCode::Malformed)
        << messageTypeName(typeOf(m));
  }
}

TEST(Messages, ZeroLengthPayloadIsOnlyValidForBye) {
  for (const MessageTypeInfo& info : messageTypes()) {
    if (info.reserved) continue;
    if (info.type == MessageType::Bye) {
      EXPECT_EQ(clientError(info.type, {}), ErrorCode(0));
      continue;
    }
    ErrorCode code = info.direction == Direction::ClientToServer ? clientError(info.type, {})
                                                                 : serverError(info.type, {});
    EXPECT_EQ(code, ErrorCode::Malformed) << info.name;
  }
}

TEST(Messages, HelloOfAnotherVersionDecodesToItsVersionOnly) {
  std::vector<uint8_t> payload{2, 0, 0xEE};  // version 2, then an unknown layout
  auto m = std::get<Hello>(decodeClientMessage(MessageType::Hello, payload));
  EXPECT_EQ(m.version, 2);
}

TEST(Messages, HelloNameOverTheLimitIsRefused) {
  std::vector<uint8_t> payload;
  WireWriter w(payload);
  w.u16(kProtocolVersion);
  w.u32(kCapJpeg);
  w.string(std::string(65, 'n'));
  EXPECT_EQ(clientError(MessageType::Hello, payload), ErrorCode::Malformed);
}

TEST(Messages, CameraValidation) {
  auto bad = [](WireCamera c) {
    return clientError(MessageType::SetCamera, payloadOf(encode(SetCamera{1, 0, c})));
  };
  float nan = std::nanf(""), inf = INFINITY;
  WireCamera c = camera();
  EXPECT_EQ(bad(c), ErrorCode(0));
  for (float fov : {0.0f, 180.0f, -5.0f, 200.0f, nan, inf}) {
    c = camera();
    c.fovY = fov;
    EXPECT_EQ(bad(c), ErrorCode::InvalidValue) << fov;
  }
  c = camera(), c.eye[1] = nan;
  EXPECT_EQ(bad(c), ErrorCode::InvalidValue);
  c = camera(), c.forward[2] = inf;
  EXPECT_EQ(bad(c), ErrorCode::InvalidValue);
  c = camera(), c.up = {0, -inf, 0};
  EXPECT_EQ(bad(c), ErrorCode::InvalidValue);
  c = camera(), c.forward = {0, 0, 0};
  EXPECT_EQ(bad(c), ErrorCode::InvalidValue);
  c = camera(), c.up = {0, 0, 0};
  EXPECT_EQ(bad(c), ErrorCode::InvalidValue);
  c = camera(), c.up = {0, 0, 3};  // parallel to forward
  EXPECT_EQ(bad(c), ErrorCode::InvalidValue);
}

TEST(Messages, CameraErrorTextNamesTheProblem) {
  WireCamera c = camera();
  c.fovY = 0;
  try {
    decodeClientMessage(MessageType::SetCamera, payloadOf(encode(SetCamera{1, 0, c})));
    FAIL();
  } catch (const ProtocolError& e) {
    EXPECT_NE(std::string(e.what()).find("SetCamera: camera: fov must be in (0, 180)"),
              std::string::npos)
        << e.what();
  }
}

TEST(Messages, WelcomeCurrentSceneMustBeListed) {
  Welcome w{kProtocolVersion, kCapJpeg, 2, 1, "srv", {{"only", camera(), false}}};
  EXPECT_EQ(serverError(MessageType::Welcome, payloadOf(encode(w))), ErrorCode::InvalidValue);
}

TEST(Messages, WelcomeWithZeroCreditsIsRefused) {
  Welcome w{kProtocolVersion, kCapJpeg, 0, 0, "srv", {{"only", camera(), false}}};
  EXPECT_EQ(serverError(MessageType::Welcome, payloadOf(encode(w))), ErrorCode::InvalidValue);
}

TEST(Messages, FrameFieldsAreValidated) {
  FrameInfo info{1, 1, 1, 0, FrameKind::Draft, 0, 160, 120, 0, 1, 1};
  std::vector<uint8_t> jpeg{1, 2, 3};
  auto withInfo = [&](FrameInfo i) {
    return serverError(MessageType::Frame, payloadOf(encodeFrame(i, jpeg)));
  };
  EXPECT_EQ(withInfo(info), ErrorCode(0));
  FrameInfo zeroWidth = info;
  zeroWidth.width = 0;
  EXPECT_EQ(withInfo(zeroWidth), ErrorCode::InvalidValue);
  FrameInfo tooTall = info;
  tooTall.height = kMaxFrameDimension + 1;
  EXPECT_EQ(withInfo(tooTall), ErrorCode::InvalidValue);
  FrameInfo badKind = info;
  badKind.kind = FrameKind(9);
  EXPECT_EQ(withInfo(badKind), ErrorCode::InvalidValue);
  EXPECT_EQ(serverError(MessageType::Frame, payloadOf(encodeFrame(info, {}))),
            ErrorCode::Malformed);
}

TEST(Messages, ErrorTextIsCutToItsLimitWhenEncoded) {
  Error e{ErrorCode::Internal, 0, std::string(5000, 'x')};
  auto decoded = std::get<Error>(decodeServerMessage(MessageType::Error, payloadOf(encode(e))));
  EXPECT_EQ(decoded.text.size(), kMaxErrorTextLength);
}

TEST(Messages, StatsOverTheEntryLimitAreRefused) {
  std::vector<uint8_t> payload;
  WireWriter w(payload);
  w.u32(1);
  w.u16(uint16_t(kMaxStatsPerMessage + 1));
  EXPECT_EQ(serverError(MessageType::Stats, payload), ErrorCode::Malformed);
}

TEST(Messages, EncodingOverTheCapThrows) {
  Frame huge;
  huge.info = {1, 1, 1, 0, FrameKind::Draft, 0, 16, 16, 0, 0, 0};
  huge.jpeg.resize(messageTypeInfo(MessageType::Frame).maxPayload);
  EXPECT_THROW(encode(huge), std::length_error);
}

}  // namespace
}  // namespace paprsek::proto
