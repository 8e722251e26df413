#pragma once
// Hand-made wire bytes for the tests that send what a correct client never
// would: headers with any type and length, payloads cut short.

#include <cstdint>
#include <vector>

#include "protocol/limits.h"
#include "protocol/wire_writer.h"

namespace paprsek::test {

inline std::vector<uint8_t> rawHeader(uint16_t type, uint32_t length,
                                      uint32_t magic = proto::kMagic) {
  std::vector<uint8_t> b;
  proto::WireWriter w(b);
  w.u32(magic);
  w.u16(type);
  w.u16(0);
  w.u32(length);
  return b;
}

/// A header followed by `n` zero bytes.
inline std::vector<uint8_t> rawMessage(uint16_t type, uint32_t length, size_t n) {
  std::vector<uint8_t> b = rawHeader(type, length);
  b.resize(b.size() + n, 0);
  return b;
}

}  // namespace paprsek::test
