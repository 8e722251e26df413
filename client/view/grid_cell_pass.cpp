#include "view/grid_cell_pass.h"

#include <algorithm>
#include <string>
#include <vector>

#include "view/grid_shaders.h"

namespace paprsek::client {
namespace {

// Texture units.
constexpr GLint kCellsUnit = 0, kSamplesUnit = 1, kImageUnit = 2;

GLuint bufferTexture(const StreamBuffer& buffer, GLenum format) {
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_BUFFER, texture);
  glTexBuffer(GL_TEXTURE_BUFFER, format, buffer.id());
  glBindTexture(GL_TEXTURE_BUFFER, 0);
  return texture;
}

template <class T>
std::span<const uint8_t> bytesOf(const std::vector<T>& v) {
  return {reinterpret_cast<const uint8_t*>(v.data()), v.size() * sizeof(T)};
}

void bindTexture(GLint unit, GLenum target, GLuint texture) {
  glActiveTexture(GLenum(GL_TEXTURE0 + unit));
  glBindTexture(target, texture);
}

GlProgram compile(const shaders::ProgramSource& source) {
  return GlProgram(source.vertex.c_str(), source.fragment.c_str());
}

}  // namespace

StreamBuffer::StreamBuffer(GLenum target) : target_(target) {
  glGenBuffers(1, &buffer_);
  write(std::vector<uint8_t>(16));  // texture buffers need storage to be complete
}

StreamBuffer::~StreamBuffer() { glDeleteBuffers(1, &buffer_); }

bool StreamBuffer::write(std::span<const uint8_t> bytes) {
  if (bytes.empty()) return false;
  glBindBuffer(target_, buffer_);
  const bool grow = bytes.size() > capacity_;
  if (grow) {
    capacity_ = std::max(bytes.size(), capacity_ + capacity_ / 2);
    glBufferData(target_, GLsizeiptr(capacity_), nullptr, GL_DYNAMIC_DRAW);
  }
  glBufferSubData(target_, 0, GLsizeiptr(bytes.size()), bytes.data());
  glBindBuffer(target_, 0);
  return grow;
}

GridCellPass::GridCellPass()
    : interpolated_(compile(shaders::interpolatedCells())),
      corner_(compile(shaders::cornerCells())),
      bitmap_(compile(shaders::bitmapCells())),
      checker_(compile(shaders::checkerCells())) {
  glGenVertexArrays(1, &vertexArray_);
  writeQuadIndices();
  cellTexture_ = bufferTexture(cells_, GL_RGBA32UI);
  colorTexture_ = bufferTexture(colors_, GL_RGBA32F);
  texturedTexture_ = bufferTexture(texturedSamples_, GL_RGBA32F);
  glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &maxBufferTexels_);
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTextureSize_);
}

void GridCellPass::writeQuadIndices() {
  // Quad q of a draw is vertices 4q .. 4q + 3 (corners TL, TR, BL, BR) from
  // the draw's base vertex: two triangles of one winding sharing the diagonal.
  std::vector<uint32_t> indices(size_t(kQuadsPerDraw) * 6);
  for (uint32_t q = 0; q < kQuadsPerDraw; ++q) {
    const uint32_t v = q * 4, quad[6] = {v, v + 1, v + 2, v + 2, v + 1, v + 3};
    std::copy(quad, quad + 6, indices.begin() + q * 6);
  }
  glBindVertexArray(vertexArray_);
  quadIndices_.write(bytesOf(indices));
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, quadIndices_.id());  // recorded in the vertex array
  glBindVertexArray(0);
}

GridCellPass::~GridCellPass() {
  GLuint textures[3] = {cellTexture_, colorTexture_, texturedTexture_};
  glDeleteTextures(3, textures);
  glDeleteVertexArrays(1, &vertexArray_);
}

std::optional<std::string> GridCellPass::checkLimits(const grid::GridFrame& grid) const {
  if (grid.width > maxTextureSize_ || grid.height > maxTextureSize_)
    return "a " + std::to_string(grid.width) + "x" + std::to_string(grid.height) +
           " traced image: larger than this GPU's textures (" + std::to_string(maxTextureSize_) +
           ")";
  // A cell takes three texels of its buffer; a sample three (textured) or
  // up to two (its colour, and under its check).
  const size_t texels =
      std::max(grid.cells.size() * 3, grid.samples.size() * (kTexturedFloats / 4));
  if (texels > size_t(maxBufferTexels_))
    return std::to_string(grid.cells.size()) + " cells of " + std::to_string(grid.samples.size()) +
           " samples: more than this GPU's texture buffers (" + std::to_string(maxBufferTexels_) +
           " texels) hold";
  return std::nullopt;
}

