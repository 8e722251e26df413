#pragma once
// A texture as the grid's receivers get it: an RGB8 bitmap with a wrap
// mode, or a checker given by its formula (checker.h). Bitmap textures
// travel as they are; the checker as its colours and size; other procedural
// ones are baked by the server (docs/GRID.md, "Textures"). Sampling follows
// the rule of reconstruct.h: bilinear, no mipmaps, texel centres at
// half-integers, v up, so a GPU's GL_LINEAR sampler over the same bitmap
// (uploaded bottom row first) gives the same values.

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "grid/checker.h"
#include "grid/grid_frame.h"
#include "grid/reconstruct.h"

namespace paprsek::grid {

inline constexpr int kMaxTextureSide = 4096;

struct TextureBitmap {
  int width = 0, height = 0;
  bool repeat = true;        // false: clamped to the edge texels
  float period = 1;          // texture-space units the bitmap spans in u and in v
  std::vector<uint8_t> rgb;  // rows top to bottom, 3 bytes per texel
  /// Set for a checker, which has no texels (width, height 0, rgb empty):
  /// it is sampled by its formula.
  std::optional<CheckerPattern> checker;
  bool operator==(const TextureBitmap&) const = default;
};

inline TextureBitmap checkerTexture(const CheckerPattern& pattern) {
  TextureBitmap t;
  t.checker = pattern;
  return t;
}

/// The sample at texture coordinates (u, v): a checker's formula, or a
/// bitmap's bilinear sample at bitmap coordinates (u, v) / period, where
/// non-finite ones sample the origin. The texture must be valid
/// (validateBitmap).
Rgb sampleBitmap(const TextureBitmap& texture, float u, float v);

/// Throws std::invalid_argument naming what is wrong: a bitmap empty, too
/// large (kMaxTextureSide), with a pixel count that does not match its size
/// or a period that is not a positive finite number; a checker with texels,
/// colours outside [0, 1] or a size that is not a positive finite number.
void validateBitmap(const TextureBitmap& texture);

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

/// The texture's wire form (docs/GRID.md): a bitmap's width, height, wrap
/// and period, then its texels, or a checker's colours and size,
/// compressed with zstd. decodeTextureBitmap throws GridCodecError
/// (grid_codec.h) naming what is wrong.
std::vector<uint8_t> encodeTextureBitmap(const TextureBitmap& bitmap);
TextureBitmap decodeTextureBitmap(std::span<const uint8_t> bytes);

}  // namespace paprsek::grid
