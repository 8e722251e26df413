#include "stream/jpeg_encoder.h"

#include <gtest/gtest.h>
#include <turbojpeg.h>

#include <random>
#include <stdexcept>
#include <vector>

namespace paprsek::stream {
namespace {

/// Smooth gradients with noise: every DCT coefficient gets some work.
Image8 testImage(int width, int height, uint32_t seed) {
  Image8 image(width, height);
  std::mt19937 random(seed);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < 3; ++c)
        image.pixels[(size_t(y) * width + x) * 3 + c] =
            uint8_t((x * (c + 1) + y * (3 - c) + int(random() % 24)) & 255);
  return image;
}

std::vector<uint8_t> decodeRgb(const std::vector<uint8_t>& jpeg, int width, int height) {
  tjhandle h = tjInitDecompress();
  std::vector<uint8_t> rgb(size_t(width) * height * 3);
  int failed = tjDecompress2(h, const_cast<uint8_t*>(jpeg.data()), jpeg.size(), rgb.data(), width,
                             0, height, TJPF_RGB, TJFLAG_STOPONWARNING);
  tjDestroy(h);
  if (failed) throw std::runtime_error("decode failed");
  return rgb;
}

std::vector<uint8_t> turboJpeg(const Image8& image, int quality) {
  tjhandle h = tjInitCompress();
  unsigned char* data = nullptr;
  unsigned long size = 0;
  tjCompress2(h, image.pixels.data(), image.width, 0, image.height, TJPF_RGB, &data, &size,
              TJSAMP_420, quality, 0);
  std::vector<uint8_t> out(data, data + size);
  tjFree(data);
  tjDestroy(h);
  return out;
}

int restartMarkers(const std::vector<uint8_t>& jpeg) {
  int count = 0;  // FF D0..D7 occur in a JPEG only as markers (data FFs are stuffed)
  for (size_t i = 0; i + 1 < jpeg.size(); ++i)
    if (jpeg[i] == 0xFF && jpeg[i + 1] >= 0xD0 && jpeg[i + 1] <= 0xD7) ++count;
  return count;
}

TEST(JpegEncoder, DecodesToTheSamePixelsAsTurboJpegsOwnCompression) {
  for (auto [w, h, quality] :
       {std::tuple{64, 48, 85}, {333, 250, 85}, {17, 9, 50}, {640, 31, 95}}) {
    Image8 image = testImage(w, h, uint32_t(w * h));
    std::vector<uint8_t> ours;
    encodeJpeg420(image, quality, ours);
    EXPECT_EQ(decodeRgb(ours, w, h), decodeRgb(turboJpeg(image, quality), w, h)) << w << "x" << h;
  }
}

TEST(JpegEncoder, PutsARestartMarkerBetweenRowsOfMcus) {
  for (auto [w, h] : {std::pair{64, 48}, {333, 250}, {100, 16}, {100, 17}}) {
    std::vector<uint8_t> jpeg;
    encodeJpeg420(testImage(w, h, 7), 85, jpeg);
    EXPECT_EQ(restartMarkers(jpeg), (h + 15) / 16 - 1) << w << "x" << h;
    EXPECT_LT(jpeg.size(), turboJpeg(testImage(w, h, 7), 85).size() + size_t(h / 16) * 3 + 8);
  }
}

TEST(JpegEncoder, ReusesTheBufferAndGrowsItPastItsFirstSize) {
  std::vector<uint8_t> out;
  encodeJpeg420(testImage(16, 16, 1), 85, out);
  const size_t small = out.size();
  Image8 large = testImage(1024, 768, 2);  // noisy: far more than the first 64 KiB
  encodeJpeg420(large, 100, out);
  EXPECT_GT(out.size(), 65536u);
  EXPECT_GT(out.size(), small);
  EXPECT_EQ(decodeRgb(out, 1024, 768), decodeRgb(turboJpeg(large, 100), 1024, 768));
}

TEST(JpegEncoder, RefusesAnEmptyImage) {
  std::vector<uint8_t> out;
  EXPECT_THROW(encodeJpeg420(Image8(0, 5), 85, out), std::invalid_argument);
}

}  // namespace
}  // namespace paprsek::stream
