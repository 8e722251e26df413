#include <gtest/gtest.h>

#include "protocol/codec.h"
#include "protocol/header.h"

namespace paprsek::proto {
namespace {

std::span<const uint8_t, kHeaderSize> headerOf(const std::vector<uint8_t>& m) {
  return std::span<const uint8_t, kHeaderSize>(m.data(), kHeaderSize);
}

std::vector<uint8_t> rawHeader(uint32_t magic, uint16_t type, uint16_t flags, uint32_t length) {
  std::vector<uint8_t> b;
  WireWriter w(b);
  w.u32(magic);
  w.u16(type);
  w.u16(flags);
  w.u32(length);
  return b;
}

ErrorCode checkFails(const std::vector<uint8_t>& bytes, Direction d, std::string& text) {
  try {
    checkHeader(parseHeader(headerOf(bytes)), d);
  } catch (const ProtocolError& e) {
    text = e.what();
    return e.code();
  }
  ADD_FAILURE() << "header accepted";
  return ErrorCode::Internal;
}

TEST(Header, LayoutIsMagicTypeFlagsLength) {
  auto m = encode(FrameAck{7});
  ASSERT_EQ(m.size(), kHeaderSize + 4);
  EXPECT_EQ(std::string(m.begin(), m.begin() + 4), "PAPR");
  Header h = parseHeader(headerOf(m));
  EXPECT_EQ(h.type, uint16_t(MessageType::FrameAck));
  EXPECT_EQ(h.flags, 0);
  EXPECT_EQ(h.length, 4u);
  EXPECT_EQ(&checkHeader(h, Direction::ClientToServer), &messageTypeInfo(MessageType::FrameAck));
}

TEST(Header, BadMagic) {
  std::string text;
  EXPECT_EQ(checkFails(rawHeader(0x50545448, 1, 0, 0), Direction::ClientToServer, text),
            ErrorCode::BadHeader);
  EXPECT_NE(text.find("bad magic"), std::string::npos);
}

TEST(Header, UnknownType) {
  std::string text;
  EXPECT_EQ(checkFails(rawHeader(kMagic, 0x4242, 0, 0), Direction::ClientToServer, text),
            ErrorCode::UnknownType);
  EXPECT_EQ(text, "type 0x4242: unknown message type");
}

TEST(Header, GridTypesAreAcceptedFromTheServerOnly) {
  for (auto type :
       {MessageType::GridFrame, MessageType::SceneAsset, MessageType::SceneAssetChunk}) {
    auto bytes = rawHeader(kMagic, uint16_t(type), 0, 14);
    EXPECT_EQ(checkHeader(parseHeader(headerOf(bytes)), Direction::ServerToClient).type, type);
    std::string text;
    EXPECT_EQ(checkFails(bytes, Direction::ClientToServer, text), ErrorCode::UnknownType);
    EXPECT_NE(text.find("a server-to-client message sent by the client"), std::string::npos)
        << text;
  }
}

TEST(Header, WrongDirection) {
  std::string text;
  EXPECT_EQ(checkFails(encode(Pong{1, 2}), Direction::ClientToServer, text),
            ErrorCode::UnknownType);
  EXPECT_EQ(text, "Pong: a server-to-client message sent by the client");
  EXPECT_EQ(checkFails(encode(Ping{1}), Direction::ServerToClient, text), ErrorCode::UnknownType);
}

TEST(Header, ReservedFlagsMustBeZero) {
  std::string text;
  EXPECT_EQ(checkFails(rawHeader(kMagic, uint16_t(MessageType::Ping), 1, 8),
                       Direction::ClientToServer, text),
            ErrorCode::BadHeader);
  EXPECT_NE(text.find("Ping: reserved header flags"), std::string::npos);
}

TEST(Header, LengthOverTheTypesCapIsRefusedBeforeAnyPayload) {
  for (const MessageTypeInfo& info : messageTypes()) {
    if (info.reserved) continue;
    std::string text;
    auto bytes = rawHeader(kMagic, uint16_t(info.type), 0, info.maxPayload + 1);
    EXPECT_EQ(checkFails(bytes, info.direction, text), ErrorCode::Oversized) << info.name;
    EXPECT_EQ(text, std::string(info.name) + ": payload length " +
                        std::to_string(info.maxPayload + 1) + " over the cap of " +
                        std::to_string(info.maxPayload));
    auto atCap = rawHeader(kMagic, uint16_t(info.type), 0, info.maxPayload);
    EXPECT_NO_THROW(checkHeader(parseHeader(headerOf(atCap)), info.direction)) << info.name;
  }
}

TEST(Header, HugeLengthIsRefused) {
  std::string text;
  EXPECT_EQ(checkFails(rawHeader(kMagic, uint16_t(MessageType::Frame), 0, 0xFFFFFFFF),
                       Direction::ServerToClient, text),
            ErrorCode::Oversized);
}

TEST(Header, EveryTypeHasAUniqueValueAndName) {
  auto types = messageTypes();
  for (size_t i = 0; i < types.size(); ++i)
    for (size_t j = i + 1; j < types.size(); ++j) {
      EXPECT_NE(types[i].type, types[j].type);
      EXPECT_STRNE(types[i].name, types[j].name);
    }
}

}  // namespace
}  // namespace paprsek::proto
