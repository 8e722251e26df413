#pragma once
// Grid mode's scene assets (docs/PROTOCOL.md, "Grid mode"): each texture
// arrives as a SceneAsset followed at once by its SceneAssetChunks. The
// assembler checks the sequence (same scene and id, offsets back to back
// from 0, exactly the announced chunks and bytes, nothing in between) and
// hands back each finished asset's bytes. The client and the probe both
// receive assets through it.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "protocol/message_type.h"
#include "protocol/messages.h"

namespace paprsek::proto {

struct AssembledAsset {
  uint16_t sceneIndex = 0;
  uint16_t textureId = 0;
  uint16_t textureCount = 0;
  std::vector<uint8_t> bytes;  // the texture's encodeTextureBitmap form
};

class AssetAssembler {
 public:
  /// Each throws ProtocolError naming what is out of sequence.
  void begin(const SceneAsset& asset);
  /// The asset, once this chunk was its last.
  std::optional<AssembledAsset> add(const SceneAssetChunk& chunk);
  /// Any other message: an asset still arriving is an error.
  void interruptedBy(MessageType type) const;
  bool assembling() const { return current_.has_value(); }

 private:
  std::string pending() const;

  std::optional<SceneAsset> current_;
  std::vector<uint8_t> bytes_;
  uint32_t chunks_ = 0;
};

}  // namespace paprsek::proto
