#pragma once
// Protocol constants both sides agree on (docs/PROTOCOL.md).

#include <cstddef>
#include <cstdint>

namespace paprsek::proto {

inline constexpr uint16_t kProtocolVersion = 1;
/// "PAPR" as bytes on the wire (read as a little-endian u32).
inline constexpr uint32_t kMagic = 0x52504150;
inline constexpr size_t kHeaderSize = 12;

/// Frames one client may have in flight (sent or being made, not acked).
inline constexpr uint16_t kFramesInFlight = 2;

inline constexpr int kMaxFrameDimension = 4096;
inline constexpr size_t kMaxNameLength = 64;         // client, server and scene names
inline constexpr size_t kMaxErrorTextLength = 1024;  // Error text
inline constexpr size_t kMaxScenes = 256;            // Welcome scene list
inline constexpr size_t kMaxSettingsPerMessage = 64;
inline constexpr size_t kMaxStatsPerMessage = 64;
inline constexpr size_t kNonceSize = 32;
inline constexpr size_t kProofSize = 32;

/// Capability bits (Hello: what the client can show; Welcome: what the
/// server can stream).
inline constexpr uint32_t kCapJpeg = 1u << 0;
inline constexpr uint32_t kCapGrid = 1u << 1;

/// Scene assets (grid mode textures): an asset's total bytes, the bytes one
/// SceneAssetChunk carries (its payload cap less its fixed fields) and the
/// textures one scene may have.
inline constexpr uint32_t kMaxAssetBytes = 64u << 20;
inline constexpr uint32_t kAssetChunkFixedSize = 2 + 2 + 4;
inline constexpr uint32_t kMaxAssetChunkData = (1u << 20) - kAssetChunkFixedSize;
inline constexpr uint16_t kMaxSceneAssets = 1024;

}  // namespace paprsek::proto
