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
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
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

}  // namespace paprsek::client
