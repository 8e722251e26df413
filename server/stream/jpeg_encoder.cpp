#include "stream/jpeg_encoder.h"

#include <algorithm>
#include <new>
#include <stdexcept>
#include <string>

#include "jpeg/jpeg_error.h"

namespace paprsek::stream {
namespace {

/// libjpeg's destination: the caller's vector, grown when full, so a
/// frame costs no allocation once the vector has grown.
struct VectorDestination {
  jpeg_destination_mgr manager{};  // first: libjpeg hands back its address
  std::vector<uint8_t>* out = nullptr;

  static VectorDestination& of(j_compress_ptr c) {
    return *reinterpret_cast<VectorDestination*>(c->dest);
  }
  static void start(j_compress_ptr c) {
    VectorDestination& d = of(c);
    grow(c, std::max<size_t>(d.out->capacity(), 65536));  // last frame's storage
    d.manager.next_output_byte = d.out->data();
    d.manager.free_in_buffer = d.out->size();
  }
  static boolean full(j_compress_ptr c) {  // the whole buffer is used
    VectorDestination& d = of(c);
    const size_t used = d.out->size();
    grow(c, used * 2);
    d.manager.next_output_byte = d.out->data() + used;
    d.manager.free_in_buffer = d.out->size() - used;
    return TRUE;
  }
  static void finish(j_compress_ptr c) {
    VectorDestination& d = of(c);
    d.out->resize(d.out->size() - d.manager.free_in_buffer);
  }
  static void grow(j_compress_ptr c, size_t size) {
    bool grown = true;
    try {
      of(c).out->resize(size);
    } catch (const std::bad_alloc&) {
      grown = false;  // leave the handler before libjpeg's error jumps away
    }
    if (!grown) jpeg::failOutOfMemory(*reinterpret_cast<j_common_ptr>(c));
  }
};

class Compressor {
 public:
  Compressor() {
    jpeg::install(trap_, *reinterpret_cast<j_common_ptr>(&cinfo_));
    jpeg_create_compress(&cinfo_);
    destination_.manager.init_destination = VectorDestination::start;
    destination_.manager.empty_output_buffer = VectorDestination::full;
    destination_.manager.term_destination = VectorDestination::finish;
    cinfo_.dest = &destination_.manager;
  }
  ~Compressor() { jpeg_destroy_compress(&cinfo_); }
  Compressor(const Compressor&) = delete;
  Compressor& operator=(const Compressor&) = delete;

  /// False, with why(), when libjpeg failed. No C++ object with a
  /// destructor lives in this frame: libjpeg's errors longjmp into it.
  bool encode(const Image8& image, int quality, std::vector<uint8_t>& out) {
    destination_.out = &out;
    if (setjmp(trap_.jump)) {
      jpeg_abort_compress(&cinfo_);
      return false;
    }
    configure(image.width, image.height, quality);
    jpeg_start_compress(&cinfo_, TRUE);
    const size_t stride = size_t(image.width) * 3;
    while (cinfo_.next_scanline < cinfo_.image_height) {
      // libjpeg takes non-const rows but only reads them.
      auto* row = const_cast<JSAMPLE*>(image.pixels.data() + cinfo_.next_scanline * stride);
      jpeg_write_scanlines(&cinfo_, &row, 1);
    }
    jpeg_finish_compress(&cinfo_);
    return true;
  }
  const char* why() const { return trap_.message; }

 private:
  void configure(int width, int height, int quality) {
    cinfo_.image_width = JDIMENSION(width);
    cinfo_.image_height = JDIMENSION(height);
    cinfo_.input_components = 3;
    cinfo_.in_color_space = JCS_RGB;
    jpeg_set_defaults(&cinfo_);
    jpeg_set_colorspace(&cinfo_, JCS_YCbCr);
    jpeg_set_quality(&cinfo_, quality, TRUE);
    cinfo_.comp_info[0].h_samp_factor = cinfo_.comp_info[0].v_samp_factor = 2;  // 4:2:0
    for (int c = 1; c < 3; ++c)
      cinfo_.comp_info[c].h_samp_factor = cinfo_.comp_info[c].v_samp_factor = 1;
    // TurboJPEG's choice, so the coefficients are the ones it made: the
    // fast DCT, the accurate one at the qualities where it shows.
    cinfo_.dct_method = quality >= 96 ? JDCT_ISLOW : JDCT_IFAST;
    cinfo_.restart_in_rows = 1;  // 2 or 3 bytes a row of MCUs, so bands decode apart
  }

  jpeg::ErrorTrap trap_;
  jpeg_compress_struct cinfo_{};
  VectorDestination destination_;
};

}  // namespace

void encodeJpeg420(const Image8& image, int quality, std::vector<uint8_t>& out) {
  if (image.width <= 0 || image.height <= 0) throw std::invalid_argument("JPEG: empty image");
  if (image.width > JPEG_MAX_DIMENSION || image.height > JPEG_MAX_DIMENSION)
    throw std::runtime_error("JPEG: image too large");
  thread_local Compressor compressor;
  if (!compressor.encode(image, quality, out))
    throw std::runtime_error(std::string("JPEG: ") + compressor.why());
}

}  // namespace paprsek::stream
