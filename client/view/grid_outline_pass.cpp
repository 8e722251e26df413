#include "view/grid_outline_pass.h"

#include <cstddef>

#include "view/grid_shaders.h"

namespace paprsek::client {

GridOutlinePass::GridOutlinePass()
    : program_(shaders::outlines().vertex.c_str(), shaders::outlines().fragment.c_str()) {
  glGenVertexArrays(1, &vertexArray_);
  glGenBuffers(1, &buffer_);
  glBindVertexArray(vertexArray_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  constexpr GLsizei kStride = sizeof(OutlineRect);
  glVertexAttribIPointer(0, 4, GL_UNSIGNED_SHORT, kStride,
                         reinterpret_cast<const void*>(offsetof(OutlineRect, rect)));
  glVertexAttribPointer(1, 3, GL_UNSIGNED_BYTE, GL_TRUE, kStride,
                        reinterpret_cast<const void*>(offsetof(OutlineRect, color)));
  for (GLuint i = 0; i < 2; ++i) {
    glEnableVertexAttribArray(i);
    glVertexAttribDivisor(i, 1);
  }
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

GridOutlinePass::~GridOutlinePass() {
  glDeleteBuffers(1, &buffer_);
  glDeleteVertexArrays(1, &vertexArray_);
}

void GridOutlinePass::upload(const std::vector<OutlineRect>& rects) {
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(rects.size() * sizeof(OutlineRect)), rects.data(),
               GL_STREAM_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  count_ = GLsizei(rects.size());
}

void GridOutlinePass::draw(const ViewportRect& r, int frameW, int frameH) {
  if (count_ == 0) return;
  glViewport(r.x, r.y, r.width, r.height);
  glUseProgram(program_.id());
  glUniform2f(program_.uniform("frameSize"), float(frameW), float(frameH));
  glBindVertexArray(vertexArray_);
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, count_);
  glBindVertexArray(0);
  glUseProgram(0);
}

}  // namespace paprsek::client
