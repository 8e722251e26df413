#pragma once
// A texture as the grid's receivers get it: an RGB8 bitmap with a wrap
// mode. Bitmap textures travel as they are; procedural ones are baked by
// the server (docs/GRID.md, "Textures"). Sampling follows the rule of
// reconstruct.h: bilinear, no mipmaps, texel centres at half-integers,
// v up, so a GPU's GL_LINEAR sampler over the same bitmap (uploaded bottom
// row first) gives the same values.

#include <cstdint>
#include <span>
#include <vector>

#include "grid/grid_frame.h"
#include "grid/reconstruct.h"

namespace paprsek::grid {

inline constexpr int kMaxTextureSide = 4096;

struct TextureBitmap {
  int width = 0, height = 0;
  bool repeat = true;        // false: clamped to the edge texels
  float period = 1;          // texture-space units the bitmap spans in u and in v
  std::vector<uint8_t> rgb;  // rows top to bottom, 3 bytes per texel
  bool operator==(const TextureBitmap&) const = default;
};

/// Bilinear sample at texture coordinates (u, v), that is at bitmap
/// coordinates (u, v) / period; non-finite ones sample the origin. The
/// bitmap must be valid (validateBitmap).
Rgb sampleBitmap(const TextureBitmap& bitmap, float u, float v);

/// Throws std::invalid_argument naming what is wrong: empty, too large
/// (kMaxTextureSide), a pixel count that does not match the size, or a
/// period that is not a positive finite number.
void validateBitmap(const TextureBitmap& bitmap);

/// The textures of one scene by index, as a reconstruction's source.
class BitmapTextures final : public TextureSource {
 public:
  BitmapTextures() = default;
  explicit BitmapTextures(std::vector<TextureBitmap> bitmaps);
  Rgb sample(int32_t texture, float u, float v) const override;
  const std::vector<TextureBitmap>& bitmaps() const { return bitmaps_; }

 private:
  std::vector<TextureBitmap> bitmaps_;
};

/// The bitmap's wire form: width, height and wrap, then the texels,
/// compressed with zstd. decodeTextureBitmap throws GridCodecError
/// (grid_codec.h) naming what is wrong.
std::vector<uint8_t> encodeTextureBitmap(const TextureBitmap& bitmap);
TextureBitmap decodeTextureBitmap(std::span<const uint8_t> bytes);

}  // namespace paprsek::grid
