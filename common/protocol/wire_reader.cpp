#include "protocol/wire_reader.h"

#include <bit>

namespace paprsek::proto {

void WireReader::fail(ErrorCode code, const std::string& text) const {
  throw ProtocolError(code, uint16_t(type_), std::string(messageTypeName(type_)) + ": " + text);
}

void WireReader::need(size_t n) const {
  if (n <= remaining()) return;
  fail(ErrorCode::Malformed, "truncated: needs " + std::to_string(n) + " bytes at offset " +
                                 std::to_string(offset_) + ", " + std::to_string(remaining()) +
                                 " left");
}

uint64_t WireReader::little(size_t n) {
  need(n);
  uint64_t v = 0;
  for (size_t i = 0; i < n; ++i) v |= uint64_t(data_[offset_ + i]) << (8 * i);
  offset_ += n;
  return v;
}

float WireReader::f32() { return std::bit_cast<float>(u32()); }
double WireReader::f64() { return std::bit_cast<double>(u64()); }

bool WireReader::boolean(const char* field) {
  uint8_t v = u8();
  if (v > 1)
    fail(ErrorCode::InvalidValue,
         std::string(field) + ": expected 0 or 1, got " + std::to_string(v));
  return v == 1;
}

std::string WireReader::string(const char* field, size_t maxLength) {
  uint16_t length = u16();
  if (length > maxLength)
    fail(ErrorCode::Malformed, std::string(field) + ": length " + std::to_string(length) +
                                   " over the limit of " + std::to_string(maxLength));
  auto b = bytes(length);
  return std::string(b.begin(), b.end());
}

std::span<const uint8_t> WireReader::bytes(size_t n) {
  need(n);
  auto b = data_.subspan(offset_, n);
  offset_ += n;
  return b;
}

void WireReader::expectEnd() const {
  if (remaining() != 0)
    fail(ErrorCode::Malformed, std::to_string(remaining()) + " unexpected trailing bytes");
}

}  // namespace paprsek::proto
