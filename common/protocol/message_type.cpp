#include "protocol/message_type.h"

#include <array>
#include <cstdio>
#include <stdexcept>

namespace paprsek::proto {
namespace {

constexpr uint32_t KiB = 1024, MiB = 1024 * KiB;
constexpr auto C2S = Direction::ClientToServer;
constexpr auto S2C = Direction::ServerToClient;

// Caps are the largest valid payload (exact sizes for fixed-size messages),
// except Frame/GridFrame, whose cap bounds a 4096 x 4096 picture.
constexpr std::array kTypes{
    MessageTypeInfo{MessageType::Hello, "Hello", C2S, 2 + 4 + 2 + 64, false},
    MessageTypeInfo{MessageType::AuthResponse, "AuthResponse", C2S, 32, false},
    MessageTypeInfo{MessageType::SetCamera, "SetCamera", C2S, 52, false},
    MessageTypeInfo{MessageType::SetSettings, "SetSettings", C2S, 4 + 2 + 64 * 11, false},
    MessageTypeInfo{MessageType::SelectScene, "SelectScene", C2S, 2, false},
    MessageTypeInfo{MessageType::FrameAck, "FrameAck", C2S, 4, false},
    MessageTypeInfo{MessageType::Ping, "Ping", C2S, 8, false},
    MessageTypeInfo{MessageType::Bye, "Bye", C2S, 0, false},
    MessageTypeInfo{MessageType::Welcome, "Welcome", S2C, 64 * KiB, false},
    MessageTypeInfo{MessageType::AuthChallenge, "AuthChallenge", S2C, 32, false},
    MessageTypeInfo{MessageType::Frame, "Frame", S2C, 64 * MiB, false},
    MessageTypeInfo{MessageType::GridFrame, "GridFrame", S2C, 64 * MiB, false},
    MessageTypeInfo{MessageType::SceneAsset, "SceneAsset", S2C, 2 + 2 + 2 + 4 + 4, false},
    MessageTypeInfo{MessageType::SceneAssetChunk, "SceneAssetChunk", S2C, 1 * MiB, false},
    MessageTypeInfo{MessageType::Stats, "Stats", S2C, 4 + 2 + 64 * 11, false},
    MessageTypeInfo{MessageType::Pong, "Pong", S2C, 16, false},
    MessageTypeInfo{MessageType::Error, "Error", S2C, 2 + 2 + 2 + 1024, false},
};

}  // namespace

std::span<const MessageTypeInfo> messageTypes() { return kTypes; }

const MessageTypeInfo* findMessageType(uint16_t raw) {
  for (const MessageTypeInfo& info : kTypes)
    if (uint16_t(info.type) == raw) return &info;
  return nullptr;
}

const MessageTypeInfo& messageTypeInfo(MessageType type) {
  if (const MessageTypeInfo* info = findMessageType(uint16_t(type))) return *info;
  throw std::logic_error("message type missing from the table");
}

const char* messageTypeName(MessageType type) { return messageTypeInfo(type).name; }

std::string messageTypeName(uint16_t raw) {
  if (const MessageTypeInfo* info = findMessageType(raw)) return info->name;
  char text[16];
  std::snprintf(text, sizeof text, "type 0x%04x", unsigned(raw));
  return text;
}

}  // namespace paprsek::proto
