#include "decode/jpeg_decoder.h"

#include <turbojpeg.h>

#include <string>

#include "protocol/jpeg_baseline.h"

namespace paprsek::client {
namespace {

std::string sizeText(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

}  // namespace

JpegDecoder::JpegDecoder(int maxDimension)
    : handle_(tjInitDecompress()), maxDimension_(maxDimension) {
  if (!handle_) throw std::runtime_error("TurboJPEG: cannot create a decompressor");
}

JpegDecoder::~JpegDecoder() { tjDestroy(handle_); }

void JpegDecoder::check(std::span<const uint8_t> jpeg, int width, int height) const {
  if (jpeg.empty()) throw JpegRejected("JPEG: empty");
  int w = 0, h = 0, subsampling = 0, colorspace = 0;
  // TurboJPEG takes a non-const pointer but only reads.
  auto* data = const_cast<uint8_t*>(jpeg.data());
  if (tjDecompressHeader3(handle_, data, jpeg.size(), &w, &h, &subsampling, &colorspace) != 0)
    throw JpegRejected(std::string("JPEG header: ") + tjGetErrorStr2(handle_));
  if (w > maxDimension_ || h > maxDimension_)
    throw JpegRejected("JPEG is " + sizeText(w, h) + ", over the cap of " +
                       std::to_string(maxDimension_) + " pixels a side");
  if (w != width || h != height)
    throw JpegRejected("JPEG is " + sizeText(w, h) + ", the frame says " + sizeText(width, height));
  if (!proto::isBaselineJpeg(jpeg))
    throw JpegRejected("JPEG is not baseline (progressive or other)");
}

void JpegDecoder::decode(std::span<const uint8_t> jpeg, int width, int height,
                         std::span<uint8_t> out, RowOrder order) {
  check(jpeg, width, height);
  size_t need = size_t(width) * size_t(height) * kDecodedPixelSize;
  if (out.size() < need)
    throw JpegRejected("JPEG: output buffer of " + std::to_string(out.size()) + " bytes, need " +
                       std::to_string(need));
  auto* data = const_cast<uint8_t*>(jpeg.data());
  int flags = TJFLAG_LIMITSCANS | TJFLAG_STOPONWARNING;
  if (order == RowOrder::BottomUp) flags |= TJFLAG_BOTTOMUP;
  if (tjDecompress2(handle_, data, jpeg.size(), out.data(), width, width * kDecodedPixelSize,
                    height, TJPF_BGRX, flags) != 0)
    throw JpegRejected(std::string("JPEG: ") + tjGetErrorStr2(handle_));
}

}  // namespace paprsek::client
