#pragma once
// Collects grid mode's scene textures for the probe (docs/PROTOCOL.md,
// "Grid mode"): the chunk sequence is checked by proto::AssetAssembler,
// textures must come in id order, and each finished one is decoded as a
// texture bitmap. Anything out of order, of the wrong size or undecodable
// throws AssetError naming it.

#include <map>
#include <memory>
#include <stdexcept>
#include <vector>

#include "grid/texture_bitmap.h"
#include "protocol/asset_assembler.h"

namespace paprsek::probe {

class AssetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class AssetAssembler {
 public:
  void onAsset(const proto::SceneAsset& asset);
  void onChunk(const proto::SceneAssetChunk& chunk);
  /// Any message other than an asset or chunk: throws when an asset is unfinished.
  void onOtherMessage(proto::MessageType type) const;

  /// The scene's textures, once all have arrived; null before, or when the
  /// scene sent none.
  std::shared_ptr<const grid::BitmapTextures> textures(uint16_t scene) const;
  /// How many times the scene's textures have been sent complete.
  int deliveries(uint16_t scene) const;
  uint64_t bytesReceived() const { return bytes_; }

 private:
  struct SceneTextures {
    uint16_t count = 0;
    std::vector<grid::TextureBitmap> bitmaps;  // received so far, in id order
    std::shared_ptr<const grid::BitmapTextures> complete;
    int deliveries = 0;
  };
  void finish(const proto::AssembledAsset& asset);

  proto::AssetAssembler sequence_;
  std::map<uint16_t, SceneTextures> scenes_;
  uint64_t bytes_ = 0;
};

}  // namespace paprsek::probe
