// The client's guarded JPEG decoder against good and hostile input.

#include "decode/jpeg_decoder.h"

#include <gtest/gtest.h>
#include <turbojpeg.h>

#include <cstring>
#include <vector>

#include "protocol/jpeg_baseline.h"

namespace paprsek::client {
namespace {

/// A width x height JPEG of one flat colour (RGB), 4:2:0, quality 90.
std::vector<uint8_t> makeJpeg(int w, int h, uint8_t r, uint8_t g, uint8_t b, int flags = 0) {
  std::vector<uint8_t> rgb(size_t(w) * size_t(h) * 3);
  for (size_t i = 0; i < rgb.size(); i += 3) rgb[i] = r, rgb[i + 1] = g, rgb[i + 2] = b;
  tjhandle h2 = tjInitCompress();
  unsigned char* out = nullptr;
  unsigned long size = 0;
  EXPECT_EQ(tjCompress2(h2, rgb.data(), w, 0, h, TJPF_RGB, &out, &size, TJSAMP_420, 90, flags), 0);
  std::vector<uint8_t> jpeg(out, out + size);
  tjFree(out);
  tjDestroy(h2);
  return jpeg;
}

/// The offset of the first marker `marker` (0xFFxx) after SOI.
size_t findMarker(const std::vector<uint8_t>& j, uint8_t marker) {
  for (size_t i = 2; i + 1 < j.size(); ++i)
    if (j[i] == 0xFF && j[i + 1] == marker) return i;
  return 0;
}

/// Rewrites the SOF0 dimensions (as a hostile server could).
void patchSize(std::vector<uint8_t>& j, int w, int h) {
  size_t sof = findMarker(j, 0xC0);
  ASSERT_GT(sof, 0u);
  j[sof + 5] = uint8_t(h >> 8), j[sof + 6] = uint8_t(h);
  j[sof + 7] = uint8_t(w >> 8), j[sof + 8] = uint8_t(w);
}

std::string rejection(JpegDecoder& d, const std::vector<uint8_t>& j, int w, int h) {
  std::vector<uint8_t> out(size_t(w) * size_t(h) * kDecodedPixelSize + 16);
  try {
    d.decode(j, w, h, out);
  } catch (const JpegRejected& e) {
    return e.what();
  }
  return "";
}

TEST(JpegDecoder, DecodesABaselineFrameToBgrx) {
  JpegDecoder d;
  auto j = makeJpeg(64, 48, 200, 100, 50);
  std::vector<uint8_t> out(64 * 48 * kDecodedPixelSize);
  d.decode(j, 64, 48, out);
  // Centre pixel, B G R order; flat colour survives JPEG within a few levels.
  const uint8_t* p = &out[(24 * 64 + 32) * kDecodedPixelSize];
  EXPECT_NEAR(p[0], 50, 4);
  EXPECT_NEAR(p[1], 100, 4);
  EXPECT_NEAR(p[2], 200, 4);
}

TEST(JpegDecoder, RejectsDimensionsOtherThanTheFrames) {
  JpegDecoder d;
  auto j = makeJpeg(64, 48, 1, 2, 3);
  EXPECT_EQ(rejection(d, j, 32, 48), "JPEG is 64x48, the frame says 32x48");
}

TEST(JpegDecoder, RejectsHugeDimensionsBeforeDecoding) {
  JpegDecoder d(4096);
  auto j = makeJpeg(16, 16, 1, 2, 3);
  patchSize(j, 60000, 60000);  // 3.6 gigapixels announced
  std::string why;
  try {
    d.check(j, 60000, 60000);
  } catch (const JpegRejected& e) {
    why = e.what();
  }
  EXPECT_EQ(why, "JPEG is 60000x60000, over the cap of 4096 pixels a side");
}

TEST(JpegDecoder, RejectsProgressiveJpeg) {
  JpegDecoder d;
  auto j = makeJpeg(64, 48, 9, 9, 9, TJFLAG_PROGRESSIVE);
  EXPECT_FALSE(proto::isBaselineJpeg(j));
  EXPECT_EQ(rejection(d, j, 64, 48), "JPEG is not baseline (progressive or other)");
}

TEST(JpegDecoder, RejectsThousandsOfScans) {
  JpegDecoder d;
  auto j = makeJpeg(64, 48, 9, 9, 9);
  size_t sos = findMarker(j, 0xDA), eoi = j.size() - 2;
  std::vector<uint8_t> scan(j.begin() + std::ptrdiff_t(sos), j.begin() + std::ptrdiff_t(eoi));
  std::vector<uint8_t> hostile(j.begin(), j.begin() + std::ptrdiff_t(eoi));
  for (int i = 0; i < 2000; ++i) hostile.insert(hostile.end(), scan.begin(), scan.end());
  hostile.push_back(0xFF), hostile.push_back(0xD9);
  EXPECT_TRUE(proto::isBaselineJpeg(hostile));   // passes the header checks...
  EXPECT_NE(rejection(d, hostile, 64, 48), "");  // ...but not the decoder
}

TEST(JpegDecoder, RejectsTruncatedData) {
  JpegDecoder d;
  auto j = makeJpeg(256, 256, 30, 60, 90);
  j.resize(j.size() / 2);
  EXPECT_NE(rejection(d, j, 256, 256), "");
}

TEST(JpegDecoder, RejectsGarbageAndEmptyInput) {
  JpegDecoder d;
  std::vector<uint8_t> garbage(100, 0x42);
  EXPECT_EQ(rejection(d, garbage, 8, 8).rfind("JPEG header: ", 0), 0u);
  EXPECT_EQ(rejection(d, {}, 8, 8), "JPEG: empty");
}

TEST(JpegDecoder, RejectsAnOutputBufferTooSmall) {
  JpegDecoder d;
  auto j = makeJpeg(64, 48, 1, 2, 3);
  std::vector<uint8_t> out(100);
  EXPECT_THROW(d.decode(j, 64, 48, out), JpegRejected);
}

}  // namespace
}  // namespace paprsek::client
