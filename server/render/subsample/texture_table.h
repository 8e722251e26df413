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
  /// sample() at (u[i], v[i]) for i < n, into r[i], g[i], b[i].
  void sampleMany(int32_t id, const float* u, const float* v, int n, float* r, float* g,
                  float* b) const;
  /// The textures by id.
  const std::vector<const Texture*>& textures() const { return textures_; }

 private:
  std::vector<const Texture*> textures_;
  std::unordered_map<const Texture*, int32_t> ids_;
};

}  // namespace paprsek
