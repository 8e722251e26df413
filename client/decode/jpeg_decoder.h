#pragma once
// Guarded decoding of received JPEG frames. TurboJPEG 2.1 has no pixel or
// memory limits of its own, so every frame is checked before it is
// decoded: the header must announce the frame's own size (and stay within
// the cap), the image must be baseline, and decoding stops at the first
// warning and after a bounded number of scans.

#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <vector>

#include "decode/jpeg_band_decoder.h"
#include "decode/jpeg_restart_layout.h"
#include "decode/worker_threads.h"

namespace paprsek::client {

/// A JPEG that was refused; what() names what was wrong.
class JpegRejected : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// 4 bytes per pixel, B, G, R, unused: the layout OpenGL uploads fastest.
inline constexpr int kDecodedPixelSize = 4;

/// Bottom up is OpenGL's order: a texture of it needs no flip to draw.
enum class RowOrder { TopDown, BottomUp };

class JpegDecoder {
 public:
  /// `maxDimension` caps width and height whatever the frame header says;
  /// `threads` decode bands at once (0: one per core, at most 4).
  explicit JpegDecoder(int maxDimension = 4096, int threads = 0);
  ~JpegDecoder();
  JpegDecoder(const JpegDecoder&) = delete;
  JpegDecoder& operator=(const JpegDecoder&) = delete;

  /// Reads the header only; throws JpegRejected unless the JPEG is a
  /// baseline width x height image within the cap.
  void check(std::span<const uint8_t> jpeg, int width, int height) const;

  /// check(), then decodes into `out` (width * height * kDecodedPixelSize
  /// bytes, rows in `order`). Throws JpegRejected; `out` may then hold a
  /// partial picture.
  void decode(std::span<const uint8_t> jpeg, int width, int height, std::span<uint8_t> out,
              RowOrder order = RowOrder::TopDown);

  /// Bands the last decode() was cut into (1: decoded whole).
  int lastBands() const { return lastBands_; }

 private:
  void decodeWhole(std::span<const uint8_t> jpeg, int width, int height, std::span<uint8_t> out,
                   RowOrder order);
  void decodeBands(std::span<const uint8_t> jpeg, int bands, std::span<uint8_t> out,
                   RowOrder order);
  int bandsFor(std::span<const uint8_t> jpeg);

  void* handle_;  // one TurboJPEG decompressor, reused (creating one costs ~2 ms)
  int maxDimension_;
  WorkerThreads workers_;
  std::vector<std::unique_ptr<JpegBandDecoder>> bandDecoders_;  // one per thread
  RestartLayout layout_;
  std::vector<uint8_t*> rows_;
  int lastBands_ = 0;
};

}  // namespace paprsek::client
