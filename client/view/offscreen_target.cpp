#include "view/offscreen_target.h"

#include <stdexcept>
#include <string>

namespace paprsek::client {

OffscreenTarget::OffscreenTarget() {
  glGenFramebuffers(1, &framebuffer_);
  glGenTextures(1, &texture_);
}

OffscreenTarget::~OffscreenTarget() {
  glDeleteTextures(1, &texture_);
  glDeleteFramebuffers(1, &framebuffer_);
}

void OffscreenTarget::bindForDrawing(int width, int height) {
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer_);
  if (width != width_ || height != height_) {
    glBindTexture(GL_TEXTURE_2D, texture_);
    // Unsized GL_RGBA lets the driver store the BGRA the data names.
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, width, height, 0, GL_BGRA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
    GLenum status = glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
      width_ = height_ = 0;
      throw std::runtime_error("OpenGL: cannot draw into a " + std::to_string(width) + "x" +
                               std::to_string(height) + " texture (status " +
                               std::to_string(status) + ")");
    }
    width_ = width, height_ = height;
  }
  glViewport(0, 0, width, height);
}

void OffscreenTarget::writeRows(int first, int count, const uint32_t* pixels) {
  glBindTexture(GL_TEXTURE_2D, texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  // The texture's layout: the driver copies the rows as they are.
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, first, width_, count, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV,
                  pixels);
  glBindTexture(GL_TEXTURE_2D, 0);
}

}  // namespace paprsek::client
