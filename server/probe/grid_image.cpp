#include "probe/grid_image.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "grid/grid_codec.h"

namespace paprsek::probe {
namespace {

std::string size(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

void checkFits(const grid::GridFrame& g, const proto::FrameInfo& info) {
  int s = g.scale;
  if (s < 1 || g.width != (info.width + s - 1) / s || g.height != (info.height + s - 1) / s)
    throw std::runtime_error("GridFrame " + std::to_string(info.number) + ": a grid of " +
                             size(g.width, g.height) + " pixels at scale " + std::to_string(s) +
                             " for a frame of " + size(info.width, info.height));
}

/// Displayed pixel (x, y) is traced pixel (x / scale, y / scale).
Image8 upscale(const std::vector<uint8_t>& traced, int tracedWidth, int scale, int width,
               int height) {
  Image8 out(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      std::copy_n(&traced[(size_t(y / scale) * size_t(tracedWidth) + size_t(x / scale)) * 3], 3,
                  out.at(x, y));
  return out;
}

}  // namespace

Image8 reconstructGridFrame(std::span<const uint8_t> bytes, const proto::FrameInfo& info,
                            const grid::TextureSource* textures) {
  try {
    grid::GridFrame g = grid::decodeGrid(bytes);
    checkFits(g, info);
    std::vector<uint8_t> traced;
    grid::reconstruct(g, textures, traced);
    if (g.scale == 1) {
      Image8 out(g.width, g.height);
      out.pixels = std::move(traced);
      return out;
    }
    return upscale(traced, g.width, g.scale, info.width, info.height);
  } catch (const grid::GridCodecError& e) {
    throw std::runtime_error("GridFrame " + std::to_string(info.number) + ": " + e.what());
  } catch (const std::logic_error& e) {  // invalid_argument, out_of_range: textures
    throw std::runtime_error("GridFrame " + std::to_string(info.number) + ": " + e.what());
  }
}

}  // namespace paprsek::probe
