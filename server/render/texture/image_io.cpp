#include "render/texture/image_io.h"

#include <png.h>
#include <turbojpeg.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>

namespace paprsek {
namespace {

// Texture limits (DEBIAN-NOTES: TurboJPEG 2.x has no limits of its own).
constexpr int kMaxSide = 16384;
constexpr uint64_t kMaxPixels = 64ull << 20;
constexpr uintmax_t kMaxFileBytes = 512ull << 20;

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& why) {
  throw std::runtime_error(path.string() + ": " + why);
}

void checkSize(const std::filesystem::path& path, uint64_t w, uint64_t h) {
  if (w == 0 || h == 0) fail(path, "image has no pixels");
  if (w > kMaxSide || h > kMaxSide || w * h > kMaxPixels)
    fail(path, "image too large (" + std::to_string(w) + "x" + std::to_string(h) + ")");
}

void checkImage(const std::string& what, const Image8& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != size_t(image.width) * size_t(image.height) * 3)
    throw std::runtime_error(what + ": invalid image (" + std::to_string(image.width) + "x" +
                             std::to_string(image.height) + ")");
}

std::vector<uint8_t> readFile(const std::filesystem::path& path) {
  std::error_code ec;
  uintmax_t size = std::filesystem::file_size(path, ec);
  std::ifstream in(path, std::ios::binary);
  if (ec || !in) fail(path, "cannot open file");
  if (size > kMaxFileBytes) fail(path, "file too large (" + std::to_string(size) + " bytes)");
  std::vector<uint8_t> bytes(size);
  if (!in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(size)))
    fail(path, "cannot read file");
  return bytes;
}

void writeFile(const std::filesystem::path& path, const std::vector<uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) fail(path, "cannot open file for writing");
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  out.close();
  if (!out) fail(path, "cannot write file");
}

// ---- PNG ------------------------------------------------------------------
// libpng reports errors by longjmp, which must not cross C++ frames that own
// resources: each setjmp below sits in a function whose locals are trivial,
// and the structs and buffers are owned by its caller.

struct PngContext {
  const uint8_t* data = nullptr;  // reading: the whole file
  size_t size = 0, pos = 0;
  std::vector<uint8_t>* out = nullptr;  // writing
  char message[256] = {};
};

PngContext& context(png_structp png) { return *static_cast<PngContext*>(png_get_error_ptr(png)); }

void onPngError(png_structp png, png_const_charp message) {
  std::snprintf(context(png).message, sizeof context(png).message, "%s", message);
  png_longjmp(png, 1);
}

void onPngWarning(png_structp, png_const_charp) {}  // ignored, like benign errors

void readPngBytes(png_structp png, png_bytep dst, size_t n) {
  PngContext& c = context(png);
  if (n > c.size - c.pos) png_error(png, "unexpected end of file");
  std::memcpy(dst, c.data + c.pos, n);
  c.pos += n;
}

void writePngBytes(png_structp png, png_bytep src, size_t n) {
  PngContext& c = context(png);
  bool stored = true;
  try {
    c.out->insert(c.out->end(), src, src + n);
  } catch (const std::bad_alloc&) {
    stored = false;  // longjmp only once the handler has finished
  }
  if (!stored) png_error(png, "out of memory");
}

// Owns a libpng read or write struct and its info struct.
class PngStruct {
 public:
  enum class Mode { Read, Write };
  PngStruct(Mode mode, PngContext* c) : mode_(mode) {
    png_ = mode == Mode::Read
               ? png_create_read_struct(PNG_LIBPNG_VER_STRING, c, onPngError, onPngWarning)
               : png_create_write_struct(PNG_LIBPNG_VER_STRING, c, onPngError, onPngWarning);
    if (png_) info_ = png_create_info_struct(png_);
    if (!info_) {
      destroy();
      throw std::bad_alloc();
    }
  }
  ~PngStruct() { destroy(); }
  PngStruct(const PngStruct&) = delete;
  PngStruct& operator=(const PngStruct&) = delete;
  png_structp png() const { return png_; }
  png_infop info() const { return info_; }

 private:
  void destroy() {
    if (mode_ == Mode::Read)
      png_destroy_read_struct(&png_, &info_, nullptr);
    else
      png_destroy_write_struct(&png_, &info_);
  }
  Mode mode_;
  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
};

