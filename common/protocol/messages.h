#pragma once
// Every message of protocol version 1 as a value type (layouts in
// docs/PROTOCOL.md). codec.h turns them into bytes and back.

#include <array>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "protocol/camera.h"
#include "protocol/error.h"
#include "protocol/limits.h"
#include "protocol/settings.h"
#include "protocol/value.h"

namespace paprsek::proto {

// ---- client to server

struct Hello {
  uint16_t version = kProtocolVersion;
  uint32_t capabilities = kCapJpeg;
  std::string clientName;
  bool operator==(const Hello&) const = default;
};

struct AuthResponse {
  std::array<uint8_t, kProofSize> proof{};
  bool operator==(const AuthResponse&) const = default;
};

struct SetCamera {
  uint32_t sequence = 0;      // increases with every camera the client sends
  uint64_t clientTimeUs = 0;  // the client's clock, echoed in frames
  WireCamera camera;
  bool operator==(const SetCamera&) const = default;
};

struct SetSettings {
  uint32_t sequence = 0;              // echoed in frames rendered with these settings
  std::vector<SettingEntry> entries;  // each key at most once
  bool operator==(const SetSettings&) const = default;
};

struct SelectScene {
  uint16_t sceneIndex = 0;  // into Welcome's scene list
  bool operator==(const SelectScene&) const = default;
};

struct FrameAck {
  uint32_t frameNumber = 0;
  bool operator==(const FrameAck&) const = default;
};

struct Ping {
  uint64_t token = 0;
  bool operator==(const Ping&) const = default;
};

struct Bye {
  bool operator==(const Bye&) const = default;
};

using ClientMessage =
    std::variant<Hello, AuthResponse, SetCamera, SetSettings, SelectScene, FrameAck, Ping, Bye>;

// ---- server to client

struct SceneInfo {
  std::string name;
  WireCamera camera;  // the scene's own camera
  bool animated = false;
  bool operator==(const SceneInfo&) const = default;
};

struct Welcome {
  uint16_t version = kProtocolVersion;
  uint32_t capabilities = kCapJpeg;
  uint16_t framesInFlight = kFramesInFlight;
  uint16_t currentScene = 0;
  std::string serverName;
  std::vector<SceneInfo> scenes;
  bool operator==(const Welcome&) const = default;
};

struct AuthChallenge {
  std::array<uint8_t, kNonceSize> nonce{};
  bool operator==(const AuthChallenge&) const = default;
};

enum class FrameKind : uint8_t { Draft = 0, Refined = 1, AntiAliased = 2 };

struct FrameInfo {
  uint32_t number = 0;  // increases; gaps are frames begun and dropped
  uint32_t cameraSequence = 0;
  uint32_t settingsSequence = 0;
  uint64_t clientTimeUs = 0;  // of the camera rendered for
  FrameKind kind = FrameKind::Draft;
  uint16_t sceneIndex = 0;
  uint16_t width = 0;
  uint16_t height = 0;
  double animationTime = 0;
  float renderMs = 0;
  float encodeMs = 0;
  bool operator==(const FrameInfo&) const = default;
};
inline constexpr size_t kFrameInfoSize = 4 * 3 + 8 + 1 + 2 * 3 + 8 + 4 * 2;

struct Frame {
  FrameInfo info;
  std::vector<uint8_t> jpeg;  // baseline JPEG, info.width x info.height
  bool operator==(const Frame&) const = default;
};

/// A frame as the adaptive grid (grid mode drafts): the same frame
/// information as Frame, then the grid in its wire form (docs/GRID.md).
struct GridFrame {
  FrameInfo info;
  std::vector<uint8_t> grid;  // grid::encodeGrid bytes
  bool operator==(const GridFrame&) const = default;
};

/// Describes one texture of a scene, sent before its chunks in grid mode.
/// Its bytes are the texture's grid::encodeTextureBitmap form, split into
/// chunkCount SceneAssetChunks in order.
struct SceneAsset {
  uint16_t sceneIndex = 0;    // the scene the texture belongs to
  uint16_t textureId = 0;     // the id the scene's grids use, < textureCount
  uint16_t textureCount = 1;  // textures of the scene, all sent in id order
  uint32_t byteSize = 0;      // total bytes, 1..kMaxAssetBytes
  uint32_t chunkCount = 0;    // chunks that carry them
  bool operator==(const SceneAsset&) const = default;
};

/// A run of an asset's bytes; the chunks of one asset follow its
/// SceneAsset, back to back, offsets increasing from 0.
struct SceneAssetChunk {
  uint16_t sceneIndex = 0;
  uint16_t textureId = 0;
  uint32_t offset = 0;         // of the first byte within the asset
  std::vector<uint8_t> bytes;  // 1..kMaxAssetChunkData
  bool operator==(const SceneAssetChunk&) const = default;
};

struct StatEntry {
  uint16_t key = 0;  // StatKey; unknown keys are kept, not rejected
  Value value;
  bool operator==(const StatEntry&) const = default;
};

struct Stats {
  uint32_t frameNumber = 0;
  std::vector<StatEntry> entries;
  bool operator==(const Stats&) const = default;
};

struct Pong {
  uint64_t token = 0;  // the Ping's
  uint64_t serverTimeUs = 0;
  bool operator==(const Pong&) const = default;
};

struct Error {
  ErrorCode code = ErrorCode::Internal;
  uint16_t messageType = 0;  // the type that was wrong, 0 if none
  std::string text;
  bool operator==(const Error&) const = default;
};

using ServerMessage = std::variant<Welcome, AuthChallenge, Frame, Stats, Pong, Error, GridFrame,
                                   SceneAsset, SceneAssetChunk>;

}  // namespace paprsek::proto
