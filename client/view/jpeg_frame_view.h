#pragma once
// JPEG frames: guarded decoding straight into a mapped pixel buffer, then
// the texture, drawn as one quad.

#include <memory>

#include "decode/jpeg_decoder.h"
#include "view/frame_view.h"
#include "view/gl_program.h"
#include "view/texture_stream.h"

namespace paprsek::client {

class JpegFrameView final : public FrameView {
 public:
  JpegFrameView();
  ~JpegFrameView() override;
  proto::StreamMode mode() const override { return proto::StreamMode::Jpeg; }
  void present(const ReceivedFrame& frame, FrameCost& cost) override;
  void draw(int framebufferWidth, int framebufferHeight) override;
  bool hasFrame() const override { return !stream_.empty(); }
  ViewportRect shownRect(int fbW, int fbH) const override {
    return stream_.empty() ? ViewportRect{}
                           : letterbox(stream_.width(), stream_.height(), fbW, fbH);
  }

 private:
  void blit(const ViewportRect& r);

  JpegDecoder decoder_;
  TextureStream stream_;
  GlProgram program_;
  GLuint vertexArray_ = 0;
  GLuint readFramebuffer_ = 0;  // the texture as a blit source
};

}  // namespace paprsek::client
