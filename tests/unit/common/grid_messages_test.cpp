// GridFrame, SceneAsset and SceneAssetChunk: round trip, every truncation,
// trailing bytes, oversized input and field validation.

#include <gtest/gtest.h>

#include "protocol/codec.h"

namespace paprsek::proto {
namespace {

FrameInfo frameInfo() {
  return {7, 42, 3, 123456789, FrameKind::Draft, 2, 640, 480, 1.5, 20.5f, 2.25f};
}

GridFrame gridFrame() { return {frameInfo(), {0x28, 0xB5, 0x2F, 0xFD, 1, 2, 3}}; }
SceneAsset sceneAsset() { return {2, 1, 3, 2'500'000, 3}; }
SceneAssetChunk assetChunk() { return {2, 1, 1'048'568, {9, 8, 7, 6}}; }

std::span<const uint8_t> payloadOf(const std::vector<uint8_t>& m) {
  return std::span<const uint8_t>(m).subspan(kHeaderSize);
}

// The code of the ProtocolError decoding throws, 0 when it decodes.
ErrorCode decodeError(MessageType type, std::span<const uint8_t> payload,
                      std::string* text = nullptr) {
  try {
    decodeServerMessage(type, payload);
  } catch (const ProtocolError& e) {
    EXPECT_EQ(e.messageType(), uint16_t(type));
    EXPECT_EQ(std::string(e.what()).rfind(messageTypeName(type), 0), 0u) << e.what();
    if (text) *text = e.what();
    return e.code();
  }
  return ErrorCode(0);
}

ErrorCode decodeError(const ServerMessage& m, std::string* text = nullptr) {
  auto bytes = encode(m);
  return decodeError(typeOf(m), payloadOf(bytes), text);
}

TEST(GridMessages, RoundTrip) {
  for (const ServerMessage& m :
       {ServerMessage(gridFrame()), ServerMessage(sceneAsset()), ServerMessage(assetChunk())}) {
    auto bytes = encode(m);
    Header h = parseHeader(std::span<const uint8_t, kHeaderSize>(bytes.data(), kHeaderSize));
    const auto& info = checkHeader(h, Direction::ServerToClient);
    EXPECT_EQ(info.type, typeOf(m));
    EXPECT_EQ(h.length, bytes.size() - kHeaderSize);
    EXPECT_EQ(decodeServerMessage(info.type, payloadOf(bytes)), m) << info.name;
  }
}

TEST(GridMessages, EncodersWithoutCopiesMatchTheValueEncoders) {
  GridFrame g = gridFrame();
  EXPECT_EQ(encodeGridFrame(g.info, g.grid), encode(g));
  SceneAssetChunk c = assetChunk();
  EXPECT_EQ(encodeSceneAssetChunk(c.sceneIndex, c.textureId, c.offset, c.bytes), encode(c));
}

TEST(GridMessages, GridFrameLayoutIsFrameInfoThenGrid) {
  GridFrame g = gridFrame();
  auto grid = encodeGridFrame(g.info, g.grid);
  auto jpeg = encodeFrame(g.info, g.grid);
  ASSERT_EQ(grid.size(), kHeaderSize + kFrameInfoSize + g.grid.size());
  // Same payload as a Frame carrying the same bytes; only the type differs.
  EXPECT_TRUE(std::equal(grid.begin() + kHeaderSize, grid.end(), jpeg.begin() + kHeaderSize));
}

TEST(GridMessages, SceneAssetHasItsFixedSize) {
  EXPECT_EQ(encode(sceneAsset()).size() - kHeaderSize,
            messageTypeInfo(MessageType::SceneAsset).maxPayload);
  EXPECT_EQ(kAssetChunkFixedSize + kMaxAssetChunkData,
            messageTypeInfo(MessageType::SceneAssetChunk).maxPayload);
}

TEST(GridMessages, EveryTruncationIsRefused) {
  struct Case {
    ServerMessage message;
    size_t fixed;  // bytes before the variable-length rest
  };
  for (const Case& c : {Case{gridFrame(), kFrameInfoSize}, Case{sceneAsset(), 14},
                        Case{assetChunk(), kAssetChunkFixedSize}}) {
    auto bytes = encode(c.message);
    auto payload = payloadOf(bytes);
    for (size_t n = 0; n <= c.fixed && n < payload.size(); ++n)
      EXPECT_EQ(decodeError(typeOf(c.message), payload.first(n)), ErrorCode::Malformed)
          << messageTypeName(typeOf(c.message)) << " cut to " << n << " bytes";
  }
}

TEST(GridMessages, TrailingBytesAfterASceneAssetAreRefused) {
  auto bytes = encode(sceneAsset());
  bytes.push_back(0);
  EXPECT_EQ(decodeError(MessageType::SceneAsset, payloadOf(bytes)), ErrorCode::Malformed);
}

TEST(GridMessages, OversizedInputIsRefusedByTheHeader) {
  for (auto type :
       {MessageType::GridFrame, MessageType::SceneAsset, MessageType::SceneAssetChunk}) {
    std::vector<uint8_t> header;
    appendHeader(header, type, messageTypeInfo(type).maxPayload + 1);
    try {
      checkHeader(parseHeader(std::span<const uint8_t, kHeaderSize>(header.data(), kHeaderSize)),
                  Direction::ServerToClient);
      ADD_FAILURE() << messageTypeName(type) << " over its cap accepted";
    } catch (const ProtocolError& e) {
      EXPECT_EQ(e.code(), ErrorCode::Oversized) << e.what();
    }
  }
}

TEST(GridMessages, EncodingOverTheCapThrows) {
  std::vector<uint8_t> big(messageTypeInfo(MessageType::GridFrame).maxPayload);
  EXPECT_THROW(encodeGridFrame(frameInfo(), big), std::length_error);
  std::vector<uint8_t> chunk(kMaxAssetChunkData + 1);
  EXPECT_THROW(encodeSceneAssetChunk(0, 0, 0, chunk), std::length_error);
  chunk.pop_back();
  EXPECT_NO_THROW(encodeSceneAssetChunk(0, 0, 0, chunk));
}

TEST(GridMessages, GridFrameFieldsAreValidated) {
  GridFrame g = gridFrame();
  EXPECT_EQ(decodeError(g), ErrorCode(0));
  g.info.width = 0;
  EXPECT_EQ(decodeError(g), ErrorCode::InvalidValue);
  g = gridFrame();
  g.info.kind = FrameKind(3);
  EXPECT_EQ(decodeError(g), ErrorCode::InvalidValue);
  g = gridFrame();
  g.grid.clear();
  std::string text;
  EXPECT_EQ(decodeError(g, &text), ErrorCode::Malformed);
  EXPECT_EQ(text, "GridFrame: no grid data");
}

TEST(GridMessages, SceneAssetFieldsAreValidated) {
  auto with = [](auto change) {
    SceneAsset a = sceneAsset();
    change(a);
    std::string text;
    decodeError(a, &text);
    return text;
  };
  EXPECT_EQ(with([](SceneAsset&) {}), "");
  EXPECT_EQ(with([](SceneAsset& a) { a.textureCount = 0; }),
            "SceneAsset: texture count: expected 1..1024, got 0");
  EXPECT_EQ(with([](SceneAsset& a) { a.textureCount = kMaxSceneAssets + 1; }),
            "SceneAsset: texture count: expected 1..1024, got 1025");
  EXPECT_EQ(with([](SceneAsset& a) { a.textureId = 3; }),
            "SceneAsset: texture id 3 not below the texture count 3");
  EXPECT_EQ(with([](SceneAsset& a) { a.byteSize = 0; }),
            "SceneAsset: byte size: expected 1..67108864, got 0");
  EXPECT_EQ(with([](SceneAsset& a) { a.byteSize = kMaxAssetBytes + 1; }),
            "SceneAsset: byte size: expected 1..67108864, got 67108865");
  EXPECT_EQ(with([](SceneAsset& a) { a.chunkCount = 2; }),
            "SceneAsset: chunk count: expected 3..2500000 for 2500000 bytes, got 2");
  EXPECT_EQ(with([](SceneAsset& a) { a.byteSize = 2, a.chunkCount = 3; }),
            "SceneAsset: chunk count: expected 1..2 for 2 bytes, got 3");
}

TEST(GridMessages, SceneAssetChunkFieldsAreValidated) {
  SceneAssetChunk c = assetChunk();
  c.bytes.clear();
  std::string text;
  EXPECT_EQ(decodeError(c, &text), ErrorCode::Malformed);
  EXPECT_EQ(text, "SceneAssetChunk: no asset bytes");
  c = assetChunk();
  c.textureId = kMaxSceneAssets;
  EXPECT_EQ(decodeError(c, &text), ErrorCode::InvalidValue);
  EXPECT_EQ(text, "SceneAssetChunk: texture id 1024 over the limit of 1024");
  c = assetChunk();
  c.offset = kMaxAssetBytes - 2;
  EXPECT_EQ(decodeError(c, &text), ErrorCode::InvalidValue);
  EXPECT_EQ(text, "SceneAssetChunk: bytes 67108862..67108866 past the asset limit of 67108864");
  c.offset = kMaxAssetBytes - 4;
  EXPECT_EQ(decodeError(c), ErrorCode(0));
}

TEST(GridMessages, WelcomeCarriesTheGridCapability) {
  Welcome w{kProtocolVersion, kCapJpeg | kCapGrid, 2, 0, "srv", {{"s", {}, false}}};
  w.scenes[0].camera = {{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 60};
  auto bytes = encode(w);
  auto back = std::get<Welcome>(decodeServerMessage(MessageType::Welcome, payloadOf(bytes)));
  EXPECT_EQ(back.capabilities & kCapGrid, kCapGrid);
}

}  // namespace
}  // namespace paprsek::proto
