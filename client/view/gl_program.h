#pragma once
// A linked GLSL program from vertex and fragment source; compile and link
// failures throw std::runtime_error with the driver's log.

#include <epoxy/gl.h>

namespace paprsek::client {

class GlProgram {
 public:
  GlProgram(const char* vertexSource, const char* fragmentSource);
  ~GlProgram();
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;

  GLuint id() const { return id_; }
  GLint uniform(const char* name) const { return glGetUniformLocation(id_, name); }

 private:
  GLuint id_ = 0;
};

}  // namespace paprsek::client
