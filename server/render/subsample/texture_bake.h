#pragma once
// A scene's textures as the grid's receivers sample them (docs/GRID.md,
// "Textures"): image textures as they are, a checker by its formula, other
// procedural ones (marble, wood) baked at texel centres over the unit
// square with the edges clamped.

#include <vector>

#include "grid/texture_bitmap.h"
#include "render/scene/scene.h"

namespace paprsek {

/// Texels a side of a baked procedural texture.
inline constexpr int kBakedTextureSide = 1024;

grid::TextureBitmap bakeTexture(const Texture& texture, int side = kBakedTextureSide);

/// Every texture of the scene, indexed by the ids the grid's samples use
/// (TextureTable).
std::vector<grid::TextureBitmap> sceneTextureBitmaps(const Scene& scene,
                                                     int side = kBakedTextureSide);

}  // namespace paprsek
