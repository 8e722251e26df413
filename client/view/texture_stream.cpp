#include "view/texture_stream.h"

#include <stdexcept>

namespace paprsek::client {

TextureStream::TextureStream() {
  glGenBuffers(2, buffers_);
  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
}

TextureStream::~TextureStream() {
  glDeleteBuffers(2, buffers_);
  glDeleteTextures(1, &texture_);
}

std::span<uint8_t> TextureStream::map(int width, int height) {
  GLsizeiptr bytes = GLsizeiptr(width) * height * 4;
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, buffers_[next_]);
  // Storage is made once per size and reused: fresh storage every frame
  // costs page faults on every byte. The buffer last uploaded from is the
  // other one, so writing without synchronisation is safe.
  if (bytes != capacity_[next_]) {
    glBufferData(GL_PIXEL_UNPACK_BUFFER, bytes, nullptr, GL_STREAM_DRAW);
    capacity_[next_] = bytes;
  }
  void* p = glMapBufferRange(GL_PIXEL_UNPACK_BUFFER, 0, bytes,
                             GL_MAP_WRITE_BIT | GL_MAP_UNSYNCHRONIZED_BIT);
  if (!p) {
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    throw std::runtime_error("OpenGL: cannot map a pixel buffer of " + std::to_string(bytes) +
                             " bytes");
  }
  mappedWidth_ = width, mappedHeight_ = height;
  return {static_cast<uint8_t*>(p), size_t(bytes)};
}

void TextureStream::unmap(bool upload) {
  bool intact = glUnmapBuffer(GL_PIXEL_UNPACK_BUFFER) == GL_TRUE;
  if (upload && intact) {
    glBindTexture(GL_TEXTURE_2D, texture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    if (mappedWidth_ != width_ || mappedHeight_ != height_) {
      // Unsized GL_RGBA lets the driver store the BGRA the data names.
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, mappedWidth_, mappedHeight_, 0, GL_BGRA,
                   GL_UNSIGNED_BYTE, nullptr);
      width_ = mappedWidth_, height_ = mappedHeight_;
    }
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width_, height_, GL_BGRA, GL_UNSIGNED_BYTE, nullptr);
    glBindTexture(GL_TEXTURE_2D, 0);
    next_ = 1 - next_;
  }
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
}

}  // namespace paprsek::client
