#pragma once
// Bounds-checked little-endian reads from one message's payload. Every
// failure throws ProtocolError naming the message type and the offset.

#include <cstdint>
#include <span>
#include <string>

#include "protocol/error.h"
#include "protocol/message_type.h"

namespace paprsek::proto {

class WireReader {
 public:
  WireReader(MessageType type, std::span<const uint8_t> data) : type_(type), data_(data) {}

  uint8_t u8() { return uint8_t(little(1)); }
  uint16_t u16() { return uint16_t(little(2)); }
  uint32_t u32() { return uint32_t(little(4)); }
  uint64_t u64() { return little(8); }
  int64_t i64() { return int64_t(little(8)); }
  float f32();
  double f64();
  bool boolean(const char* field);
  /// A u16-length string of at most maxLength bytes.
  std::string string(const char* field, size_t maxLength);
  /// The next n bytes, as a view into the payload.
  std::span<const uint8_t> bytes(size_t n);
  std::span<const uint8_t> rest() { return bytes(remaining()); }

  size_t remaining() const { return data_.size() - offset_; }
  /// Throws when bytes are left over.
  void expectEnd() const;

  /// Throws ProtocolError(code, "<Type>: <text>").
  [[noreturn]] void fail(ErrorCode code, const std::string& text) const;
  MessageType type() const { return type_; }

 private:
  uint64_t little(size_t n);
  void need(size_t n) const;

  MessageType type_;
  std::span<const uint8_t> data_;
  size_t offset_ = 0;
};

}  // namespace paprsek::proto
