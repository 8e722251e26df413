#include "render/subsample/grid_export.h"

#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "grid/grid_codec.h"
#include "grid/reconstruct.h"
#include "render/texture/image_io.h"

namespace paprsek {
namespace {

namespace fs = std::filesystem;

void writeBytes(const fs::path& path, const std::vector<uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
}

std::vector<uint8_t> readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

fs::path texturePath(const fs::path& dir, size_t id) {
  return dir / ("texture-" + std::to_string(id) + ".bin");
}

}  // namespace

void saveGridFiles(const fs::path& dir, const grid::GridFrame& grid,
                   const std::vector<grid::TextureBitmap>& textures) {
  fs::create_directories(dir);
  const std::vector<uint8_t> encoded = grid::encodeGrid(grid);
  writeBytes(dir / "grid.bin", encoded);
  for (size_t id = 0; id < textures.size(); ++id)
    writeBytes(texturePath(dir, id), grid::encodeTextureBitmap(textures[id]));
  // The expected image comes from the decoded files, as every receiver's does.
  const grid::BitmapTextures source(textures);
  Image8 image(grid.width, grid.height);
  grid::reconstruct(grid::decodeGrid(encoded), &source, image.pixels);
  writePng(dir / "expected.png", image);
}

GridFiles loadGridFiles(const fs::path& dir) {
  GridFiles files;
  const fs::path gridPath = dir / "grid.bin";
  try {
    files.grid = grid::decodeGrid(readBytes(gridPath));
  } catch (const grid::GridCodecError& e) {
    throw std::runtime_error(gridPath.string() + ": " + e.what());
  }
  for (size_t id = 0; fs::exists(texturePath(dir, id)); ++id) {
    try {
      files.textures.push_back(grid::decodeTextureBitmap(readBytes(texturePath(dir, id))));
    } catch (const grid::GridCodecError& e) {
      throw std::runtime_error(texturePath(dir, id).string() + ": " + e.what());
    }
  }
  return files;
}

}  // namespace paprsek