// Reads the header and sets the conversions to RGB8; false on a libpng error.
bool readPngHeader(const PngStruct& s, png_uint_32* w, png_uint_32* h, int* passes) {
  if (setjmp(png_jmpbuf(s.png()))) return false;
  png_structp png = s.png();
  png_set_read_fn(png, png_get_error_ptr(png), readPngBytes);
  png_read_info(png, s.info());
  int depth = 0, type = 0;
  png_get_IHDR(png, s.info(), w, h, &depth, &type, nullptr, nullptr, nullptr);
  if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (type == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (depth == 16) png_set_scale_16(png);
  png_set_strip_alpha(png);  // also the alpha that expanding a tRNS chunk adds
  if (!(type & PNG_COLOR_MASK_COLOR)) png_set_gray_to_rgb(png);
  *passes = png_set_interlace_handling(png);
  png_read_update_info(png, s.info());
  if (png_get_rowbytes(png, s.info()) != size_t(*w) * 3) png_error(png, "unsupported format");
  return true;
}

// Reads the pixels, every interlace pass, into an image of the header's size.
bool readPngPixels(const PngStruct& s, int passes, Image8* image) {
  if (setjmp(png_jmpbuf(s.png()))) return false;
  for (int pass = 0; pass < passes; ++pass)
    for (int y = 0; y < image->height; ++y) png_read_row(s.png(), image->at(0, y), nullptr);
  png_read_end(s.png(), nullptr);
  return true;
}

Image8 decodePng(const std::filesystem::path& path, const std::vector<uint8_t>& file) {
  PngContext c;
  c.data = file.data();
  c.size = file.size();
  PngStruct s(PngStruct::Mode::Read, &c);
  png_uint_32 w = 0, h = 0;
  int passes = 1;
  if (!readPngHeader(s, &w, &h, &passes)) fail(path, std::string("corrupt PNG: ") + c.message);
  checkSize(path, w, h);
  Image8 image(static_cast<int>(w), static_cast<int>(h));
  if (!readPngPixels(s, passes, &image)) fail(path, std::string("corrupt PNG: ") + c.message);
  return image;
}

bool encodePng(const PngStruct& s, const Image8& image) {
  if (setjmp(png_jmpbuf(s.png()))) return false;
  png_structp png = s.png();
  png_set_write_fn(png, png_get_error_ptr(png), writePngBytes, nullptr);
  png_set_IHDR(png, s.info(), png_uint_32(image.width), png_uint_32(image.height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, s.info());
  for (int y = 0; y < image.height; ++y) png_write_row(png, image.at(0, y));
  png_write_end(png, nullptr);
  return true;
}

// ---- JPEG -----------------------------------------------------------------

struct TjDestroy {
  void operator()(void* handle) const { tjDestroy(handle); }
};
using TjHandle = std::unique_ptr<void, TjDestroy>;

struct TjFree {
  void operator()(unsigned char* buffer) const { tjFree(buffer); }
};

Image8 decodeJpeg(const std::filesystem::path& path, const std::vector<uint8_t>& file) {
  TjHandle tj(tjInitDecompress());
  if (!tj) fail(path, std::string("cannot start JPEG decoder: ") + tjGetErrorStr2(nullptr));
  int w = 0, h = 0, subsamp = 0, colorspace = 0;
  if (tjDecompressHeader3(tj.get(), file.data(), file.size(), &w, &h, &subsamp, &colorspace) != 0)
    fail(path, std::string("corrupt JPEG: ") + tjGetErrorStr2(tj.get()));
  // A stream of tables only (or cut before its frame header) decodes as 0x0.
  if (w <= 0 || h <= 0) fail(path, "corrupt JPEG: no frame header");
  checkSize(path, uint64_t(w), uint64_t(h));
  if (colorspace == TJCS_CMYK || colorspace == TJCS_YCCK) fail(path, "unsupported JPEG: CMYK");
  Image8 image(w, h);
  // Warnings (e.g. a truncated scan) are errors: a texture is whole or rejected.
  if (tjDecompress2(tj.get(), file.data(), file.size(), image.pixels.data(), w, 0, h, TJPF_RGB,
                    TJFLAG_STOPONWARNING | TJFLAG_LIMITSCANS) != 0)
    fail(path, std::string("corrupt JPEG: ") + tjGetErrorStr2(tj.get()));
  return image;
}

bool isPng(const std::vector<uint8_t>& file) {
  return file.size() >= 8 && png_sig_cmp(file.data(), 0, 8) == 0;
}

bool isJpeg(const std::vector<uint8_t>& file) {
  return file.size() >= 2 && file[0] == 0xFF && file[1] == 0xD8;
}

}  // namespace

Image8 readImage(const std::filesystem::path& path) {
  std::vector<uint8_t> file = readFile(path);
  if (isPng(file)) return decodePng(path, file);
  if (isJpeg(file)) return decodeJpeg(path, file);
  fail(path, "not a PNG or JPEG image");
}

void writePng(const std::filesystem::path& path, const Image8& image) {
  checkImage(path.string(), image);
  std::vector<uint8_t> bytes;
  PngContext c;
  c.out = &bytes;
  {
    PngStruct s(PngStruct::Mode::Write, &c);
    if (!encodePng(s, image)) fail(path, std::string("cannot encode PNG: ") + c.message);
  }
  writeFile(path, bytes);
}

std::vector<uint8_t> encodeJpeg(const Image8& image, int quality) {
  checkImage("JPEG encoder", image);
  if (quality < 1 || quality > 100)
    throw std::runtime_error("JPEG encoder: quality must be 1..100, got " +
                             std::to_string(quality));
  TjHandle tj(tjInitCompress());
  if (!tj) throw std::runtime_error(std::string("JPEG encoder: ") + tjGetErrorStr2(nullptr));
  unsigned char* raw = nullptr;
  unsigned long size = 0;
  int rc = tjCompress2(tj.get(), image.pixels.data(), image.width, 0, image.height, TJPF_RGB, &raw,
                       &size, TJSAMP_420, quality, 0);
  std::unique_ptr<unsigned char, TjFree> owned(raw);
  if (rc != 0) throw std::runtime_error(std::string("JPEG encoder: ") + tjGetErrorStr2(tj.get()));
  return {raw, raw + size};
}

void writeJpeg(const std::filesystem::path& path, const Image8& image, int quality) {
  std::vector<uint8_t> bytes;
  try {
    bytes = encodeJpeg(image, quality);
  } catch (const std::runtime_error& e) {
    fail(path, e.what());
  }
  writeFile(path, bytes);
}

}  // namespace paprsek
