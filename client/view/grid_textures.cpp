#include "view/grid_textures.h"

#include <algorithm>
#include <vector>

namespace paprsek::client {
namespace {

/// The bitmap's rows bottom first, as OpenGL counts them (v up).
std::vector<uint8_t> bottomUp(const grid::TextureBitmap& b) {
  const size_t row = size_t(b.width) * 3;
  std::vector<uint8_t> rows(b.rgb.size());
  for (int y = 0; y < b.height; ++y)
    std::copy_n(b.rgb.data() + size_t(b.height - 1 - y) * row, row, rows.data() + size_t(y) * row);
  return rows;
}

}  // namespace

GridTextures::~GridTextures() {
  for (auto& [key, t] : textures_) glDeleteTextures(1, &t.texture);
}

void GridTextures::upload(uint16_t scene, int32_t id, const grid::TextureBitmap& bitmap) {
  GridTexture& t = textures_[{scene, id}];
  t.checker = bitmap.checker;
  if (t.checker) {
    glDeleteTextures(1, &t.texture);  // 0, nothing before, is ignored
    t.texture = 0;
    return;
  }
  if (!t.texture) glGenTextures(1, &t.texture);
  t.repeat = bitmap.repeat;
  t.period = bitmap.period;
  const GLint wrap = bitmap.repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE;
  glBindTexture(GL_TEXTURE_2D, t.texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  std::vector<uint8_t> rows = bottomUp(bitmap);
  // Stored as RGBA8: software rasterisers filter four-byte texels on their
  // fast path, three-byte ones texel by texel.
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, bitmap.width, bitmap.height, 0, GL_RGB, GL_UNSIGNED_BYTE,
               rows.data());
  glBindTexture(GL_TEXTURE_2D, 0);
}

const GridTexture* GridTextures::find(uint16_t scene, int32_t id) const {
  auto it = textures_.find({scene, id});
  return it == textures_.end() ? nullptr : &it->second;
}

void GridTextures::keepFirst(uint16_t scene, int32_t count) {
  for (auto it = textures_.lower_bound({scene, count});
       it != textures_.end() && it->first.first == scene;) {
    glDeleteTextures(1, &it->second.texture);
    it = textures_.erase(it);
  }
}

void GridTextures::listCheckers(uint16_t scene,
                                std::vector<const grid::CheckerPattern*>& out) const {
  out.clear();
  for (auto it = textures_.lower_bound({scene, 0});
       it != textures_.end() && it->first.first == scene; ++it) {
    if (!it->second.checker) continue;
    out.resize(size_t(it->first.second) + 1, nullptr);
    out.back() = &*it->second.checker;
  }
}

}  // namespace paprsek::client
