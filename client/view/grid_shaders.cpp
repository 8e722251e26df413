#include "view/grid_shaders.h"

namespace paprsek::client::shaders {
namespace {

// Places the cell with image row 0 at GL's row 0 (the target holds the
// image top row first, offscreen_target.h): cell c is the quad of vertices
// 4c .. 4c + 3 (corners TL, TR, BL, BR) over exactly its pixels. What the
// fragment stage reads is interpolated, not flat, and each value depends
// on x alone, on y alone or on neither, so it is exactly affine over the
// quad: a software rasteriser (llvmpipe) then draws the two triangles as
// one rectangle, with no edge functions and no diagonal, which it does for
// no shader with a flat input. The blends are written so: a corner's `f`
// is its fx, fy (as reconstruct.cpp computes them at pixel centres, here
// at the cell's pixel edges), and the bilinear blend of corner values is
// p + fy q, where p and q vary along x only.
constexpr const char* kCellVertexCommon = R"(#version 330 core
uniform usamplerBuffer cells;  // three texels per cell
uniform vec2 imageSize;
int cell;
vec2 f;  // this corner's fx, fy
uvec4 corners() { return texelFetch(cells, cell * 3 + 2); }  // sample indices TL TR BL BR
// Reads the cell's record and places this corner: each main() begins with it.
void placeCorner() {
  cell = gl_VertexID >> 2;
  uvec4 head = texelFetch(cells, cell * 3);  // columns begin | end << 16, rows likewise, fill
  vec2 lo = vec2(head.xy & 0xffffu), hi = vec2(head.xy >> 16);
  vec2 p = mix(lo, hi, vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1)));
  gl_Position = vec4(p / imageSize * 2.0 - 1.0, 0.0, 1.0);
  vec4 box = uintBitsToFloat(texelFetch(cells, cell * 3 + 1));  // x0, y0, width, height
  f = (p - box.xy) / box.zw;
}
// The bilinear blend of corner values v00 (top left), v10, v01, v11 as
// p + fy q at this corner's fx.
void bilinearRows(vec3 v00, vec3 v10, vec3 v01, vec3 v11, out vec3 p, out vec3 q) {
  p = v00 + f.x * (v10 - v00);
  q = (v01 - v00) + f.x * (v11 - v10 - v01 + v00);
}
)";

// stored() rounds as channelByte does, so that the framebuffer's conversion
// to 8 bits adds no error of its own; it also clamps what lies above 1, and
// nothing here is below 0 (colours and lighting are not).
constexpr const char* kCellFragmentCommon = R"(#version 330 core
out vec4 color;
vec4 stored(vec3 c) { return vec4(floor(c * 255.0 + 0.5) * (1.0 / 255.0), 1.0); }
)";

// Interpolate: the corner colours' blend.
constexpr const char* kInterpolatedVertex = R"(
uniform samplerBuffer colors;  // one texel per sample: r, g, b
noperspective out vec3 p, q;
noperspective out float fy;
vec3 colorOf(uint index) { return texelFetch(colors, int(index)).rgb; }
void main() {
  placeCorner();
  uvec4 k = corners();
  bilinearRows(colorOf(k.x), colorOf(k.y), colorOf(k.z), colorOf(k.w), p, q);
  fy = f.y;
})";

constexpr const char* kInterpolatedFragment = R"(
noperspective in vec3 p, q;
noperspective in float fy;
void main() { color = stored(p + fy * q); })";

// Corner: the top-left corner's colour.
constexpr const char* kCornerVertex = R"(
uniform samplerBuffer colors;
noperspective out vec3 c0;
void main() {
  placeCorner();
  c0 = texelFetch(colors, int(corners().x)).rgb;
})";

constexpr const char* kCornerFragment = R"(
noperspective in vec3 c0;
void main() { color = stored(c0); })";

