#pragma once
// The fixed 12-byte header in front of every message:
//   u32 magic "PAPR" | u16 type | u16 flags (0) | u32 payload length

#include <cstdint>
#include <span>
#include <vector>

#include "protocol/limits.h"
#include "protocol/message_type.h"

namespace paprsek::proto {

struct Header {
  uint16_t type = 0;
  uint16_t flags = 0;
  uint32_t length = 0;
};

void appendHeader(std::vector<uint8_t>& out, MessageType type, uint32_t length);

/// Reads the header; throws ProtocolError (BadHeader) on a wrong magic.
Header parseHeader(std::span<const uint8_t, kHeaderSize> bytes);

/// Checks a parsed header for a receiver that accepts messages travelling
/// in `direction`: a known, unreserved type of that direction, no flags,
/// a length within the type's cap. Throws ProtocolError; else the type.
const MessageTypeInfo& checkHeader(const Header& header, Direction direction);

}  // namespace paprsek::proto
