#pragma once
// The grid view's GLSL: the reconstruction rule of common/grid/reconstruct.h
// on the GPU, a program per fill. No vertex attributes: cell c is vertices
// 4c .. 4c + 3, the corners of its quad; the vertex stage reads the cell's
// record (grid_draw_list.h) and samples from texture buffers and gives each
// corner the terms of the cell's blends there; the fragment stage blends
// the corners at the pixel centre, as the CPU does to within a rounding.

#include <string>

namespace paprsek::client::shaders {

struct ProgramSource {
  std::string vertex, fragment;
};

ProgramSource interpolatedCells();
ProgramSource cornerCells();
ProgramSource bitmapCells();   // of one bitmap texture
ProgramSource checkerCells();  // of one checker
/// The grid overlay's rectangles, in displayed-frame pixels.
ProgramSource outlines();

}  // namespace paprsek::client::shaders
