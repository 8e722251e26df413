#include "view/jpeg_frame_view.h"

#include <chrono>

namespace paprsek::client {
namespace {

// A full-screen triangle pair from the vertex id alone (no vertex buffer);
// the texture holds the picture top row first (texture_stream.h).
constexpr const char* kVertex = R"(#version 330 core
out vec2 uv;
void main() {
  vec2 corner = vec2(float((gl_VertexID & 1) != 0), float((gl_VertexID & 2) != 0));
  uv = vec2(corner.x, 1.0 - corner.y);
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
})";

constexpr const char* kFragment = R"(#version 330 core
in vec2 uv;
uniform sampler2D picture;
out vec4 color;
void main() { color = vec4(texture(picture, uv).rgb, 1.0); })";

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

JpegFrameView::JpegFrameView() : program_(kVertex, kFragment) {
  glGenVertexArrays(1, &vertexArray_);
  glGenFramebuffers(1, &readFramebuffer_);
}

JpegFrameView::~JpegFrameView() {
  glDeleteFramebuffers(1, &readFramebuffer_);
  glDeleteVertexArrays(1, &vertexArray_);
}

void JpegFrameView::present(const ReceivedFrame& frame, FrameCost& cost) {
  const proto::FrameInfo& info = frame.info;
  auto start = std::chrono::steady_clock::now();
  try {
    decoder_.check(frame.payload, info.width, info.height);  // before mapping anything
  } catch (const JpegRejected& e) {
    throw FrameRejected("frame " + std::to_string(info.number) + ": " + e.what());
  }
  std::span<uint8_t> pixels = stream_.map(info.width, info.height);
  try {
    decoder_.decode(frame.payload, info.width, info.height, pixels, RowOrder::TopDown);
  } catch (const JpegRejected& e) {
    stream_.unmap(false);
    throw FrameRejected("frame " + std::to_string(info.number) + ": " + e.what());
  }
  cost.decodeMs = msSince(start);
  start = std::chrono::steady_clock::now();
  stream_.unmap(true);
  cost.uploadMs = msSince(start);
}

void JpegFrameView::draw(int fbW, int fbH) {
  if (stream_.empty()) return;
  ViewportRect r = shownRect(fbW, fbH);
  if (r.width == stream_.width() && r.height == stream_.height()) return blit(r);
  glViewport(r.x, r.y, r.width, r.height);
  glUseProgram(program_.id());
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, stream_.texture());
  glUniform1i(program_.uniform("picture"), 0);
  glBindVertexArray(vertexArray_);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glUseProgram(0);
  glViewport(0, 0, fbW, fbH);
}

void JpegFrameView::blit(const ViewportRect& r) {
  // One to one: a copy, cheaper than shading every pixel (software GL),
  // flipped because the texture holds the picture top row first.
  glBindFramebuffer(GL_READ_FRAMEBUFFER, readFramebuffer_);
  glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D,
                         stream_.texture(), 0);
  glBlitFramebuffer(0, 0, r.width, r.height, r.x, r.y + r.height, r.x + r.width, r.y,
                    GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
}

}  // namespace paprsek::client
