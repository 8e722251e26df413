#include "decode/jpeg_band_decoder.h"

#include <jerror.h>

#include "jpeg/jpeg_error.h"

namespace paprsek::client {

struct JpegBandDecoder::Libjpeg {
  jpeg::ErrorTrap trap;
  jpeg_decompress_struct cinfo{};
  JSAMPROW rowPointers[16] = {};  // one call's rows (libjpeg gives at most 16 at once)

  Libjpeg() {
    jpeg::install(trap, *reinterpret_cast<j_common_ptr>(&cinfo));
    jpeg_create_decompress(&cinfo);
  }
  ~Libjpeg() { jpeg_destroy_decompress(&cinfo); }

  /// No C++ object with a destructor lives in this frame: libjpeg's errors
  /// longjmp into it.
  bool run(std::span<const uint8_t> band, int bandTop, int keepTop, int keepEnd,
           std::span<uint8_t* const> rows, std::vector<uint8_t>& scratch) {
    if (setjmp(trap.jump)) {
      jpeg_abort_decompress(&cinfo);
      return false;
    }
    jpeg_mem_src(&cinfo, band.data(), static_cast<unsigned long>(band.size()));
    jpeg_read_header(&cinfo, TRUE);
    cinfo.out_color_space = JCS_EXT_BGRX;  // what TurboJPEG's TJPF_BGRX asks for
    jpeg_start_decompress(&cinfo);
    if (size_t(cinfo.output_width) * 4 > scratch.size()) ERREXIT(&cinfo, JERR_WIDTH_OVERFLOW);
    while (cinfo.output_scanline < cinfo.output_height) {
      for (int k = 0; k < 16; ++k) {
        const int r = bandTop + int(cinfo.output_scanline) + k;
        rowPointers[k] = r >= keepTop && r < keepEnd ? rows[size_t(r)] : scratch.data();
      }
      jpeg_read_scanlines(&cinfo, rowPointers, 16);
    }
    jpeg_finish_decompress(&cinfo);
    return true;
  }
};

JpegBandDecoder::JpegBandDecoder() : jpeg_(std::make_unique<Libjpeg>()) {}
JpegBandDecoder::~JpegBandDecoder() = default;

bool JpegBandDecoder::decode(std::span<const uint8_t> band, int width, int bandTop, int keepTop,
                             int keepEnd, std::span<uint8_t* const> rows) {
  scratch_.resize(size_t(width) * 4);
  why_.clear();
  if (jpeg_->run(band, bandTop, keepTop, keepEnd, rows, scratch_)) return true;
  why_ = jpeg_->trap.message;
  return false;
}

}  // namespace paprsek::client
