#pragma once
// Streams pictures into one texture through two pixel buffer objects: the
// decoder writes straight into a mapped buffer, which is then copied into
// the texture by the driver (asynchronously where the driver can), while
// the other buffer may still be in use by the previous upload. The texture
// keeps the BGRA it is given and the picture top row first, the layout of
// a window's back buffer: the upload and a one-to-one blit (flipped in GL's
// coordinates) are then plain copies, not a conversion of every pixel.

#include <epoxy/gl.h>

#include <cstdint>
#include <span>

namespace paprsek::client {

class TextureStream {
 public:
  TextureStream();
  ~TextureStream();
  TextureStream(const TextureStream&) = delete;
  TextureStream& operator=(const TextureStream&) = delete;

  /// A buffer for one width x height BGRA picture, rows top down.
  std::span<uint8_t> map(int width, int height);
  /// Unmaps the buffer; when `upload`, the texture takes its picture.
  void unmap(bool upload);

  GLuint texture() const { return texture_; }
  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return width_ == 0; }

 private:
  GLuint buffers_[2] = {0, 0};
  GLsizeiptr capacity_[2] = {0, 0};  // bytes of each buffer's storage
  int next_ = 0;
  GLuint texture_ = 0;
  int width_ = 0, height_ = 0;              // the texture's
  int mappedWidth_ = 0, mappedHeight_ = 0;  // the mapped buffer's picture
};

}  // namespace paprsek::client
