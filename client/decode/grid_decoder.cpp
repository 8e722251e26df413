#include "decode/grid_decoder.h"

#include <chrono>
#include <stdexcept>

#include "grid/grid_codec.h"
#include "grid/texture_bitmap.h"

namespace paprsek::client {

std::shared_ptr<const grid::GridFrame> GridDecoder::decode(std::span<const uint8_t> payload) {
  return std::make_shared<const grid::GridFrame>(grid::decodeGrid(payload, pair_));
}

void GridDecoder::decode(ReceivedFrame& frame) {
  auto start = std::chrono::steady_clock::now();
  try {
    frame.grid = decode(frame.payload);
  } catch (const std::exception& e) {  // GridCodecError, or no memory for a huge claim
    frame.decodeError = e.what();      // "grid: ..." names what was wrong
  }
  frame.decodeMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

event::TextureArrived decodeTexture(proto::AssembledAsset asset) {
  event::TextureArrived t{asset.sceneIndex, asset.textureId, asset.textureCount, nullptr, nullptr};
  try {
    grid::TextureBitmap bitmap = grid::decodeTextureBitmap(asset.bytes);
    grid::validateBitmap(bitmap);
    t.bitmap = std::make_shared<const grid::TextureBitmap>(std::move(bitmap));
  } catch (const std::exception& e) {
    throw std::runtime_error("texture " + std::to_string(asset.textureId) + " of scene " +
                             std::to_string(asset.sceneIndex) + ": " + e.what());
  }
  t.coded = std::make_shared<const std::vector<uint8_t>>(std::move(asset.bytes));
  return t;
}

}  // namespace paprsek::client
