#include "view/screenshot.h"

#include <epoxy/gl.h>
#include <png.h>

#include <cstring>
#include <stdexcept>
#include <string>

namespace paprsek::client {

Pixels readFramebuffer(int width, int height, StoredRows stored) {
  Pixels p{width, height, std::vector<uint8_t>(size_t(width) * size_t(height) * 3)};
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, p.rgb.data());
  if (stored == StoredRows::TopDown) return p;
  // OpenGL's rows run bottom to top.
  size_t row = size_t(width) * 3;
  std::vector<uint8_t> swap(row);
  for (int y = 0; y < height / 2; ++y) {
    uint8_t* a = p.rgb.data() + size_t(y) * row;
    uint8_t* b = p.rgb.data() + size_t(height - 1 - y) * row;
    std::memcpy(swap.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, swap.data(), row);
  }
  return p;
}

void savePng(const std::filesystem::path& path, const Pixels& pixels) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = png_uint_32(pixels.width);
  image.height = png_uint_32(pixels.height);
  image.format = PNG_FORMAT_RGB;
  if (!png_image_write_to_file(&image, path.c_str(), 0, pixels.rgb.data(), 0, nullptr))
    throw std::runtime_error("screenshot: cannot write " + path.string() + ": " + image.message);
}

}  // namespace paprsek::client
