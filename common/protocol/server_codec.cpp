// Server-to-client messages: encoding and validating decoding.

#include <algorithm>
#include <iterator>

#include "protocol/codec.h"
#include "protocol/message_builder.h"
#include "protocol/stats.h"
#include "protocol/wire_reader.h"

namespace paprsek::proto {
namespace {

void writeFrameInfo(WireWriter& w, const FrameInfo& f) {
  w.u32(f.number);
  w.u32(f.cameraSequence);
  w.u32(f.settingsSequence);
  w.u64(f.clientTimeUs);
  w.u8(uint8_t(f.kind));
  w.u16(f.sceneIndex);
  w.u16(f.width);
  w.u16(f.height);
  w.f64(f.animationTime);
  w.f32(f.renderMs);
  w.f32(f.encodeMs);
}

uint16_t readDimension(WireReader& r, const char* field) {
  uint16_t v = r.u16();
  if (v == 0 || v > kMaxFrameDimension)
    r.fail(ErrorCode::InvalidValue, std::string(field) + ": expected 1.." +
                                        std::to_string(kMaxFrameDimension) + ", got " +
                                        std::to_string(v));
  return v;
}

FrameInfo readFrameInfo(WireReader& r) {
  FrameInfo f;
  f.number = r.u32();
  f.cameraSequence = r.u32();
  f.settingsSequence = r.u32();
  f.clientTimeUs = r.u64();
  uint8_t kind = r.u8();
  if (kind > uint8_t(FrameKind::AntiAliased))
    r.fail(ErrorCode::InvalidValue, "kind: expected 0..2, got " + std::to_string(kind));
  f.kind = FrameKind(kind);
  f.sceneIndex = r.u16();
  f.width = readDimension(r, "width");
  f.height = readDimension(r, "height");
  f.animationTime = r.f64();
  f.renderMs = r.f32();
  f.encodeMs = r.f32();
  return f;
}

Welcome readWelcome(WireReader& r) {
  Welcome m;
  m.version = r.u16();
  m.capabilities = r.u32();
  m.framesInFlight = r.u16();
  if (m.framesInFlight == 0) r.fail(ErrorCode::InvalidValue, "frames in flight: 0");
  m.currentScene = r.u16();
  m.serverName = r.string("server name", kMaxNameLength);
  uint16_t count = r.u16();
  if (count > kMaxScenes)
    r.fail(ErrorCode::Malformed,
           std::to_string(count) + " scenes over the limit of " + std::to_string(kMaxScenes));
  if (m.currentScene >= count)
    r.fail(ErrorCode::InvalidValue, "current scene " + std::to_string(m.currentScene) +
                                        " not among " + std::to_string(count) + " scenes");
  m.scenes.reserve(count);
  for (uint16_t i = 0; i < count; ++i) {
    SceneInfo s;
    s.name = r.string("scene name", kMaxNameLength);
    s.camera = readCamera(r);
    s.animated = r.boolean("animated");
    m.scenes.push_back(std::move(s));
  }
  r.expectEnd();
  return m;
}

Frame readFrame(WireReader& r) {
  Frame m;
  m.info = readFrameInfo(r);
  if (r.remaining() == 0) r.fail(ErrorCode::Malformed, "no JPEG data");
  auto jpeg = r.rest();
  m.jpeg.assign(jpeg.begin(), jpeg.end());
  return m;
}

GridFrame readGridFrame(WireReader& r) {
  GridFrame m;
  m.info = readFrameInfo(r);
  if (r.remaining() == 0) r.fail(ErrorCode::Malformed, "no grid data");
  auto grid = r.rest();
  m.grid.assign(grid.begin(), grid.end());
  return m;
}

uint32_t fewestChunks(uint32_t byteSize) {
  return (byteSize + kMaxAssetChunkData - 1) / kMaxAssetChunkData;
}

SceneAsset readSceneAsset(WireReader& r) {
  SceneAsset m;
  m.sceneIndex = r.u16();
  m.textureId = r.u16();
  m.textureCount = r.u16();
  m.byteSize = r.u32();
  m.chunkCount = r.u32();
  r.expectEnd();
  if (m.textureCount == 0 || m.textureCount > kMaxSceneAssets)
    r.fail(ErrorCode::InvalidValue, "texture count: expected 1.." +
                                        std::to_string(kMaxSceneAssets) + ", got " +
                                        std::to_string(m.textureCount));
  if (m.textureId >= m.textureCount)
    r.fail(ErrorCode::InvalidValue, "texture id " + std::to_string(m.textureId) +
                                        " not below the texture count " +
                                        std::to_string(m.textureCount));
  if (m.byteSize == 0 || m.byteSize > kMaxAssetBytes)
    r.fail(ErrorCode::InvalidValue, "byte size: expected 1.." + std::to_string(kMaxAssetBytes) +
                                        ", got " + std::to_string(m.byteSize));
  if (m.chunkCount < fewestChunks(m.byteSize) || m.chunkCount > m.byteSize)
    r.fail(ErrorCode::InvalidValue,
           "chunk count: expected " + std::to_string(fewestChunks(m.byteSize)) + ".." +
               std::to_string(m.byteSize) + " for " + std::to_string(m.byteSize) + " bytes, got " +
               std::to_string(m.chunkCount));
  return m;
}

SceneAssetChunk readSceneAssetChunk(WireReader& r) {
  SceneAssetChunk m;
  m.sceneIndex = r.u16();
  m.textureId = r.u16();
  if (m.textureId >= kMaxSceneAssets)
    r.fail(ErrorCode::InvalidValue, "texture id " + std::to_string(m.textureId) +
                                        " over the limit of " + std::to_string(kMaxSceneAssets));
  m.offset = r.u32();
  if (r.remaining() == 0) r.fail(ErrorCode::Malformed, "no asset bytes");
  if (uint64_t(m.offset) + r.remaining() > kMaxAssetBytes)
    r.fail(ErrorCode::InvalidValue, "bytes " + std::to_string(m.offset) + ".." +
                                        std::to_string(uint64_t(m.offset) + r.remaining()) +
                                        " past the asset limit of " +
                                        std::to_string(kMaxAssetBytes));
  auto bytes = r.rest();
  m.bytes.assign(bytes.begin(), bytes.end());
  return m;
}

Stats readStats(WireReader& r) {
  Stats m;
  m.frameNumber = r.u32();
  uint16_t count = r.u16();
  if (count > kMaxStatsPerMessage)
    r.fail(ErrorCode::Malformed, std::to_string(count) + " entries over the limit of " +
                                     std::to_string(kMaxStatsPerMessage));
  m.entries.reserve(count);
  for (uint16_t i = 0; i < count; ++i) {
    StatEntry e;
    e.key = r.u16();
    e.value = readValue(r, statName(e.key));
    m.entries.push_back(e);
  }
  r.expectEnd();
  return m;
}

Error readError(WireReader& r) {
  Error m;
  m.code = ErrorCode(r.u16());
  m.messageType = r.u16();
  m.text = r.string("text", kMaxErrorTextLength);
  r.expectEnd();
  return m;
}

template <size_t N>
std::array<uint8_t, N> readArray(WireReader& r) {
  std::array<uint8_t, N> a;
  auto b = r.bytes(N);
  std::copy(b.begin(), b.end(), a.begin());
  r.expectEnd();
  return a;
}

}  // namespace

std::vector<uint8_t> encode(const Welcome& m) {
  return buildMessage(
      MessageType::Welcome,
      [&](WireWriter& w) {
        w.u16(m.version);
        w.u32(m.capabilities);
        w.u16(m.framesInFlight);
        w.u16(m.currentScene);
        w.string(m.serverName.substr(0, kMaxNameLength));
        w.u16(uint16_t(std::min(m.scenes.size(), kMaxScenes)));
        for (size_t i = 0; i < std::min(m.scenes.size(), kMaxScenes); ++i) {
          w.string(m.scenes[i].name.substr(0, kMaxNameLength));
          writeCamera(w, m.scenes[i].camera);
          w.u8(m.scenes[i].animated ? 1 : 0);
        }
      },
      256);
}

std::vector<uint8_t> encode(const AuthChallenge& m) {
  return buildMessage(MessageType::AuthChallenge, [&](WireWriter& w) { w.bytes(m.nonce); });
}

std::vector<uint8_t> encodeFrame(const FrameInfo& info, std::span<const uint8_t> jpeg) {
  return buildMessage(
      MessageType::Frame,
      [&](WireWriter& w) {
        writeFrameInfo(w, info);
        w.bytes(jpeg);
      },
      kFrameInfoSize + jpeg.size());
}

std::vector<uint8_t> encode(const Frame& m) { return encodeFrame(m.info, m.jpeg); }

std::vector<uint8_t> encodeGridFrame(const FrameInfo& info, std::span<const uint8_t> grid) {
  return buildMessage(
      MessageType::GridFrame,
      [&](WireWriter& w) {
        writeFrameInfo(w, info);
        w.bytes(grid);
      },
      kFrameInfoSize + grid.size());
}

std::vector<uint8_t> encode(const GridFrame& m) { return encodeGridFrame(m.info, m.grid); }

std::vector<uint8_t> encode(const SceneAsset& m) {
  return buildMessage(MessageType::SceneAsset, [&](WireWriter& w) {
    w.u16(m.sceneIndex);
    w.u16(m.textureId);
    w.u16(m.textureCount);
    w.u32(m.byteSize);
    w.u32(m.chunkCount);
  });
}

std::vector<uint8_t> encodeSceneAssetChunk(uint16_t sceneIndex, uint16_t textureId, uint32_t offset,
                                           std::span<const uint8_t> bytes) {
  return buildMessage(
      MessageType::SceneAssetChunk,
      [&](WireWriter& w) {
        w.u16(sceneIndex);
        w.u16(textureId);
        w.u32(offset);
        w.bytes(bytes);
      },
      kAssetChunkFixedSize + bytes.size());
}

std::vector<uint8_t> encode(const SceneAssetChunk& m) {
  return encodeSceneAssetChunk(m.sceneIndex, m.textureId, m.offset, m.bytes);
}

std::vector<uint8_t> encode(const Stats& m) {
  return buildMessage(MessageType::Stats, [&](WireWriter& w) {
    w.u32(m.frameNumber);
    w.u16(uint16_t(m.entries.size()));
    for (const StatEntry& e : m.entries) {
      w.u16(e.key);
      writeValue(w, e.value);
    }
  });
}

std::vector<uint8_t> encode(const Pong& m) {
  return buildMessage(MessageType::Pong, [&](WireWriter& w) {
    w.u64(m.token);
    w.u64(m.serverTimeUs);
  });
}

std::vector<uint8_t> encode(const Error& m) {
  return buildMessage(MessageType::Error, [&](WireWriter& w) {
    w.u16(uint16_t(m.code));
    w.u16(m.messageType);
    w.string(std::string_view(m.text).substr(0, kMaxErrorTextLength));
  });
}

std::vector<uint8_t> encode(const ServerMessage& m) {
  return std::visit([](const auto& v) { return encode(v); }, m);
}

MessageType typeOf(const ServerMessage& m) {
  static constexpr MessageType kTypes[] = {
      MessageType::Welcome,   MessageType::AuthChallenge, MessageType::Frame,
      MessageType::Stats,     MessageType::Pong,          MessageType::Error,
      MessageType::GridFrame, MessageType::SceneAsset,    MessageType::SceneAssetChunk};
  static_assert(std::size(kTypes) == std::variant_size_v<ServerMessage>);
  return kTypes[m.index()];
}

ServerMessage decodeServerMessage(MessageType type, std::span<const uint8_t> payload) {
  WireReader r(type, payload);
  switch (type) {
    case MessageType::Welcome:
      return readWelcome(r);
    case MessageType::AuthChallenge:
      return AuthChallenge{readArray<kNonceSize>(r)};
    case MessageType::Frame:
      return readFrame(r);
    case MessageType::Stats:
      return readStats(r);
    case MessageType::Pong: {
      Pong m{r.u64(), r.u64()};
      r.expectEnd();
      return m;
    }
    case MessageType::Error:
      return readError(r);
    case MessageType::GridFrame:
      return readGridFrame(r);
    case MessageType::SceneAsset:
      return readSceneAsset(r);
    case MessageType::SceneAssetChunk:
      return readSceneAssetChunk(r);
    default:
      break;
  }
  r.fail(ErrorCode::UnknownType, "not a server-to-client message");
}

}  // namespace paprsek::proto
