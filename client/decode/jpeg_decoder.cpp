#include "decode/jpeg_decoder.h"

#include <turbojpeg.h>

#include <algorithm>
#include <string>
#include <thread>

#include "protocol/jpeg_baseline.h"

namespace paprsek::client {
namespace {

std::string sizeText(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

int threadsToUse(int asked) {
  if (asked > 0) return asked;
  return std::clamp(int(std::thread::hardware_concurrency()), 1, 4);
}

// A band owns at least this many restart intervals: each band decodes one
// more above and below it than it keeps, and thin bands would mostly
// decode those.
constexpr size_t kMinIntervalsPerBand = 4;

}  // namespace

JpegDecoder::JpegDecoder(int maxDimension, int threads)
    : handle_(tjInitDecompress()),
      maxDimension_(maxDimension),
      workers_(threadsToUse(threads) - 1) {
  if (!handle_) throw std::runtime_error("TurboJPEG: cannot create a decompressor");
  for (int i = 0; i <= workers_.helpers(); ++i)
    bandDecoders_.push_back(std::make_unique<JpegBandDecoder>());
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
  const int bands = bandsFor(jpeg);
  lastBands_ = bands;
  if (bands > 1) return decodeBands(jpeg, bands, out, order);
  decodeWhole(jpeg, width, height, out, order);
}

int JpegDecoder::bandsFor(std::span<const uint8_t> jpeg) {
  if (workers_.helpers() == 0 || !findRestartLayout(jpeg, layout_)) return 1;
  return int(
      std::min(size_t(workers_.helpers() + 1), layout_.intervals.size() / kMinIntervalsPerBand));
}

void JpegDecoder::decodeWhole(std::span<const uint8_t> jpeg, int width, int height,
                              std::span<uint8_t> out, RowOrder order) {
  auto* data = const_cast<uint8_t*>(jpeg.data());
  int flags = TJFLAG_LIMITSCANS | TJFLAG_STOPONWARNING;
  if (order == RowOrder::BottomUp) flags |= TJFLAG_BOTTOMUP;
  if (tjDecompress2(handle_, data, jpeg.size(), out.data(), width, width * kDecodedPixelSize,
                    height, TJPF_BGRX, flags) != 0)
    throw JpegRejected(std::string("JPEG: ") + tjGetErrorStr2(handle_));
}

void JpegDecoder::decodeBands(std::span<const uint8_t> jpeg, int bands, std::span<uint8_t> out,
                              RowOrder order) {
  const RestartLayout& l = layout_;
  const size_t stride = size_t(l.width) * kDecodedPixelSize;
  rows_.resize(size_t(l.height));
  for (int r = 0; r < l.height; ++r)
    rows_[size_t(r)] =
        out.data() + stride * size_t(order == RowOrder::TopDown ? r : l.height - 1 - r);
  const size_t n = l.intervals.size();
  auto band = [&](int b) {
    const size_t keepFirst = n * size_t(b) / size_t(bands),
                 keepLast = n * size_t(b + 1) / size_t(bands);
    const size_t first = keepFirst == 0 ? 0 : keepFirst - 1, last = std::min(n, keepLast + 1);
    JpegBandDecoder& decoder = *bandDecoders_[size_t(b)];
    try {  // a part must not throw: it may run on a helper thread
      cutBand(jpeg, l, first, last, decoder.bandBytes);
      decoder.decode(decoder.bandBytes, l.width, l.rowOf(first), l.rowOf(keepFirst),
                     l.rowOf(keepLast), rows_);
    } catch (const std::exception& e) {
      decoder.fail(e.what());
    }
  };
  workers_.run(bands, band);
  for (int b = 0; b < bands; ++b)
    if (const std::string& why = bandDecoders_[size_t(b)]->why(); !why.empty())
      throw JpegRejected("JPEG: " + why);
}

}  // namespace paprsek::client
