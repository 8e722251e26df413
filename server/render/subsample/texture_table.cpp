#include "render/subsample/texture_table.h"

namespace paprsek {

TextureTable::TextureTable(const Scene& scene) {
  for (const Material& m : scene.materials) {
    const Texture* t = m.texture.get();
    if (!t || ids_.count(t)) continue;
    ids_.emplace(t, int32_t(textures_.size()));
    textures_.push_back(t);
    checkers_.push_back(dynamic_cast<const CheckerTexture*>(t));
  }
}

int32_t TextureTable::id(const Material& m) const {
  auto it = ids_.find(m.texture.get());
  return it == ids_.end() ? -1 : it->second;
}

void TextureTable::sampleMany(int32_t id, const Vec2* uv, int n, Color* out) const {
  textures_[size_t(id)]->sampleMany(uv, n, out);
}

grid::Rgb TextureTable::sample(int32_t id, float u, float v) const {
  Color c = textures_[size_t(id)]->sample({u, v});
  return {c.x, c.y, c.z};
}

}  // namespace paprsek
