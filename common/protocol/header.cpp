#include "protocol/header.h"

#include "protocol/error.h"
#include "protocol/wire_reader.h"
#include "protocol/wire_writer.h"

namespace paprsek::proto {

void appendHeader(std::vector<uint8_t>& out, MessageType type, uint32_t length) {
  WireWriter w(out);
  w.u32(kMagic);
  w.u16(uint16_t(type));
  w.u16(0);
  w.u32(length);
}

Header parseHeader(std::span<const uint8_t, kHeaderSize> bytes) {
  uint32_t magic = 0;
  for (int i = 0; i < 4; ++i) magic |= uint32_t(bytes[size_t(i)]) << (8 * i);
  Header h;
  h.type = uint16_t(bytes[4] | bytes[5] << 8);
  h.flags = uint16_t(bytes[6] | bytes[7] << 8);
  h.length = uint32_t(bytes[8]) | uint32_t(bytes[9]) << 8 | uint32_t(bytes[10]) << 16 |
             uint32_t(bytes[11]) << 24;
  if (magic != kMagic)
    throw ProtocolError(ErrorCode::BadHeader, h.type,
                        "header: bad magic (not a Paprsek protocol stream)");
  return h;
}

const MessageTypeInfo& checkHeader(const Header& h, Direction direction) {
  const MessageTypeInfo* info = findMessageType(h.type);
  std::string name = messageTypeName(h.type);
  if (!info) throw ProtocolError(ErrorCode::UnknownType, h.type, name + ": unknown message type");
  if (info->reserved)
    throw ProtocolError(ErrorCode::UnknownType, h.type,
                        name + ": reserved, not used by protocol version 1");
  if (info->direction != direction)
    throw ProtocolError(ErrorCode::UnknownType, h.type,
                        name + (direction == Direction::ClientToServer
                                    ? ": a server-to-client message sent by the client"
                                    : ": a client-to-server message sent by the server"));
  if (h.flags != 0)
    throw ProtocolError(ErrorCode::BadHeader, h.type,
                        name + ": reserved header flags set (" + std::to_string(h.flags) + ")");
  if (h.length > info->maxPayload)
    throw ProtocolError(ErrorCode::Oversized, h.type,
                        name + ": payload length " + std::to_string(h.length) +
                            " over the cap of " + std::to_string(info->maxPayload));
  return *info;
}

}  // namespace paprsek::proto
