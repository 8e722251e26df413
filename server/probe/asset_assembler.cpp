#include "probe/asset_assembler.h"

#include <string>

#include "grid/grid_codec.h"

namespace paprsek::probe {
namespace {

std::string assetName(uint16_t scene, uint16_t id) {
  return "scene " + std::to_string(scene) + " texture " + std::to_string(id);
}

}  // namespace

void AssetAssembler::onAsset(const proto::SceneAsset& asset) {
  onOtherMessage("SceneAsset");
  SceneTextures& scene = scenes_[asset.sceneIndex];
  if (asset.textureId == 0) {  // a new delivery of the scene's textures
    scene.count = asset.textureCount;
    scene.bitmaps.clear();
  } else if (asset.textureCount != scene.count || asset.textureId != scene.bitmaps.size()) {
    throw AssetError("SceneAsset: " + assetName(asset.sceneIndex, asset.textureId) + " of " +
                     std::to_string(asset.textureCount) + " out of order (expected texture " +
                     std::to_string(scene.bitmaps.size()) + " of " + std::to_string(scene.count) +
                     ")");
  }
  current_ = asset;
  data_.clear();
  data_.reserve(asset.byteSize);  // within the protocol's asset limit
  chunksSeen_ = 0;
}

void AssetAssembler::onChunk(const proto::SceneAssetChunk& chunk) {
  std::string name = assetName(chunk.sceneIndex, chunk.textureId);
  if (!current_) throw AssetError("SceneAssetChunk: " + name + " without a SceneAsset before it");
  if (chunk.sceneIndex != current_->sceneIndex || chunk.textureId != current_->textureId)
    throw AssetError("SceneAssetChunk: " + name + " while " +
                     assetName(current_->sceneIndex, current_->textureId) + " is unfinished");
  if (chunk.offset != data_.size())
    throw AssetError("SceneAssetChunk: " + name + ": offset " + std::to_string(chunk.offset) +
                     ", expected " + std::to_string(data_.size()));
  if (data_.size() + chunk.bytes.size() > current_->byteSize ||
      chunksSeen_ + 1 > current_->chunkCount)
    throw AssetError("SceneAssetChunk: " + name + ": more than the announced " +
                     std::to_string(current_->byteSize) + " bytes in " +
                     std::to_string(current_->chunkCount) + " chunks");
  data_.insert(data_.end(), chunk.bytes.begin(), chunk.bytes.end());
  bytes_ += chunk.bytes.size();
  ++chunksSeen_;
  if (data_.size() == current_->byteSize) finish();
}

void AssetAssembler::finish() {
  std::string name = assetName(current_->sceneIndex, current_->textureId);
  if (chunksSeen_ != current_->chunkCount)
    throw AssetError("SceneAssetChunk: " + name + ": complete after " +
                     std::to_string(chunksSeen_) + " chunks, " +
                     std::to_string(current_->chunkCount) + " announced");
  SceneTextures& scene = scenes_[current_->sceneIndex];
  try {
    scene.bitmaps.push_back(grid::decodeTextureBitmap(data_));
  } catch (const std::exception& e) {  // GridCodecError, or a bitmap it refuses
    throw AssetError("SceneAssetChunk: " + name + ": " + e.what());
  }
  current_.reset();
  data_ = {};
  if (scene.bitmaps.size() == scene.count) {
    scene.complete = std::make_shared<const grid::BitmapTextures>(std::move(scene.bitmaps));
    scene.bitmaps.clear();
    ++scene.deliveries;
  }
}

void AssetAssembler::onOtherMessage(const char* typeName) const {
  if (current_)
    throw AssetError(std::string(typeName) + " before " +
                     assetName(current_->sceneIndex, current_->textureId) + " was complete (" +
                     std::to_string(chunksSeen_) + " of " + std::to_string(current_->chunkCount) +
                     " chunks)");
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
