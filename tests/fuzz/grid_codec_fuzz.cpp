// libFuzzer target: the grid's wire forms as every receiver decodes them.
// The first byte picks the form: even, a grid (decoded, validated, then
// reconstructed by the rule with a small texture for every id it names);
// odd, a texture (decoded, then sampled).

#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "grid/grid_codec.h"
#include "grid/reconstruct.h"
#include "grid/texture_bitmap.h"

namespace {

using namespace paprsek::grid;

void decodeAndReconstruct(std::span<const uint8_t> bytes) {
  const GridFrame grid = decodeGrid(bytes);
  // Pixels cost memory: reconstruct only what a frame may really be.
  if (size_t(grid.width) * size_t(grid.height) > size_t(4096) * 4096) return;
  int32_t textures = 0;
  for (const Sample& s : grid.samples) textures = std::max(textures, s.texture + 1);
  // Bitmaps for even ids, checkers for odd ones.
  std::vector<TextureBitmap> bitmaps;
  for (int32_t id = 0; id < textures; ++id)
    bitmaps.push_back(
        id % 2 ? checkerTexture({{1, 0.5f, 0}, {0, 0.5f, 1}, 3})
               : TextureBitmap{2, 2, true, 1, {0, 50, 100, 150, 200, 250, 1, 2, 3, 4, 5, 6}, {}});
  const BitmapTextures source(std::move(bitmaps));
  std::vector<uint8_t> image;
  reconstruct(grid, &source, image);
}

void decodeAndSample(std::span<const uint8_t> bytes) {
  const TextureBitmap bitmap = decodeTextureBitmap(bytes);
  for (float t : {-1.5f, 0.0f, 0.3f, 1.0f, 1e9f}) sampleBitmap(bitmap, t, -t);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::span<const uint8_t> bytes(data + 1, size - 1);
  try {
    if (data[0] % 2 == 0)
      decodeAndReconstruct(bytes);
    else
      decodeAndSample(bytes);
  } catch (const GridCodecError&) {
  }
  return 0;
}
