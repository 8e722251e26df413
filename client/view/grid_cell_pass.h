#pragma once
// Draws a grid's leaf cells, but the traced ones (traced_layer.h), into the
// bound framebuffer of the traced size: the cell records and the samples as
// texture buffers, and a quad of two triangles per cell (grid_shaders.h)
// from a shared index buffer: draws of many quads per fill, with its own
// program, and per texture. Many primitives a draw, not instances: software
// rasterisers pay per instance.

#include <epoxy/gl.h>

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "grid/grid_frame.h"
#include "view/gl_program.h"
#include "view/grid_draw_list.h"
#include "view/grid_textures.h"

namespace paprsek::client {

/// A buffer object whose storage grows and is then reused: fresh storage
/// every frame costs page faults on every byte.
class StreamBuffer {
 public:
  explicit StreamBuffer(GLenum target);
  ~StreamBuffer();
  StreamBuffer(const StreamBuffer&) = delete;
  StreamBuffer& operator=(const StreamBuffer&) = delete;
  /// Writes `bytes` at the start; true when the storage was made anew.
  bool write(std::span<const uint8_t> bytes);
  GLuint id() const { return buffer_; }

 private:
  GLenum target_;
  GLuint buffer_ = 0;
  size_t capacity_ = 0;
};

class GridCellPass {
 public:
  /// Quads a draw holds at most. llvmpipe (Mesa 22) takes triangles in
  /// pairs as rectangles only within segments of a draw that hold whole
  /// quads; its segments are 1,024 indices (draws of 170 quads, 1,020
  /// indices, keep the rectangles, draws of 171 lose them). As rectangles, scene 2's cells cost
  /// less than half the instructions they did as points.
  static constexpr uint32_t kQuadsPerDraw = 170;

  GridCellPass();
  ~GridCellPass();
  GridCellPass(const GridCellPass&) = delete;
  GridCellPass& operator=(const GridCellPass&) = delete;

  /// Why `grid` cannot be drawn on this GPU (too many cells or samples for
  /// its limits), or nothing.
  std::optional<std::string> checkLimits(const grid::GridFrame& grid) const;
  /// Uploads the frame's cells and samples.
  void upload(const GridDrawList& list);
  /// Draws them into the bound framebuffer, whose viewport is the traced
  /// image of `width x height`, with the textures of `scene`.
  void draw(const GridDrawList& list, int width, int height, const GridTextures& textures,
            uint16_t scene);

 private:
  void writeQuadIndices();
  void drawRun(const CellRun& run);
  void use(const GlProgram& program, int width, int height);
  void drawUntextured(const GridDrawList& list, int width, int height);
  void drawTextured(const GridDrawList& list, int width, int height, const GridTextures& textures,
                    uint16_t scene);
  /// Puts the program for texture `t` in use (unless it is `inUse`) with
  /// the texture's uniforms set, and returns it.
  const GlProgram* useTexture(const GridTexture& t, const GlProgram* inUse, int width, int height);

  GlProgram interpolated_, corner_, bitmap_, checker_;
  GLuint vertexArray_ = 0;
  StreamBuffer quadIndices_{GL_ELEMENT_ARRAY_BUFFER};  // kQuadsPerDraw quads
  StreamBuffer cells_{GL_TEXTURE_BUFFER}, colors_{GL_TEXTURE_BUFFER},
      texturedSamples_{GL_TEXTURE_BUFFER};
  GLuint cellTexture_ = 0, colorTexture_ = 0, texturedTexture_ = 0;  // views of them
  GLint maxBufferTexels_ = 0, maxTextureSize_ = 0;
};

}  // namespace paprsek::client
