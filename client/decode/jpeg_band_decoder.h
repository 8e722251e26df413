#pragma once
// Decodes one band of a restart-cut JPEG (jpeg_restart_layout.h) with
// libjpeg, row by row: rows the band is responsible for go to the picture,
// the band's context rows (one interval above and below, decoded so that
// the chroma upsampling at its edges sees the same neighbours as in a
// decode of the whole picture) go to a scratch row.

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace paprsek::client {

class JpegBandDecoder {
 public:
  JpegBandDecoder();
  ~JpegBandDecoder();
  JpegBandDecoder(const JpegBandDecoder&) = delete;
  JpegBandDecoder& operator=(const JpegBandDecoder&) = delete;

  /// Decodes `band`, `width` pixels wide, whose first pixel row is the
  /// picture's row `bandTop`, into `rows[r]` for the picture rows r in
  /// [keepTop, keepEnd) (4 bytes a pixel: B, G, R, 255). False, with
  /// why(), when libjpeg refused it; why() is empty after a success.
  bool decode(std::span<const uint8_t> band, int width, int bandTop, int keepTop, int keepEnd,
              std::span<uint8_t* const> rows);
  const std::string& why() const { return why_; }
  /// Records a failure around the decode (no memory for the band).
  void fail(std::string why) { why_ = std::move(why); }

  std::vector<uint8_t> bandBytes;  // where the caller cuts the band, reused

 private:
  struct Libjpeg;
  std::unique_ptr<Libjpeg> jpeg_;
  std::vector<uint8_t> scratch_;
  std::string why_;
};

}  // namespace paprsek::client
