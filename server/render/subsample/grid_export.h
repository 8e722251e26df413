#pragma once
// A rendered grid as files, the form of the shared reference vectors in
// tests/data/grid/ that the renderer, the probe and the client all check:
//   grid.bin         the grid's wire form (grid_codec.h)
//   texture-<id>.bin each texture's bitmap in its wire form (texture_bitmap.h)
//   expected.png     the grid reconstructed by the rule from those two

#include <filesystem>
#include <vector>

#include "grid/grid_frame.h"
#include "grid/texture_bitmap.h"

namespace paprsek {

struct GridFiles {
  grid::GridFrame grid;
  std::vector<grid::TextureBitmap> textures;
};

/// Writes the three kinds of file into `dir` (created if missing); throws
/// std::runtime_error naming the file that could not be written.
void saveGridFiles(const std::filesystem::path& dir, const grid::GridFrame& grid,
                   const std::vector<grid::TextureBitmap>& textures);

/// Reads grid.bin and texture-0.bin, texture-1.bin, ... up to the first
/// missing one; throws naming the file and what is wrong with it.
GridFiles loadGridFiles(const std::filesystem::path& dir);

}  // namespace paprsek
