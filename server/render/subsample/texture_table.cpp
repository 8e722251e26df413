#include "render/subsample/texture_table.h"

#include <algorithm>

namespace paprsek {

TextureTable::TextureTable(const Scene& scene) {
  for (const Material& m : scene.materials) {
    const Texture* t = m.texture.get();
    if (!t || ids_.count(t)) continue;
    ids_.emplace(t, int32_t(textures_.size()));
    textures_.push_back(t);
  }
}

int32_t TextureTable::id(const Material& m) const {
  auto it = ids_.find(m.texture.get());
  return it == ids_.end() ? -1 : it->second;
}

void TextureTable::sampleMany(int32_t id, const float* u, const float* v, int n, float* r, float* g,
                              float* b) const {
  constexpr int kBatch = 16;
  Vec2 uv[kBatch];
  Color c[kBatch];
  const Texture& t = *textures_[size_t(id)];
  for (int first = 0; first < n; first += kBatch) {
    const int count = std::min(kBatch, n - first);
    for (int i = 0; i < count; ++i) uv[i] = {u[first + i], v[first + i]};
    t.sampleMany(uv, count, c);
    for (int i = 0; i < count; ++i)
      r[first + i] = c[i].x, g[first + i] = c[i].y, b[first + i] = c[i].z;
  }
}

grid::Rgb TextureTable::sample(int32_t id, float u, float v) const {
  Color c = textures_[size_t(id)]->sample({u, v});
  return {c.x, c.y, c.z};
}

}  // namespace paprsek