void GridCellPass::upload(const GridDrawList& list) {
  cells_.write(bytesOf(list.cells));
  colors_.write(bytesOf(list.colors));
  texturedSamples_.write(bytesOf(list.textured));
}

void GridCellPass::drawRun(const CellRun& run) {
  for (uint32_t done = 0; done < run.count; done += kQuadsPerDraw) {
    const uint32_t quads = std::min(kQuadsPerDraw, run.count - done);
    // The base vertex makes gl_VertexID count from the first quad's cell.
    glDrawElementsBaseVertex(GL_TRIANGLES, GLsizei(quads * 6), GL_UNSIGNED_INT, nullptr,
                             GLint((run.first + done) * 4));
  }
}

void GridCellPass::use(const GlProgram& p, int width, int height) {
  glUseProgram(p.id());
  glUniform2f(p.uniform("imageSize"), float(width), float(height));
  glUniform1i(p.uniform("cells"), kCellsUnit);
}

void GridCellPass::draw(const GridDrawList& list, int width, int height,
                        const GridTextures& textures, uint16_t scene) {
  glBindVertexArray(vertexArray_);
  bindTexture(kCellsUnit, GL_TEXTURE_BUFFER, cellTexture_);
  drawUntextured(list, width, height);
  if (!list.groups.empty()) drawTextured(list, width, height, textures, scene);
  bindTexture(kImageUnit, GL_TEXTURE_2D, 0);
  bindTexture(kSamplesUnit, GL_TEXTURE_BUFFER, 0);
  bindTexture(kCellsUnit, GL_TEXTURE_BUFFER, 0);
  glBindVertexArray(0);
  glUseProgram(0);
}

void GridCellPass::drawUntextured(const GridDrawList& list, int width, int height) {
  bindTexture(kSamplesUnit, GL_TEXTURE_BUFFER, colorTexture_);
  if (list.interpolated.count > 0) {
    use(interpolated_, width, height);
    glUniform1i(interpolated_.uniform("colors"), kSamplesUnit);
    drawRun(list.interpolated);
  }
  if (list.corner.count > 0) {
    use(corner_, width, height);
    glUniform1i(corner_.uniform("colors"), kSamplesUnit);
    drawRun(list.corner);
  }
}

void GridCellPass::drawTextured(const GridDrawList& list, int width, int height,
                                const GridTextures& textures, uint16_t scene) {
  bindTexture(kSamplesUnit, GL_TEXTURE_BUFFER, texturedTexture_);
  const GlProgram* inUse = nullptr;
  for (const TextureGroup& g : list.groups) {
    const GridTexture* t = textures.find(scene, g.texture);
    if (!t) continue;  // present() rejects such frames; never drawn
    inUse = useTexture(*t, inUse, width, height);
    drawRun(g.run);
  }
}

const GlProgram* GridCellPass::useTexture(const GridTexture& t, const GlProgram* inUse, int width,
                                          int height) {
  const GlProgram& p = t.checker ? checker_ : bitmap_;
  if (inUse != &p) {
    use(p, width, height);
    glUniform1i(p.uniform("textured"), kSamplesUnit);
    if (!t.checker) glUniform1i(p.uniform("bitmap"), kImageUnit);
  }
  if (const auto& c = t.checker) {
    glUniform3f(p.uniform("evenColor"), c->even.r, c->even.g, c->even.b);
    glUniform3f(p.uniform("oddColor"), c->odd.r, c->odd.g, c->odd.b);
    glUniform1f(p.uniform("checks"), c->checks);
  } else {
    bindTexture(kImageUnit, GL_TEXTURE_2D, t.texture);
    glUniform1f(p.uniform("period"), t.period);
    glUniform1i(p.uniform("repeatWrap"), t.repeat);
  }
  return &p;
}

}  // namespace paprsek::client
