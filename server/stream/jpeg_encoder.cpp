#include "stream/jpeg_encoder.h"

#include <turbojpeg.h>

#include <stdexcept>
#include <string>

namespace paprsek::stream {
namespace {

class CompressHandle {
 public:
  CompressHandle() : handle_(tjInitCompress()) {}
  ~CompressHandle() {
    if (handle_) tjDestroy(handle_);
  }
  CompressHandle(const CompressHandle&) = delete;
  CompressHandle& operator=(const CompressHandle&) = delete;
  tjhandle get() const { return handle_; }

 private:
  tjhandle handle_;
};

tjhandle threadHandle() {
  thread_local CompressHandle handle;
  if (!handle.get()) throw std::runtime_error("TurboJPEG: cannot create a compressor");
  return handle.get();
}

}  // namespace

void encodeJpeg420(const Image8& image, int quality, std::vector<uint8_t>& out) {
  if (image.width <= 0 || image.height <= 0) throw std::invalid_argument("JPEG: empty image");
  tjhandle handle = threadHandle();
  // Compress straight into `out`, sized for the worst case, so a frame
  // costs no allocation once the buffer has grown.
  unsigned long bound = tjBufSize(image.width, image.height, TJSAMP_420);
  if (bound == static_cast<unsigned long>(-1)) throw std::runtime_error("JPEG: image too large");
  out.resize(bound);
  unsigned char* data = out.data();
  unsigned long size = bound;
  if (tjCompress2(handle, image.pixels.data(), image.width, 0, image.height, TJPF_RGB, &data, &size,
                  TJSAMP_420, quality, TJFLAG_NOREALLOC) != 0)
    throw std::runtime_error(std::string("JPEG: ") + tjGetErrorStr2(handle));
  out.resize(size);
}

}  // namespace paprsek::stream
