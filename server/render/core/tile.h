#pragma once
// The image is rendered in square tiles, the unit of work of the threads.

#include <algorithm>
#include <cstddef>

namespace paprsek {

inline constexpr int kTileSize = 16;

struct TileRect {
  int x0, y0, x1, y1;  // [x0, x1) x [y0, y1)
};

inline size_t tileCount(int width, int height) {
  return size_t((width + kTileSize - 1) / kTileSize) * size_t((height + kTileSize - 1) / kTileSize);
}

inline TileRect tileRect(size_t index, int width, int height) {
  int tilesX = (width + kTileSize - 1) / kTileSize;
  int tx = int(index % size_t(tilesX)), ty = int(index / size_t(tilesX));
  int x0 = tx * kTileSize, y0 = ty * kTileSize;
  return {x0, y0, std::min(x0 + kTileSize, width), std::min(y0 + kTileSize, height)};
}

}  // namespace paprsek
