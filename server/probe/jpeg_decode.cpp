#include "probe/jpeg_decode.h"

#include <turbojpeg.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace paprsek::probe {
namespace {

struct HandleDeleter {
  void operator()(void* h) const { tjDestroy(h); }
};
using Handle = std::unique_ptr<void, HandleDeleter>;

tjhandle threadDecompressor() {
  thread_local Handle handle(tjInitDecompress());
  if (!handle) throw std::runtime_error("TurboJPEG: cannot create a decompressor");
  return handle.get();
}

}  // namespace

bool isBaselineJpeg(std::span<const uint8_t> j) {
  if (j.size() < 4 || j[0] != 0xFF || j[1] != 0xD8) return false;
  size_t i = 2;
  while (i + 4 <= j.size()) {
    if (j[i] != 0xFF) return false;
    uint8_t marker = j[i + 1];
    if (marker == 0xFF) {  // fill byte
      ++i;
      continue;
    }
    if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC)
      return marker == 0xC0;
    size_t length = size_t(j[i + 2]) << 8 | j[i + 3];
    if (length < 2) return false;
    i += 2 + length;
  }
  return false;
}

Image8 decodeFrameJpeg(std::span<const uint8_t> jpeg, int width, int height) {
  tjhandle h = threadDecompressor();
  int w = 0, hgt = 0, subsampling = 0, colorspace = 0;
  if (tjDecompressHeader3(h, jpeg.data(), jpeg.size(), &w, &hgt, &subsampling, &colorspace) != 0)
    throw std::runtime_error(std::string("JPEG header: ") + tjGetErrorStr2(h));
  if (w != width || hgt != height)
    throw std::runtime_error("JPEG is " + std::to_string(w) + "x" + std::to_string(hgt) +
                             ", the frame says " + std::to_string(width) + "x" +
                             std::to_string(height));
  if (!isBaselineJpeg(jpeg)) throw std::runtime_error("JPEG is not baseline");
  Image8 image(w, hgt);
  if (tjDecompress2(h, jpeg.data(), jpeg.size(), image.pixels.data(), w, 0, hgt, TJPF_RGB,
                    TJFLAG_LIMITSCANS | TJFLAG_STOPONWARNING) != 0)
    throw std::runtime_error(std::string("JPEG: ") + tjGetErrorStr2(h));
  return image;
}

}  // namespace paprsek::probe
