#include "view/grid_shaders.h"

namespace paprsek::client::shaders {
namespace {

// Places the cell with image row 0 at GL's row 0: the target holds the
// image top row first (offscreen_target.h), and gl_FragCoord is then the
// pixel centre itself. A cell is one point (vertex c) when `points`, else a
// quad of two triangles (vertices 4c .. 4c + 3): a software rasteriser sets
// up, bins and scans a point once, a quad twice and along its diagonal. A
// point is a square as wide as the cell's longer side from the cell's top
// left corner, so that it meets the rasteriser's 4 x 4 blocks as the cell does,
// unless its centre would leave the view (GL drops such a point): it then
// ends short of the edge instead. The fragment stage discards what lies
// outside the cell. The fragments get what the cell's shader passes, flat:
// every vertex of a cell computes the same.
constexpr const char* kCellVertexCommon = R"(#version 330 core
uniform usamplerBuffer cells;  // three texels per cell
uniform vec2 imageSize;
uniform bool points;
flat out vec4 pixelBox;  // columns begin, rows begin, columns end, rows end
flat out vec4 frame;     // x0, y0, 1 / width, 1 / height: the cell in image coordinates
int cell;
vec4 box() { return uintBitsToFloat(texelFetch(cells, cell * 3 + 1)); }  // x0, y0, width, height
uvec4 corners() { return texelFetch(cells, cell * 3 + 2); }  // sample indices TL TR BL BR
// Reads the cell's record and places it: each main() begins with it.
void placeCell() {
  cell = points ? gl_VertexID : gl_VertexID >> 2;
  uvec4 head = texelFetch(cells, cell * 3);  // columns begin | end << 16, rows likewise, fill
  vec2 lo = vec2(head.xy & 0xffffu), hi = vec2(head.xy >> 16);
  vec2 p;
  if (points) {
    float side = max(hi.x - lo.x, hi.y - lo.y);
    vec2 origin = min(lo, floor(imageSize - 0.5 * side - 0.5));
    gl_PointSize = side;
    p = origin + 0.5 * side;
  } else {
    p = mix(lo, hi, vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1)));
  }
  gl_Position = vec4(p / imageSize * 2.0 - 1.0, 0.0, 1.0);
  pixelBox = vec4(lo, hi);
  vec4 b = box();
  frame = vec4(b.xy, 1.0 / b.zw);
}
// Corner values v00 (top left), v10, v01, v11 as the terms of
// v00 + fx (v10 - v00) + fy ((v01 - v00) + fx (v11 - v10 - v01 + v00)),
// the bilinear blend with the fewest operations per fragment.
void bilinearTerms(vec3 v00, vec3 v10, vec3 v01, vec3 v11, out vec3 a, out vec3 b, out vec3 c,
                   out vec3 d) {
  a = v00, b = v10 - v00, c = v01 - v00, d = v11 - v10 - v01 + v00;
}
)";

// fx, fy at the pixel centre, from the cell's extent as reconstruct.cpp
// computes it; the blend is the rule's algebraically, within a rounding of
// it. stored() rounds as channelByte does, so that the framebuffer's
// conversion to 8 bits adds no error of its own; it also clamps what lies
// above 1, and nothing here is below 0 (colours and lighting are not).
constexpr const char* kCellFragmentCommon = R"(#version 330 core
flat in vec4 pixelBox;
flat in vec4 frame;
out vec4 color;
// Also discards the fragments of a point that lie outside its cell.
vec2 cellPosition() {
  if (any(lessThan(gl_FragCoord.xy, pixelBox.xy)) || any(greaterThan(gl_FragCoord.xy, pixelBox.zw)))
    discard;
  return (gl_FragCoord.xy - frame.xy) * frame.zw;
}
vec3 blend(vec3 a, vec3 b, vec3 c, vec3 d, vec2 f) { return a + f.x * b + f.y * (c + f.x * d); }
vec2 blend(vec4 ab, vec4 cd, vec2 f) { return ab.xy + f.x * ab.zw + f.y * (cd.xy + f.x * cd.zw); }
vec4 stored(vec3 c) { return vec4(floor(c * 255.0 + 0.5) * (1.0 / 255.0), 1.0); }
)";

// Interpolate: the corner colours' bilinear terms.
constexpr const char* kInterpolatedVertex = R"(
uniform samplerBuffer colors;  // one texel per sample: r, g, b
flat out vec3 a, b, c, d;
vec3 colorOf(uint index) { return texelFetch(colors, int(index)).rgb; }
void main() {
  placeCell();
  uvec4 k = corners();
  bilinearTerms(colorOf(k.x), colorOf(k.y), colorOf(k.z), colorOf(k.w), a, b, c, d);
})";

constexpr const char* kInterpolatedFragment = R"(
flat in vec3 a, b, c, d;
void main() { color = stored(blend(a, b, c, d, cellPosition())); })";

// Corner: the top-left corner's colour.
constexpr const char* kCornerVertex = R"(
uniform samplerBuffer colors;
flat out vec3 c0;
void main() {
  placeCell();
  c0 = texelFetch(colors, int(corners().x)).rgb;
})";

constexpr const char* kCornerFragment = R"(
flat in vec3 c0;
void main() {
  cellPosition();
  color = stored(c0);
})";

// Textured: the bilinear terms of the corners' texture coordinates (two
// vec2 terms a vec4), modulating and additive colours.
constexpr const char* kTexturedVertex = R"(
uniform samplerBuffer textured;  // two texels per sample: u, v, modulate; add
flat out vec4 uvAB, uvCD;
flat out vec3 mA, mB, mC, mD;
flat out vec3 aA, aB, aC, aD;
void fetch(uint index, out vec3 uv, out vec3 modulate, out vec3 add) {
  vec4 first = texelFetch(textured, int(index) * 2);
  vec4 second = texelFetch(textured, int(index) * 2 + 1);
  uv = vec3(first.xy, 0.0);
  modulate = vec3(first.zw, second.x);
  add = second.yzw;
}
void main() {
  placeCell();
  uvec4 k = corners();
  vec3 t0, t1, t2, t3, m0, m1, m2, m3, a0, a1, a2, a3;
  fetch(k.x, t0, m0, a0);
  fetch(k.y, t1, m1, a1);
  fetch(k.z, t2, m2, a2);
  fetch(k.w, t3, m3, a3);
  vec3 ta, tb, tc, td;
  bilinearTerms(t0, t1, t2, t3, ta, tb, tc, td);
  uvAB = vec4(ta.xy, tb.xy);
  uvCD = vec4(tc.xy, td.xy);
  bilinearTerms(m0, m1, m2, m3, mA, mB, mC, mD);
  bilinearTerms(a0, a1, a2, a3, aA, aB, aC, aD);
})";

// The bitmap is uploaded bottom row first with GL_LINEAR and no mipmaps, so
// the sampler's (u, v) is the rule's: v up, texel centres at half integers.
constexpr const char* kTexturedFragment = R"(
flat in vec4 uvAB, uvCD;
flat in vec3 mA, mB, mC, mD;
flat in vec3 aA, aB, aC, aD;
uniform sampler2D bitmap;
uniform float period;    // texture-space units the bitmap spans
uniform bool repeatWrap;
void main() {
  vec2 f = cellPosition();
  vec2 uv = blend(uvAB, uvCD, f) / period;
  // Into [0, 1) first, as the CPU does: large coordinates keep their precision.
  if (repeatWrap) uv = uv - floor(uv);
  vec3 texel = textureLod(bitmap, uv, 0.0).rgb;
  color = stored(texel * blend(mA, mB, mC, mD, f) + blend(aA, aB, aC, aD, f));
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
