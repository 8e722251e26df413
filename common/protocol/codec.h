#pragma once
// Messages to bytes (header included) and payloads back to messages.
// Decoding is bounds-checked and validates every field; failures throw
// ProtocolError naming the message type and what was wrong.

#include <cstdint>
#include <span>
#include <vector>

#include "protocol/header.h"
#include "protocol/messages.h"

namespace paprsek::proto {

std::vector<uint8_t> encode(const Hello& m);
std::vector<uint8_t> encode(const AuthResponse& m);
std::vector<uint8_t> encode(const SetCamera& m);
std::vector<uint8_t> encode(const SetSettings& m);
std::vector<uint8_t> encode(const SelectScene& m);
std::vector<uint8_t> encode(const FrameAck& m);
std::vector<uint8_t> encode(const Ping& m);
std::vector<uint8_t> encode(const Bye& m);
std::vector<uint8_t> encode(const ClientMessage& m);

std::vector<uint8_t> encode(const Welcome& m);
std::vector<uint8_t> encode(const AuthChallenge& m);
std::vector<uint8_t> encode(const Frame& m);
/// A Frame without copying the JPEG into a Frame value first.
std::vector<uint8_t> encodeFrame(const FrameInfo& info, std::span<const uint8_t> jpeg);
std::vector<uint8_t> encode(const GridFrame& m);
/// A GridFrame without copying the grid bytes into a GridFrame value first.
std::vector<uint8_t> encodeGridFrame(const FrameInfo& info, std::span<const uint8_t> grid);
std::vector<uint8_t> encode(const SceneAsset& m);
std::vector<uint8_t> encode(const SceneAssetChunk& m);
/// A SceneAssetChunk of `bytes` without copying them first.
std::vector<uint8_t> encodeSceneAssetChunk(uint16_t sceneIndex, uint16_t textureId, uint32_t offset,
                                           std::span<const uint8_t> bytes);
std::vector<uint8_t> encode(const Stats& m);
std::vector<uint8_t> encode(const Pong& m);
std::vector<uint8_t> encode(const Error& m);
std::vector<uint8_t> encode(const ServerMessage& m);

/// Decodes a payload whose header passed checkHeader(..., ClientToServer).
ClientMessage decodeClientMessage(MessageType type, std::span<const uint8_t> payload);
/// Decodes a payload whose header passed checkHeader(..., ServerToClient).
ServerMessage decodeServerMessage(MessageType type, std::span<const uint8_t> payload);

MessageType typeOf(const ClientMessage& m);
MessageType typeOf(const ServerMessage& m);

}  // namespace paprsek::proto
