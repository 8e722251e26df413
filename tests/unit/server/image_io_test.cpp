#include "render/texture/image_io.h"

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>

#include <unistd.h>

namespace paprsek {
namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<uint8_t>;

// ---- A minimal PNG writer, independent of libpng: stored (uncompressed)
// deflate blocks, so the tests can build any colour type, depth or defect.

uint32_t crc32(const uint8_t* p, size_t n, uint32_t crc = 0) {
  crc = ~crc;
  for (size_t i = 0; i < n; ++i) {
    crc ^= p[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

void putBE32(Bytes& out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(uint8_t(v >> shift));
}

void putChunk(Bytes& out, const char* type, const Bytes& data) {
  putBE32(out, uint32_t(data.size()));
  size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  putBE32(out, crc32(&out[start], out.size() - start));
}

Bytes zlibStored(const Bytes& raw) {
  Bytes z = {0x78, 0x01};
  size_t pos = 0;
  do {
    size_t n = std::min<size_t>(raw.size() - pos, 65535);
    z.push_back(pos + n == raw.size() ? 1 : 0);
    z.insert(z.end(), {uint8_t(n), uint8_t(n >> 8), uint8_t(~n), uint8_t(~n >> 8)});
    z.insert(z.end(), raw.begin() + long(pos), raw.begin() + long(pos + n));
    pos += n;
  } while (pos < raw.size());
  uint32_t a = 1, b = 0;
  for (uint8_t c : raw) a = (a + c) % 65521, b = (b + a) % 65521;
  putBE32(z, (b << 16) | a);
  return z;
}

struct RawPng {
  uint32_t width = 1, height = 1;
  uint8_t depth = 8, colorType = 2, interlace = 0;
  std::vector<std::pair<std::string, Bytes>> extraChunks;  // between IHDR and IDAT
  std::vector<Bytes> scanlines;                            // without filter bytes

  Bytes build() const {
    Bytes out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    Bytes ihdr;
    putBE32(ihdr, width);
    putBE32(ihdr, height);
    ihdr.insert(ihdr.end(), {depth, colorType, 0, 0, interlace});
    putChunk(out, "IHDR", ihdr);
    for (const auto& [type, data] : extraChunks) putChunk(out, type.c_str(), data);
    Bytes raw;
    for (const Bytes& line : scanlines) {
      raw.push_back(0);  // filter: none
      raw.insert(raw.end(), line.begin(), line.end());
    }
    putChunk(out, "IDAT", zlibStored(raw));
    putChunk(out, "IEND", {});
    return out;
  }
};

Image8 gradientImage(int w, int h) {
  Image8 image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t* p = image.at(x, y);
      p[0] = uint8_t(x * 255 / (w - 1));
      p[1] = uint8_t(y * 255 / (h - 1));
      p[2] = uint8_t((x + y) * 255 / (w + h - 2));
    }
  return image;
}

class ImageIo : public ::testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<int> counter{0};
    dir_ = fs::temp_directory_path() /
           ("paprsek-image-io-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const Bytes& bytes) {
    fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    return path;
  }
  Bytes read(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  // The pixels of `bytes` stored as a file and read back.
  Bytes decode(const std::string& name, const Bytes& bytes) {
    return readImage(write(name, bytes)).pixels;
  }
  // The message readImage throws, or "" if it succeeded.
  static std::string readError(const fs::path& path) {
    try {
      readImage(path);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }
  static bool startsWith(const std::string& s, const std::string& prefix) {
    return s.rfind(prefix, 0) == 0;
  }

  fs::path dir_;
};

TEST_F(ImageIo, PngRoundTripIsExact) {
  Image8 image(13, 7);
  for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = uint8_t(i * 37 + i / 5);
  fs::path path = dir_ / "round.png";
  writePng(path, image);
  Image8 back = readImage(path);
  EXPECT_EQ(back.width, 13);
  EXPECT_EQ(back.height, 7);
  EXPECT_EQ(back.pixels, image.pixels);
}

TEST_F(ImageIo, JpegRoundTripIsClose) {
  Image8 image = gradientImage(64, 48);
  fs::path path = dir_ / "round.jpg";
  writeJpeg(path, image, 90);
  Image8 back = readImage(path);
  ASSERT_EQ(back.width, 64);
  ASSERT_EQ(back.height, 48);
  double error = 0;
  for (size_t i = 0; i < image.pixels.size(); ++i)
    error += std::abs(int(back.pixels[i]) - int(image.pixels[i]));
  EXPECT_LT(error / double(image.pixels.size()), 3.0);
}

TEST_F(ImageIo, EncodedJpegIsBaselineAndDetectedByContent) {
  Bytes jpeg = encodeJpeg(gradientImage(16, 16), 80);
  ASSERT_GE(jpeg.size(), 4u);
  EXPECT_EQ(jpeg[0], 0xFF);
  EXPECT_EQ(jpeg[1], 0xD8);
  bool baseline = false;
  for (size_t i = 0; i + 1 < jpeg.size(); ++i) baseline |= jpeg[i] == 0xFF && jpeg[i + 1] == 0xC0;
  EXPECT_TRUE(baseline);
  Image8 back = readImage(write("really-a-jpeg.png", jpeg));
  EXPECT_EQ(back.width, 16);
}

TEST_F(ImageIo, GreyPngsBecomeRgb) {
  RawPng png;
  png.width = 3, png.colorType = 0;
  png.scanlines = {{0, 100, 255}};
  EXPECT_EQ(decode("g8.png", png.build()), (Bytes{0, 0, 0, 100, 100, 100, 255, 255, 255}));
  png.depth = 1;
  png.scanlines = {{0b10100000}};
  EXPECT_EQ(decode("g1.png", png.build()), (Bytes{255, 255, 255, 0, 0, 0, 255, 255, 255}));
  png.depth = 16;
  png.width = 2;
  png.scanlines = {{100, 100, 0xFF, 0xFF}};  // 16-bit 100 * 257 and 65535
  EXPECT_EQ(decode("g16.png", png.build()), (Bytes{100, 100, 100, 255, 255, 255}));
}

TEST_F(ImageIo, AlphaIsDropped) {
  RawPng grey;
  grey.width = 2, grey.colorType = 4;  // grey + alpha
  grey.scanlines = {{50, 0, 200, 255}};
  EXPECT_EQ(decode("ga.png", grey.build()), (Bytes{50, 50, 50, 200, 200, 200}));
  RawPng rgba;
  rgba.width = 2, rgba.colorType = 6;
  rgba.scanlines = {{1, 2, 3, 0, 4, 5, 6, 128}};
  EXPECT_EQ(decode("rgba.png", rgba.build()), (Bytes{1, 2, 3, 4, 5, 6}));
}

TEST_F(ImageIo, PalettePngWithTransparencyBecomesRgb) {
  RawPng png;
  png.width = 3, png.colorType = 3;
  png.extraChunks = {{"PLTE", {10, 20, 30, 200, 150, 100}}, {"tRNS", {0}}};
  png.scanlines = {{1, 0, 1}};
  EXPECT_EQ(decode("pal.png", png.build()), (Bytes{200, 150, 100, 10, 20, 30, 200, 150, 100}));
}

TEST_F(ImageIo, SixteenBitRgbIsScaled) {
  RawPng png;
  png.depth = 16;
  png.scanlines = {{0, 0, 0x80, 0x80, 0xFF, 0xFF}};
  EXPECT_EQ(decode("rgb16.png", png.build()), (Bytes{0, 128, 255}));
}

TEST_F(ImageIo, InterlacedPngIsDeinterlaced) {
  // Adam7 on 2x2: pass 1 holds (0,0), pass 6 holds (1,0), pass 7 row 1.
  RawPng png;
  png.width = 2, png.height = 2, png.interlace = 1;
  png.scanlines = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9, 10, 11, 12}};
  EXPECT_EQ(decode("adam7.png", png.build()), (Bytes{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}));
}

TEST_F(ImageIo, TruncatedPngIsReported) {
  fs::path full = dir_ / "full.png";
  writePng(full, gradientImage(40, 30));
  Bytes bytes = read(full);
  for (size_t keep : {size_t(8), size_t(20), bytes.size() / 2, bytes.size() - 5}) {
    fs::path path = write("cut.png", Bytes(bytes.begin(), bytes.begin() + long(keep)));
    EXPECT_TRUE(startsWith(readError(path), path.string() + ": corrupt PNG: ")) << keep;
  }
  fs::path cut = write("cut.png", Bytes(bytes.begin(), bytes.begin() + 20));
  EXPECT_EQ(readError(cut), cut.string() + ": corrupt PNG: unexpected end of file");
}

TEST_F(ImageIo, CorruptPngChecksumIsReported) {
  RawPng png;
  png.scanlines = {{1, 2, 3}};
  Bytes bytes = png.build();
  bytes[29] ^= 1;  // the IHDR CRC
  fs::path path = write("crc.png", bytes);
  EXPECT_EQ(readError(path), path.string() + ": corrupt PNG: IHDR: CRC error");
}

TEST_F(ImageIo, TruncatedJpegIsReported) {
  Bytes jpeg = encodeJpeg(gradientImage(64, 64), 90);
  for (size_t keep : {size_t(2), size_t(4), size_t(100), jpeg.size() / 2, jpeg.size() - 2}) {
    fs::path path = write("cut.jpg", Bytes(jpeg.begin(), jpeg.begin() + long(keep)));
    EXPECT_TRUE(startsWith(readError(path), path.string() + ": corrupt JPEG: ")) << keep;
  }
}

TEST_F(ImageIo, GarbageAndEmptyFilesAreNotImages) {
  Bytes garbage(300);
  for (size_t i = 0; i < garbage.size(); ++i) garbage[i] = uint8_t(i * 131 + 7);
  fs::path path = write("garbage.png", garbage);
  EXPECT_EQ(readError(path), path.string() + ": not a PNG or JPEG image");
  path = write("empty.jpg", {});
  EXPECT_EQ(readError(path), path.string() + ": not a PNG or JPEG image");
  garbage[0] = 0xFF, garbage[1] = 0xD8;  // a JPEG start, then noise
  path = write("noise.jpg", garbage);
  EXPECT_TRUE(startsWith(readError(path), path.string() + ": corrupt JPEG: "));
}

TEST_F(ImageIo, MissingFileNamesThePath) {
  fs::path path = dir_ / "no such texture.png";
  EXPECT_EQ(readError(path), path.string() + ": cannot open file");
  EXPECT_EQ(readError(dir_), dir_.string() + ": cannot open file");
}

TEST_F(ImageIo, OversizedImagesAreRejectedBeforeDecoding) {
  RawPng png;
  png.width = 20000;  // no pixel data needed: the header is enough
  fs::path path = write("wide.png", png.build());
  EXPECT_EQ(readError(path), path.string() + ": image too large (20000x1)");
  png.width = png.height = 9000;  // within the side cap, beyond 64 Mpixel
  path = write("big.png", png.build());
  EXPECT_EQ(readError(path), path.string() + ": image too large (9000x9000)");

  Bytes jpeg = encodeJpeg(gradientImage(16, 16), 80);
  size_t sof = 0;
  while (!(jpeg[sof] == 0xFF && jpeg[sof + 1] == 0xC0)) ++sof;
  jpeg[sof + 5] = 0x4E, jpeg[sof + 6] = 0x20;  // height 20000
  jpeg[sof + 7] = 0x00, jpeg[sof + 8] = 0x10;  // width 16
  path = write("tall.jpg", jpeg);
  EXPECT_EQ(readError(path), path.string() + ": image too large (16x20000)");
}

TEST_F(ImageIo, WriteErrorsNameThePath) {
  fs::path path = dir_ / "missing-dir" / "out.png";
  try {
    writePng(path, gradientImage(4, 4));
    ADD_FAILURE() << "writePng succeeded";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(startsWith(e.what(), path.string() + ": ")) << e.what();
  }
  EXPECT_THROW(writeJpeg(dir_ / "missing-dir" / "out.jpg", gradientImage(4, 4), 90),
               std::runtime_error);
  EXPECT_THROW(writePng(dir_ / "empty.png", Image8()), std::runtime_error);
  EXPECT_THROW(encodeJpeg(gradientImage(4, 4), 0), std::runtime_error);
  EXPECT_THROW(encodeJpeg(Image8(), 90), std::runtime_error);
}

}  // namespace
}  // namespace paprsek
