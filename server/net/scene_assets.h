#pragma once
// Grid mode's scene assets (docs/PROTOCOL.md, "Grid mode"): every texture
// of a scene, in texture id order, as a SceneAsset followed by its
// SceneAssetChunks, all back to back in one buffer. Built once per scene on
// first use and shared by every session that streams the scene.

#include <cstdint>
#include <memory>
#include <mutex>
#include <span>
#include <vector>

#include "grid/texture_bitmap.h"
#include "render/scene/scene.h"

namespace paprsek::net {

using SharedBytes = std::shared_ptr<const std::vector<uint8_t>>;

/// The asset messages of `bitmaps` for the scene at `sceneIndex` (nothing
/// for no bitmaps). Throws std::length_error when there are too many
/// textures or one is too large for the protocol's limits.
std::vector<uint8_t> sceneAssetMessages(std::span<const grid::TextureBitmap> bitmaps,
                                        uint16_t sceneIndex);

class SceneAssets {
 public:
  /// The scene's asset messages; empty when it has no textures. Safe from
  /// any thread: the first call builds them (baking procedural textures),
  /// later ones share them. Throws what building throws, and tries again
  /// on the next call.
  SharedBytes get(const Scene& scene, uint16_t sceneIndex);

 private:
  std::mutex mutex_;
  SharedBytes messages_;
};

}  // namespace paprsek::net
