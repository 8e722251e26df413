// Whole messages out of arbitrary pieces of received bytes, headers checked
// before any room is made for a payload.

#include "net/message_stream.h"

#include <gtest/gtest.h>

namespace paprsek::client {
namespace {

TEST(MessageStream, ReassemblesMessagesFromOneByteReadsAndManyInOneRead) {
  std::vector<uint8_t> bytes = proto::encode(proto::Pong{7, 8});
  auto more = proto::encode(proto::Pong{9, 10});
  bytes.insert(bytes.end(), more.begin(), more.end());
  MessageStream byteByByte;
  std::vector<uint64_t> tokens;
  for (uint8_t b : bytes) {
    byteByByte.append(std::span<const uint8_t>(&b, 1));
    while (auto m = byteByByte.next()) tokens.push_back(std::get<proto::Pong>(m->message).token);
  }
  EXPECT_EQ(tokens, (std::vector<uint64_t>{7, 9}));
  MessageStream whole;
  whole.append(bytes);
  auto first = whole.next();
  ASSERT_TRUE(first);
  EXPECT_EQ(first->wireBytes, proto::kHeaderSize + 16);
  EXPECT_TRUE(whole.next());
  EXPECT_FALSE(whole.next());
  EXPECT_EQ(whole.buffered(), 0u);
}

TEST(MessageStream, ALengthOverTheCapIsRefusedBeforeItsPayloadArrives) {
  std::vector<uint8_t> header;
  proto::appendHeader(header, proto::MessageType::Pong, 0xFFFFFFFF);
  MessageStream s;
  s.append(header);
  try {
    s.next();
    FAIL() << "an oversized header was accepted";
  } catch (const proto::ProtocolError& e) {
    EXPECT_EQ(e.code(), proto::ErrorCode::Oversized);
  }
}

TEST(MessageStream, AClientMessageTypeFromTheServerIsRefused) {
  std::vector<uint8_t> bytes = proto::encode(proto::Ping{1});
  MessageStream s;
  s.append(bytes);
  try {
    s.next();
    FAIL() << "a Ping from the server was accepted";
  } catch (const proto::ProtocolError& e) {
    EXPECT_EQ(e.code(), proto::ErrorCode::UnknownType);
  }
}

}  // namespace
}  // namespace paprsek::client