// Textured: the blends of the corners' u / depth, v / depth and 1 / depth
// (perspective-correct coordinates), modulating and additive colours.
constexpr const char* kTexturedVertex = R"(
uniform samplerBuffer textured;  // three texels per sample: u/z, v/z, 1/z; modulate; add
noperspective out vec3 uvRowsP, uvRowsQ;
noperspective out vec3 modulateP, modulateQ, addP, addQ;
noperspective out float fy;
void fetch(uint index, out vec3 uv, out vec3 modulate, out vec3 add) {
  uv = texelFetch(textured, int(index) * 3).xyz;
  modulate = texelFetch(textured, int(index) * 3 + 1).xyz;
  add = texelFetch(textured, int(index) * 3 + 2).xyz;
}
void main() {
  placeCorner();
  uvec4 k = corners();
  vec3 t0, t1, t2, t3, m0, m1, m2, m3, a0, a1, a2, a3;
  fetch(k.x, t0, m0, a0);
  fetch(k.y, t1, m1, a1);
  fetch(k.z, t2, m2, a2);
  fetch(k.w, t3, m3, a3);
  bilinearRows(t0, t1, t2, t3, uvRowsP, uvRowsQ);
  bilinearRows(m0, m1, m2, m3, modulateP, modulateQ);
  bilinearRows(a0, a1, a2, a3, addP, addQ);
  fy = f.y;
})";

// What a textured cell's fragment reads: its perspective-correct (u, v)
// and the lit colour of a texel.
constexpr const char* kTexturedFragmentCommon = R"(
noperspective in vec3 uvRowsP, uvRowsQ;
noperspective in vec3 modulateP, modulateQ, addP, addQ;
noperspective in float fy;
vec2 textureCoordinates() {
  vec3 uvq = uvRowsP + fy * uvRowsQ;
  return uvq.xy / uvq.z;
}
vec4 lit(vec3 texel) { return stored(texel * (modulateP + fy * modulateQ) + addP + fy * addQ); }
)";

// The bitmap is uploaded bottom row first with GL_LINEAR and no mipmaps, so
// the sampler's (u, v) is the rule's: v up, texel centres at half integers.
constexpr const char* kBitmapFragment = R"(
uniform sampler2D bitmap;
uniform float period;    // texture-space units the bitmap spans
uniform bool repeatWrap;
void main() {
  vec2 uv = textureCoordinates() / period;
  // Into [0, 1) first, as the CPU does: large coordinates keep their precision.
  if (repeatWrap) uv = uv - floor(uv);
  color = lit(textureLod(bitmap, uv, 0.0).rgb);
})";

// common/grid/checker.h's formula, operation for operation: the parity of
// an integral float c is c - 2 floor(c / 2), exactly; the check is odd
// where the parities of u's and v's differ (a NaN never compares equal to 1).
constexpr const char* kCheckerFragment = R"(
uniform vec3 evenColor, oddColor;
uniform float checks;
void main() {
  vec2 c = floor(textureCoordinates() * checks);
  vec2 parity = c - 2.0 * floor(c * 0.5);
  color = lit(abs(parity.x - parity.y) == 1.0 ? oddColor : evenColor);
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

ProgramSource cellProgram(const std::string& vertexBody, const std::string& fragmentBody) {
  return {kCellVertexCommon + vertexBody, kCellFragmentCommon + fragmentBody};
}

ProgramSource texturedProgram(const char* fragmentBody) {
  return cellProgram(kTexturedVertex, kTexturedFragmentCommon + std::string(fragmentBody));
}

}  // namespace

ProgramSource interpolatedCells() {
  return cellProgram(kInterpolatedVertex, kInterpolatedFragment);
}
ProgramSource cornerCells() { return cellProgram(kCornerVertex, kCornerFragment); }
ProgramSource bitmapCells() { return texturedProgram(kBitmapFragment); }
ProgramSource checkerCells() { return texturedProgram(kCheckerFragment); }
ProgramSource outlines() { return {kOutlineVertex, kOutlineFragment}; }

}  // namespace paprsek::client::shaders
