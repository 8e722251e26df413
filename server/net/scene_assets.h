#pragma once
// Grid mode's scene assets (docs/PROTOCOL.md, "Grid mode"): every texture
// of a scene, in texture id order, as a SceneAsset followed by its
// SceneAssetChunks, all back to back in one buffer. Built once per scene on
// first use, off the render and encoder threads, and shared by every
// session that streams the scene.

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <span>
#include <thread>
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
  SceneAssets() = default;
  SceneAssets(const SceneAssets&) = delete;
  SceneAssets& operator=(const SceneAssets&) = delete;
  /// Waits for a build in progress.
  ~SceneAssets();

  /// Never blocks: true once the messages are built, or building failed
  /// (get() then throws why). Otherwise starts building on a thread of
  /// its own, if not yet started, and returns false: baking a scene's
  /// procedural textures takes long enough to stall whichever thread
  /// does it, so it is never a render or encoder thread.
  bool ready(const std::shared_ptr<const Scene>& scene, uint16_t sceneIndex);
  /// The scene's asset messages; empty when it has no textures. Safe from
  /// any thread: builds them if no one has started (waiting for a build in
  /// progress), later calls share them. Throws what building threw.
  SharedBytes get(const Scene& scene, uint16_t sceneIndex);

 private:
  void build(const Scene& scene, uint16_t sceneIndex, std::unique_lock<std::mutex>& lock);

  std::mutex mutex_;
  std::condition_variable built_;
  bool building_ = false;
  SharedBytes messages_;
  std::exception_ptr error_;
  std::thread builder_;
};

}  // namespace paprsek::net
