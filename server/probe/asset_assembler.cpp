#include "probe/asset_assembler.h"

#include <string>

#include "protocol/error.h"

namespace paprsek::probe {
namespace {

std::string assetName(uint16_t scene, uint16_t id) {
  return "texture " + std::to_string(id) + " of scene " + std::to_string(scene);
}

/// The sequence checker's refusals as the probe's own error.
template <class F>
auto asAssetError(F&& f) {
  try {
    return f();
  } catch (const proto::ProtocolError& e) {
    throw AssetError(e.what());
  }
}

}  // namespace

void AssetAssembler::onAsset(const proto::SceneAsset& asset) {
  asAssetError([&] { sequence_.interruptedBy(proto::MessageType::SceneAsset); });
  SceneTextures& scene = scenes_[asset.sceneIndex];
  if (asset.textureId == 0) {  // a new delivery of the scene's textures
    scene.count = asset.textureCount;
    scene.bitmaps.clear();
  } else if (asset.textureCount != scene.count || asset.textureId != scene.bitmaps.size()) {
    throw AssetError("SceneAsset: texture " + std::to_string(asset.textureId) + " of " +
                     std::to_string(asset.textureCount) + " of scene " +
                     std::to_string(asset.sceneIndex) + " out of order (expected texture " +
                     std::to_string(scene.bitmaps.size()) + " of " + std::to_string(scene.count) +
                     ")");
  }
  sequence_.begin(asset);
}

void AssetAssembler::onChunk(const proto::SceneAssetChunk& chunk) {
  auto done = asAssetError([&] { return sequence_.add(chunk); });
  bytes_ += chunk.bytes.size();
  if (done) finish(*done);
}

void AssetAssembler::finish(const proto::AssembledAsset& asset) {
  SceneTextures& scene = scenes_[asset.sceneIndex];
  try {
    scene.bitmaps.push_back(grid::decodeTextureBitmap(asset.bytes));
  } catch (const std::exception& e) {  // GridCodecError, or a bitmap it refuses
    throw AssetError("SceneAssetChunk: " + assetName(asset.sceneIndex, asset.textureId) + ": " +
                     e.what());
  }
  if (scene.bitmaps.size() == scene.count) {
    scene.complete = std::make_shared<const grid::BitmapTextures>(std::move(scene.bitmaps));
    scene.bitmaps.clear();
    ++scene.deliveries;
  }
}

void AssetAssembler::onOtherMessage(proto::MessageType type) const {
  asAssetError([&] { sequence_.interruptedBy(type); });
}

std::shared_ptr<const grid::BitmapTextures> AssetAssembler::textures(uint16_t scene) const {
  auto it = scenes_.find(scene);
  return it == scenes_.end() ? nullptr : it->second.complete;
}

int AssetAssembler::deliveries(uint16_t scene) const {
  auto it = scenes_.find(scene);
  return it == scenes_.end() ? 0 : it->second.deliveries;
}

}  // namespace paprsek::probe
