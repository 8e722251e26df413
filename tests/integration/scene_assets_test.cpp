// Scene assets in-process: the server's messages for a scene's textures
// (net/scene_assets.h) put back together by the probe's assembler, and
// the assembler's refusals of assets out of order or of the wrong size.

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "net/scene_assets.h"
#include "probe/asset_assembler.h"
#include "protocol/codec.h"
#include "render/scene/scene_loader.h"

namespace paprsek::test {
namespace {

using probe::AssetAssembler;
using probe::AssetError;

grid::TextureBitmap bitmap(int w, int h, uint8_t seed) {
  grid::TextureBitmap b;
  b.width = w, b.height = h;
  b.rgb.resize(size_t(w) * size_t(h) * 3);
  uint32_t x = seed + 1u;
  for (uint8_t& v : b.rgb) v = uint8_t((x = x * 1664525u + 1013904223u) >> 24);  // incompressible
  return b;
}

/// Splits a buffer of back-to-back messages and feeds them to `a`.
void feed(AssetAssembler& a, const std::vector<uint8_t>& bytes) {
  std::span<const uint8_t> rest(bytes);
  while (!rest.empty()) {
    auto h = proto::parseHeader(rest.first<proto::kHeaderSize>());
    const auto& info = proto::checkHeader(h, proto::Direction::ServerToClient);
    auto m = proto::decodeServerMessage(info.type, rest.subspan(proto::kHeaderSize, h.length));
    if (auto* asset = std::get_if<proto::SceneAsset>(&m)) a.onAsset(*asset);
    if (auto* chunk = std::get_if<proto::SceneAssetChunk>(&m)) a.onChunk(*chunk);
    rest = rest.subspan(proto::kHeaderSize + h.length);
  }
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const AssetError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneAssets, RoundTripThroughTheAssembler) {
  // The second is over 1 MiB compressed: it travels in two chunks.
  std::vector<grid::TextureBitmap> bitmaps{bitmap(4, 2, 1), bitmap(700, 600, 2)};
  auto bytes = net::sceneAssetMessages(bitmaps, 3);
  AssetAssembler a;
  feed(a, bytes);
  ASSERT_TRUE(a.textures(3));
  EXPECT_EQ(a.textures(3)->bitmaps(), bitmaps);
  EXPECT_EQ(a.deliveries(3), 1);
  EXPECT_FALSE(a.textures(0));
  feed(a, bytes);
  EXPECT_EQ(a.deliveries(3), 2);
}

TEST(SceneAssets, ReadyBuildsOnAThreadOfItsOwn) {
  // Baking the textured scene's procedural textures takes long; ready()
  // must return at once while a thread of the assets' own does it.
  auto scene = std::make_shared<const Scene>(
      loadScene(std::filesystem::path(PAPRSEK_SOURCE_DIR) / "scenes" / "textured.json"));
  net::SceneAssets assets;
  auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(assets.ready(scene, 2));
  EXPECT_FALSE(assets.ready(scene, 2));  // still building: no second build
  auto returned = std::chrono::steady_clock::now() - start;
  int polls = 0;
  while (!assets.ready(scene, 2) && polls < 12000) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ++polls;
  }
  auto built = std::chrono::steady_clock::now() - start;
  ASSERT_TRUE(assets.ready(scene, 2)) << "not built within a minute";
  EXPECT_LT(returned * 4, built) << "ready() waited for the build";
  auto bytes = assets.get(*scene, 2);
  AssetAssembler a;
  feed(a, *bytes);
  ASSERT_TRUE(a.textures(2));
  EXPECT_FALSE(a.textures(2)->bitmaps().empty());
  EXPECT_EQ(assets.get(*scene, 2), bytes);  // built once, then shared
}

TEST(SceneAssets, NoTexturesNoMessages) { EXPECT_TRUE(net::sceneAssetMessages({}, 0).empty()); }

TEST(SceneAssets, AssemblerRefusesBadSequences) {
  AssetAssembler a;
  EXPECT_EQ(errorOf([&] {
              a.onChunk({0, 0, 0, {1}});
            }),
            "SceneAssetChunk: no SceneAsset before it");
  EXPECT_EQ(errorOf([&] {
              a.onAsset({0, 1, 2, 10, 1});
            }),
            "SceneAsset: texture 1 of 2 of scene 0 out of order (expected texture 0 of 0)");
  a.onAsset({0, 0, 2, 10, 2});
  EXPECT_EQ(errorOf([&] {
              a.onChunk({0, 0, 4, {1, 2}});
            }),
            "SceneAssetChunk: texture 0 of scene 0: offset 4, expected 0");
  EXPECT_EQ(
      errorOf([&] {
        a.onChunk({1, 0, 0, {1, 2}});
      }),
      "SceneAssetChunk: texture 0 of scene 1 while texture 0 of scene 0 has 2 chunks to come");
  EXPECT_EQ(errorOf([&] {
              a.onChunk({0, 0, 0, std::vector<uint8_t>(11)});
            }),
            "SceneAssetChunk: texture 0 of scene 0: bytes past the announced 10");
  EXPECT_EQ(errorOf([&] { a.onOtherMessage(proto::MessageType::GridFrame); }),
            "GridFrame: arrived while texture 0 of scene 0 has 2 chunks to come");
  EXPECT_EQ(errorOf([&] {
              a.onChunk({0, 0, 0, std::vector<uint8_t>(10)});
            }),
            "SceneAssetChunk: texture 0 of scene 0: 1 of 2 chunks hold 10 of 10 bytes");
}

TEST(SceneAssets, AssemblerRefusesBytesThatAreNoTexture) {
  AssetAssembler a;
  a.onAsset({0, 0, 1, 4, 1});
  std::string e = errorOf([&] { a.onChunk({0, 0, 0, {1, 2, 3, 4}}); });
  EXPECT_EQ(e.rfind("SceneAssetChunk: texture 0 of scene 0: ", 0), 0u) << e;
  EXPECT_FALSE(a.textures(0));
}

}  // namespace
}  // namespace paprsek::test
