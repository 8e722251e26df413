#include "render/subsample/texture_bake.h"

#include "render/core/thread_pool.h"
#include "render/subsample/texture_table.h"

namespace paprsek {
namespace {

grid::TextureBitmap fromImage(const ImageTexture& t) {
  const Image8& image = t.image();
  return {image.width, image.height, t.wrap() == WrapMode::Repeat, 1.0f, image.pixels, {}};
}

grid::Rgb rgbOf(Color c) { return {c.x, c.y, c.z}; }

grid::TextureBitmap fromChecker(const CheckerTexture& t) {
  return grid::checkerTexture({rgbOf(t.even()), rgbOf(t.odd()), t.checks()});
}

// Over the unit square, its edge texels clamped beyond it.
grid::TextureBitmap bakeProcedural(const Texture& t, int side) {
  grid::TextureBitmap b{
      side, side, false, 1.0f, std::vector<uint8_t>(size_t(side) * size_t(side) * 3), {}};
  // Texel (i, j), j from the bottom, is row side - 1 - j of the bitmap.
  // The renderer's own pool type, so sanitizer builds get their back end.
  makeThreadPool(0)->parallelFor(size_t(side), [&](size_t row) {
    const float v = (float(side - 1 - int(row)) + 0.5f) / float(side);
    uint8_t* out = &b.rgb[row * size_t(side) * 3];
    for (int i = 0; i < side; ++i, out += 3)
      storeColor(out, t.sample({(float(i) + 0.5f) / float(side), v}));
  });
  return b;
}

}  // namespace

grid::TextureBitmap bakeTexture(const Texture& texture, int side) {
  if (const auto* image = dynamic_cast<const ImageTexture*>(&texture)) return fromImage(*image);
  if (const auto* checker = dynamic_cast<const CheckerTexture*>(&texture))
    return fromChecker(*checker);
  return bakeProcedural(texture, side);
}

std::vector<grid::TextureBitmap> sceneTextureBitmaps(const Scene& scene, int side) {
  const TextureTable table(scene);
  std::vector<grid::TextureBitmap> bitmaps;
  for (const Texture* t : table.textures()) bitmaps.push_back(bakeTexture(*t, side));
  return bitmaps;
}

}  // namespace paprsek
