#pragma once
// The grid view's GLSL: the reconstruction rule of common/grid/reconstruct.h
// on the GPU, a program per fill. No vertex attributes: vertex 4c + k is
// corner k of cell c, whose record (grid_draw_list.h) and samples the
// vertex stage reads from texture buffers; its quad covers exactly the
// cell's pixels; the fragment stage finds the pixel centre from
// gl_FragCoord and blends the corners there, as the CPU does.

#include <string>

namespace paprsek::client::shaders {

struct ProgramSource {
  std::string vertex, fragment;
};

ProgramSource interpolatedCells();
ProgramSource cornerCells();
ProgramSource texturedCells();  // of one texture
/// The grid overlay's rectangles, in displayed-frame pixels.
ProgramSource outlines();

}  // namespace paprsek::client::shaders
