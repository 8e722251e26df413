#include "view/grid_shaders.h"

namespace paprsek::client::shaders {
namespace {

// Places the cell's pixel rectangle with image row 0 at GL's row 0: the
// target holds the image top row first (offscreen_target.h), and
// gl_FragCoord is then the pixel centre itself. The fragments get what the
// cell's shader passes, flat: every vertex of a cell computes the same.
constexpr const char* kCellVertexCommon = R"(#version 330 core
uniform usamplerBuffer cells;  // three texels per cell
uniform vec2 imageSize;
int cell;
uvec4 head;    // columns begin | end << 16, rows begin | end << 16, fill, unused
uvec4 pixels;  // columns begin, end, rows begin, end
vec4 box() { return uintBitsToFloat(texelFetch(cells, cell * 3 + 1)); }  // x0, y0, width, height
uvec4 corners() { return texelFetch(cells, cell * 3 + 2); }  // sample indices TL TR BL BR
// Reads the cell's head and places its quad: each main() begins with it.
void placeQuad() {
  cell = gl_VertexID >> 2;
  head = texelFetch(cells, cell * 3);
  pixels = uvec4(head.x & 0xffffu, head.x >> 16, head.y & 0xffffu, head.y >> 16);
  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1));
  vec2 p = mix(vec2(pixels.xz), vec2(pixels.yw), corner);
  gl_Position = vec4(p / imageSize * 2.0 - 1.0, 0.0, 1.0);
}
)";

// fx, fy at the pixel centre and the four bilinear weights, written as
// reconstruct.cpp writes them (the cell's extent comes computed as there).
// stored() rounds as channelByte does, so the framebuffer's conversion to 8
// bits is exact; it also clamps what lies above 1, and nothing here is
// below 0 (colours, lighting and weights are not).
constexpr const char* kCellFragmentCommon = R"(#version 330 core
out vec4 color;
vec4 weights(vec4 box) {  // x0, y0, width, height
  vec2 f = (gl_FragCoord.xy - box.xy) / box.zw;
  vec2 g = 1.0 - f;
  return vec4(g.x * g.y, f.x * g.y, g.x * f.y, f.x * f.y);
}
vec4 stored(vec3 c) { return vec4(floor(c * 255.0 + 0.5) * (1.0 / 255.0), 1.0); }
)";

// Interpolate: the corner colours and the box, packed in four vec4s (a
// software rasteriser sets up every input of every triangle).
constexpr const char* kInterpolatedVertex = R"(
uniform samplerBuffer colors;  // one texel per sample: r, g, b
flat out vec4 q0, q1, q2, q3;  // corner colour, then x0, y0, width, height
void main() {
  placeQuad();
  vec4 b = box();
  uvec4 c = corners();
  q0 = vec4(texelFetch(colors, int(c.x)).rgb, b.x);
  q1 = vec4(texelFetch(colors, int(c.y)).rgb, b.y);
  q2 = vec4(texelFetch(colors, int(c.z)).rgb, b.z);
  q3 = vec4(texelFetch(colors, int(c.w)).rgb, b.w);
})";

constexpr const char* kInterpolatedFragment = R"(
flat in vec4 q0, q1, q2, q3;
void main() {
  vec4 k = weights(vec4(q0.w, q1.w, q2.w, q3.w));
  color = stored(q0.rgb * k.x + q1.rgb * k.y + q2.rgb * k.z + q3.rgb * k.w);
})";

// Corner: the top-left corner's colour.
constexpr const char* kCornerVertex = R"(
uniform samplerBuffer colors;
flat out vec3 c0;
void main() {
  placeQuad();
  c0 = texelFetch(colors, int(corners().x)).rgb;
})";

constexpr const char* kCornerFragment = R"(
flat in vec3 c0;
void main() { color = stored(c0); })";

constexpr const char* kTexturedVertex = R"(
uniform samplerBuffer textured;  // two texels per sample: u, v, modulate; add
flat out vec4 cellBox;
flat out vec4 uv01, uv23;        // the corners' u, v
flat out vec3 m0, m1, m2, m3;    // modulate
flat out vec3 a0, a1, a2, a3;    // add
void fetch(uint index, out vec2 uv, out vec3 modulate, out vec3 add) {
  vec4 first = texelFetch(textured, int(index) * 2);
  vec4 second = texelFetch(textured, int(index) * 2 + 1);
  uv = first.xy;
  modulate = vec3(first.zw, second.x);
  add = second.yzw;
}
void main() {
  placeQuad();
  cellBox = box();
  uvec4 c = corners();
  vec2 t0, t1, t2, t3;
  fetch(c.x, t0, m0, a0);
  fetch(c.y, t1, m1, a1);
  fetch(c.z, t2, m2, a2);
  fetch(c.w, t3, m3, a3);
  uv01 = vec4(t0, t1);
  uv23 = vec4(t2, t3);
})";

// The bitmap is uploaded bottom row first with GL_LINEAR and no mipmaps, so
// the sampler's (u, v) is the rule's: v up, texel centres at half integers.
constexpr const char* kTexturedFragment = R"(
flat in vec4 cellBox;
flat in vec4 uv01, uv23;
flat in vec3 m0, m1, m2, m3;
flat in vec3 a0, a1, a2, a3;
uniform sampler2D bitmap;
uniform float period;    // texture-space units the bitmap spans
uniform bool repeatWrap;
void main() {
  vec4 k = weights(cellBox);
  vec2 uv = (uv01.xy * k.x + uv01.zw * k.y + uv23.xy * k.z + uv23.zw * k.w) / period;
  // Into [0, 1) first, as the CPU does: large coordinates keep their precision.
  if (repeatWrap) uv = uv - floor(uv);
  vec3 texel = textureLod(bitmap, uv, 0.0).rgb;
  vec3 modulate = m0 * k.x + m1 * k.y + m2 * k.z + m3 * k.w;
  vec3 add = a0 * k.x + a1 * k.y + a2 * k.z + a3 * k.w;
  color = stored(texel * modulate + add);
})";

constexpr const char* kOutlineVertex = R"(#version 330 core
layout(location = 0) in uvec4 rect;  // x0, y0, x1, y1 in displayed-frame pixels
layout(location = 1) in vec3 lineColor;
uniform vec2 frameSize;
flat out vec3 rgb;
void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1));
  vec2 p = mix(vec2(rect.xy), vec2(rect.zw), corner);
  gl_Position = vec4(p.x / frameSize.x * 2.0 - 1.0, 1.0 - p.y / frameSize.y * 2.0, 0.0, 1.0);
  rgb = lineColor;
})";

constexpr const char* kOutlineFragment = R"(#version 330 core
flat in vec3 rgb;
out vec4 color;
void main() { color = vec4(rgb, 1.0); })";

ProgramSource cellProgram(const char* vertexBody, const char* fragmentBody) {
  return {std::string(kCellVertexCommon) + vertexBody,
          std::string(kCellFragmentCommon) + fragmentBody};
}

}  // namespace

ProgramSource interpolatedCells() {
  return cellProgram(kInterpolatedVertex, kInterpolatedFragment);
}
ProgramSource cornerCells() { return cellProgram(kCornerVertex, kCornerFragment); }
ProgramSource texturedCells() { return cellProgram(kTexturedVertex, kTexturedFragment); }
ProgramSource outlines() { return {kOutlineVertex, kOutlineFragment}; }

}  // namespace paprsek::client::shaders
