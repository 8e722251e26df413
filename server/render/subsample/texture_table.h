#pragma once
// Numbers a scene's textures for the adaptive grid (a textured sample names
// its texture by index) and samples them by that number, so the renderer's
// own reconstruction of textured cells follows the grid's rule.

#include <unordered_map>
#include <vector>

#include "grid/reconstruct.h"
#include "render/scene/scene.h"

namespace paprsek {

class TextureTable final : public grid::TextureSource {
 public:
  explicit TextureTable(const Scene& scene);

  /// The texture's index, or -1 for an untextured material.
  int32_t id(const Material& m) const;
  grid::Rgb sample(int32_t id, float u, float v) const override;
  /// The texture's Texture::sampleMany.
  void sampleMany(int32_t id, const Vec2* uv, int n, Color* out) const;
  /// The textures by id.
  const std::vector<const Texture*>& textures() const { return textures_; }
  /// The texture if it is a checker, else nullptr.
  const CheckerTexture* checker(int32_t id) const { return checkers_[size_t(id)]; }

 private:
  std::vector<const Texture*> textures_;
  std::vector<const CheckerTexture*> checkers_;  // by id
  std::unordered_map<const Texture*, int32_t> ids_;
};

}  // namespace paprsek
