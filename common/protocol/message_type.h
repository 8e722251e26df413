#pragma once
// Every message type, its direction and its payload cap. The header is
// checked against the cap before anything is allocated for the payload.

#include <cstdint>
#include <span>
#include <string>

namespace paprsek::proto {

enum class MessageType : uint16_t {
  // client to server
  Hello = 0x0001,
  AuthResponse = 0x0002,
  SetCamera = 0x0010,
  SetSettings = 0x0011,
  SelectScene = 0x0012,
  FrameAck = 0x0013,
  Ping = 0x0014,
  Bye = 0x0015,
  // server to client
  Welcome = 0x8001,
  AuthChallenge = 0x8002,
  Frame = 0x8010,
  GridFrame = 0x8011,        // a draft as the adaptive grid (grid mode)
  SceneAsset = 0x8012,       // a texture's descriptor (grid mode)
  SceneAssetChunk = 0x8013,  // a run of a texture's bytes (grid mode)
  Stats = 0x8020,
  Pong = 0x8030,
  Error = 0x80FF,
};

enum class Direction : uint8_t { ClientToServer, ServerToClient };

struct MessageTypeInfo {
  MessageType type;
  const char* name;
  Direction direction;
  uint32_t maxPayload;  // bytes
  bool reserved;        // defined, not sent by this protocol version
};

/// The table of every defined type.
std::span<const MessageTypeInfo> messageTypes();
/// Nothing for a value no type has.
const MessageTypeInfo* findMessageType(uint16_t raw);
const MessageTypeInfo& messageTypeInfo(MessageType type);
const char* messageTypeName(MessageType type);
/// "SetCamera", or "type 0x1234" for an unknown value.
std::string messageTypeName(uint16_t raw);

}  // namespace paprsek::proto
