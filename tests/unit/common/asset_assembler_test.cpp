// Grid mode's scene assets: the chunk sequence of docs/PROTOCOL.md is
// checked, and each finished asset is handed back whole.

#include "protocol/asset_assembler.h"

#include <gtest/gtest.h>

#include <functional>

#include "protocol/error.h"

namespace paprsek::proto {
namespace {

SceneAsset asset(uint32_t size, uint32_t chunks, uint16_t id = 1) {
  return {3, id, 4, size, chunks};
}

SceneAssetChunk chunk(uint32_t offset, std::vector<uint8_t> bytes, uint16_t id = 1) {
  return {3, id, offset, std::move(bytes)};
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ProtocolError& e) {
    EXPECT_EQ(e.code(), ErrorCode::UnexpectedMessage);
    return e.what();
  }
  return "";
}

TEST(AssetAssembler, JoinsTheChunksOfAnAsset) {
  AssetAssembler a;
  a.begin(asset(5, 2));
  EXPECT_TRUE(a.assembling());
  EXPECT_FALSE(a.add(chunk(0, {1, 2, 3})));
  std::optional<AssembledAsset> done = a.add(chunk(3, {4, 5}));
  ASSERT_TRUE(done);
  EXPECT_EQ(done->sceneIndex, 3);
  EXPECT_EQ(done->textureId, 1);
  EXPECT_EQ(done->textureCount, 4);
  EXPECT_EQ(done->bytes, (std::vector<uint8_t>{1, 2, 3, 4, 5}));
  EXPECT_FALSE(a.assembling());
  // The next asset starts afresh.
  a.begin(asset(1, 1, 2));
  EXPECT_EQ(a.add(chunk(0, {9}, 2))->bytes, std::vector<uint8_t>{9});
}

TEST(AssetAssembler, RefusesChunksOutOfSequenceNamingThem) {
  AssetAssembler a;
  EXPECT_EQ(errorOf([&] { a.add(chunk(0, {1})); }), "SceneAssetChunk: no SceneAsset before it");
  a.begin(asset(4, 2));
  EXPECT_EQ(
      errorOf([&] { a.add(chunk(0, {1}, 2)); }),
      "SceneAssetChunk: texture 2 of scene 3 while texture 1 of scene 3 has 2 chunks to come");
  EXPECT_EQ(errorOf([&] { a.add(chunk(1, {1})); }),
            "SceneAssetChunk: texture 1 of scene 3: offset 1, expected 0");
  EXPECT_EQ(errorOf([&] {
              a.add(chunk(0, {1, 2, 3, 4, 5}));
            }),
            "SceneAssetChunk: texture 1 of scene 3: bytes past the announced 4");
  // All the bytes in fewer chunks than announced.
  EXPECT_EQ(errorOf([&] {
              a.add(chunk(0, {1, 2, 3, 4}));
            }),
            "SceneAssetChunk: texture 1 of scene 3: 1 of 2 chunks hold 4 of 4 bytes");
}

TEST(AssetAssembler, TheLastChunkMustEndTheAsset) {
  AssetAssembler a;
  a.begin(asset(4, 2));
  a.add(chunk(0, {1}));
  EXPECT_EQ(errorOf([&] { a.add(chunk(1, {2})); }),
            "SceneAssetChunk: texture 1 of scene 3: 2 of 2 chunks hold 2 of 4 bytes");
}

TEST(AssetAssembler, AnotherMessageInsideAnAssetIsAnError) {
  AssetAssembler a;
  a.interruptedBy(MessageType::GridFrame);  // nothing arriving: fine
  a.begin(asset(4, 2));
  a.add(chunk(0, {1, 2}));
  EXPECT_EQ(errorOf([&] { a.interruptedBy(MessageType::GridFrame); }),
            "GridFrame: arrived while texture 1 of scene 3 has 1 chunks to come");
  EXPECT_EQ(errorOf([&] { a.begin(asset(1, 1, 2)); }),
            "SceneAsset: texture 1 of scene 3 has 1 chunks to come");
}

}  // namespace
}  // namespace paprsek::proto
