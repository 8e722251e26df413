#pragma once
// Puts grid mode's scene assets back together (docs/PROTOCOL.md, "Grid
// mode"): each SceneAsset is followed by its chunks, in order, back to
// back; a finished asset is decoded as a texture bitmap. Anything out of
// order, of the wrong size or undecodable throws AssetError naming it.

#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

#include "grid/texture_bitmap.h"
#include "protocol/messages.h"

namespace paprsek::probe {

class AssetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class AssetAssembler {
 public:
  void onAsset(const proto::SceneAsset& asset);
  void onChunk(const proto::SceneAssetChunk& chunk);
  /// Any message other than a chunk: throws when an asset is unfinished.
  void onOtherMessage(const char* typeName) const;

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
  void finish();

  std::optional<proto::SceneAsset> current_;  // the asset whose chunks are due
  std::vector<uint8_t> data_;
  uint32_t chunksSeen_ = 0;
  std::map<uint16_t, SceneTextures> scenes_;
  uint64_t bytes_ = 0;
};

}  // namespace paprsek::probe
