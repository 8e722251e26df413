#include "probe/jpeg_decode.h"

#include <turbojpeg.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "protocol/jpeg_baseline.h"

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

Image8 decodeFrameJpeg(std::span<const uint8_t> jpeg, int width, int height) {
  tjhandle h = threadDecompressor();
  int w = 0, hgt = 0, subsampling = 0, colorspace = 0;
  if (tjDecompressHeader3(h, jpeg.data(), jpeg.size(), &w, &hgt, &subsampling, &colorspace) != 0)
    throw std::runtime_error(std::string("JPEG header: ") + tjGetErrorStr2(h));
  if (w != width || hgt != height)
    throw std::runtime_error("JPEG is " + std::to_string(w) + "x" + std::to_string(hgt) +
                             ", the frame says " + std::to_string(width) + "x" +
                             std::to_string(height));
  if (!proto::isBaselineJpeg(jpeg)) throw std::runtime_error("JPEG is not baseline");
  Image8 image(w, hgt);
  if (tjDecompress2(h, jpeg.data(), jpeg.size(), image.pixels.data(), w, 0, hgt, TJPF_RGB,
                    TJFLAG_LIMITSCANS | TJFLAG_STOPONWARNING) != 0)
    throw std::runtime_error(std::string("JPEG: ") + tjGetErrorStr2(h));
  return image;
}

}  // namespace paprsek::probe
