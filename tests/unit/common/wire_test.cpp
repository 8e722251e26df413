#include <gtest/gtest.h>

#include <cmath>

#include "protocol/wire_reader.h"
#include "protocol/wire_writer.h"

namespace paprsek::proto {
namespace {

TEST(Wire, RoundTripsEveryWidthLittleEndian) {
  std::vector<uint8_t> bytes;
  WireWriter w(bytes);
  w.u8(0xAB);
  w.u16(0x1234);
  w.u32(0xDEADBEEF);
  w.u64(0x0102030405060708ull);
  w.i64(-5);
  w.f32(1.5f);
  w.f64(-2.25);
  w.string("paprsek");
  EXPECT_EQ(bytes[1], 0x34);  // low byte first
  EXPECT_EQ(bytes[2], 0x12);

  WireReader r(MessageType::Ping, bytes);
  EXPECT_EQ(r.u8(), 0xAB);
  EXPECT_EQ(r.u16(), 0x1234);
  EXPECT_EQ(r.u32(), 0xDEADBEEFu);
  EXPECT_EQ(r.u64(), 0x0102030405060708ull);
  EXPECT_EQ(r.i64(), -5);
  EXPECT_EQ(r.f32(), 1.5f);
  EXPECT_EQ(r.f64(), -2.25);
  EXPECT_EQ(r.string("name", 64), "paprsek");
  EXPECT_NO_THROW(r.expectEnd());
}

TEST(Wire, TruncatedReadNamesTypeAndOffset) {
  std::vector<uint8_t> bytes{1, 2, 3};
  WireReader r(MessageType::FrameAck, bytes);
  try {
    r.u32();
    FAIL() << "no throw";
  } catch (const ProtocolError& e) {
    EXPECT_EQ(e.code(), ErrorCode::Malformed);
    EXPECT_EQ(e.messageType(), uint16_t(MessageType::FrameAck));
    EXPECT_STREQ(e.what(), "FrameAck: truncated: needs 4 bytes at offset 0, 3 left");
  }
}

TEST(Wire, EmptyInputFailsTheFirstRead) {
  WireReader r(MessageType::Ping, {});
  EXPECT_THROW(r.u8(), ProtocolError);
}

TEST(Wire, StringOverItsLimitFailsBeforeReadingIt) {
  std::vector<uint8_t> bytes;
  WireWriter(bytes).string(std::string(65, 'x'));
  WireReader r(MessageType::Hello, bytes);
  try {
    r.string("client name", 64);
    FAIL() << "no throw";
  } catch (const ProtocolError& e) {
    EXPECT_EQ(e.code(), ErrorCode::Malformed);
    EXPECT_NE(std::string(e.what()).find("client name: length 65 over the limit of 64"),
              std::string::npos);
  }
}

TEST(Wire, StringLongerThanThePayloadIsTruncation) {
  std::vector<uint8_t> bytes{10, 0, 'a', 'b'};  // says 10 bytes, has 2
  WireReader r(MessageType::Hello, bytes);
  EXPECT_THROW(r.string("client name", 64), ProtocolError);
}

TEST(Wire, BooleanMustBeZeroOrOne) {
  std::vector<uint8_t> bytes{0, 1, 2};
  WireReader r(MessageType::SetSettings, bytes);
  EXPECT_FALSE(r.boolean("x"));
  EXPECT_TRUE(r.boolean("x"));
  EXPECT_THROW(r.boolean("x"), ProtocolError);
}

TEST(Wire, TrailingBytesAreAnError) {
  std::vector<uint8_t> bytes{1, 2};
  WireReader r(MessageType::Ping, bytes);
  r.u8();
  try {
    r.expectEnd();
    FAIL() << "no throw";
  } catch (const ProtocolError& e) {
    EXPECT_STREQ(e.what(), "Ping: 1 unexpected trailing bytes");
  }
}

TEST(Wire, NonFiniteFloatsSurviveTheWire) {
  // Validation is the decoders' job; the reader returns what was sent.
  std::vector<uint8_t> bytes;
  WireWriter(bytes).f32(std::nanf(""));
  WireReader r(MessageType::SetCamera, bytes);
  EXPECT_TRUE(std::isnan(r.f32()));
}

}  // namespace
}  // namespace paprsek::proto
