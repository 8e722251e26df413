#pragma once
// The scenes' textures on the GPU for grid mode, per scene and texture id:
// a bitmap as a GL texture, uploaded bottom row first (v up), GL_LINEAR
// without mipmaps and the bitmap's wrap, as the reconstruction rule
// samples; a checker as its pattern, which its shader evaluates.

#include <epoxy/gl.h>

#include <cstdint>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "grid/texture_bitmap.h"

namespace paprsek::client {

struct GridTexture {
  GLuint texture = 0;  // a bitmap's; 0 for a checker
  bool repeat = true;
  float period = 1;  // texture-space units the bitmap spans
  std::optional<grid::CheckerPattern> checker;
};

class GridTextures {
 public:
  GridTextures() = default;
  ~GridTextures();
  GridTextures(const GridTextures&) = delete;
  GridTextures& operator=(const GridTextures&) = delete;

  /// Uploads a validated texture as texture `id` of `scene`, replacing any
  /// texture there before.
  void upload(uint16_t scene, int32_t id, const grid::TextureBitmap& bitmap);
  /// Nothing when that texture has not arrived.
  const GridTexture* find(uint16_t scene, int32_t id) const;
  /// Forgets the scene's textures from `count` on (its list got shorter).
  void keepFirst(uint16_t scene, int32_t count);
  /// The scene's checkers by id into `out` (nullptr for the other ids), up
  /// to its last checker.
  void listCheckers(uint16_t scene, std::vector<const grid::CheckerPattern*>& out) const;

 private:
  std::map<std::pair<uint16_t, int32_t>, GridTexture> textures_;
};

}  // namespace paprsek::client
