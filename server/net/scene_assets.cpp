#include "net/scene_assets.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "protocol/codec.h"
#include "render/subsample/texture_bake.h"

namespace paprsek::net {
namespace {

void appendBytes(std::vector<uint8_t>& out, const std::vector<uint8_t>& message) {
  out.insert(out.end(), message.begin(), message.end());
}

void appendAsset(std::vector<uint8_t>& out, std::span<const uint8_t> bytes, uint16_t sceneIndex,
                 uint16_t id, uint16_t count) {
  if (bytes.empty() || bytes.size() > proto::kMaxAssetBytes)
    throw std::length_error("texture " + std::to_string(id) + ": " + std::to_string(bytes.size()) +
                            " bytes, over the asset limit of " +
                            std::to_string(proto::kMaxAssetBytes));
  uint32_t size = uint32_t(bytes.size());
  uint32_t chunks = (size + proto::kMaxAssetChunkData - 1) / proto::kMaxAssetChunkData;
  appendBytes(out, proto::encode(proto::SceneAsset{sceneIndex, id, count, size, chunks}));
  for (uint32_t offset = 0; offset < size; offset += proto::kMaxAssetChunkData) {
    auto run = bytes.subspan(offset, std::min<size_t>(proto::kMaxAssetChunkData, size - offset));
    appendBytes(out, proto::encodeSceneAssetChunk(sceneIndex, id, offset, run));
  }
}

}  // namespace

std::vector<uint8_t> sceneAssetMessages(std::span<const grid::TextureBitmap> bitmaps,
                                        uint16_t sceneIndex) {
  if (bitmaps.size() > proto::kMaxSceneAssets)
    throw std::length_error("scene has " + std::to_string(bitmaps.size()) +
                            " textures, over the limit of " +
                            std::to_string(proto::kMaxSceneAssets));
  std::vector<uint8_t> out;
  for (size_t id = 0; id < bitmaps.size(); ++id)
    appendAsset(out, grid::encodeTextureBitmap(bitmaps[id]), sceneIndex, uint16_t(id),
                uint16_t(bitmaps.size()));
  return out;
}

SceneAssets::~SceneAssets() {
  if (builder_.joinable()) builder_.join();
}

void SceneAssets::build(const Scene& scene, uint16_t sceneIndex,
                        std::unique_lock<std::mutex>& lock) {
  building_ = true;
  lock.unlock();
  SharedBytes messages;
  std::exception_ptr error;
  try {
    messages = std::make_shared<const std::vector<uint8_t>>(
        sceneAssetMessages(sceneTextureBitmaps(scene), sceneIndex));
  } catch (...) {
    error = std::current_exception();
  }
  lock.lock();
  messages_ = std::move(messages);
  error_ = error;
  building_ = false;
  built_.notify_all();
}

bool SceneAssets::ready(const std::shared_ptr<const Scene>& scene, uint16_t sceneIndex) {
  std::unique_lock lock(mutex_);
  if (messages_ || error_) return true;
  if (building_) return false;
  building_ = true;
  builder_ = std::thread([this, scene, sceneIndex] {
    std::unique_lock builderLock(mutex_);
    build(*scene, sceneIndex, builderLock);
  });
  return false;
}

SharedBytes SceneAssets::get(const Scene& scene, uint16_t sceneIndex) {
  std::unique_lock lock(mutex_);
  built_.wait(lock, [&] { return !building_; });
  if (!messages_ && !error_) build(scene, sceneIndex, lock);
  if (error_) std::rethrow_exception(error_);
  return messages_;
}

}  // namespace paprsek::net
