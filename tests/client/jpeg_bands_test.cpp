// JPEGs cut into bands at their restart markers and decoded at once: the
// same pixels as TurboJPEG's decode of the whole, whatever the size,
// sampling and restart spacing; a fallback to the whole decode where bands
// cannot be cut; errors inside a band reported, never a crash.

#include <gtest/gtest.h>
#include <turbojpeg.h>

#include <atomic>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <jpeglib.h>

#include "decode/jpeg_decoder.h"
#include "decode/jpeg_restart_layout.h"
#include "decode/worker_threads.h"

namespace paprsek::client {
namespace {

struct Encoding {
  int hSamp = 2, vSamp = 2;  // the luma's sampling factors: 2x2 is 4:2:0
  int restartRows = 1;       // restart marker every this many rows of MCUs (0: none)
  int restartMcus = 0;       // or every this many MCUs
};

/// A noisy gradient compressed by libjpeg as `e` says (quality 85).
std::vector<uint8_t> encode(int w, int h, Encoding e, uint32_t seed = 1) {
  std::vector<uint8_t> rgb(size_t(w) * size_t(h) * 3);
  std::mt19937 random(seed);
  for (size_t i = 0; i < rgb.size(); ++i)
    rgb[i] =
        uint8_t((i % 3 * 40 + (i / 3) % size_t(w) + i / 3 / size_t(w) * 2 + random() % 32) & 255);
  jpeg_compress_struct c{};
  jpeg_error_mgr errors{};
  c.err = jpeg_std_error(&errors);
  jpeg_create_compress(&c);
  unsigned char* data = nullptr;
  unsigned long size = 0;
  jpeg_mem_dest(&c, &data, &size);
  c.image_width = JDIMENSION(w), c.image_height = JDIMENSION(h);
  c.input_components = 3, c.in_color_space = JCS_RGB;
  jpeg_set_defaults(&c);
  jpeg_set_quality(&c, 85, TRUE);
  c.comp_info[0].h_samp_factor = e.hSamp, c.comp_info[0].v_samp_factor = e.vSamp;
  c.restart_in_rows = e.restartRows, c.restart_interval = JDIMENSION(e.restartMcus);
  jpeg_start_compress(&c, TRUE);
  while (c.next_scanline < c.image_height) {
    JSAMPROW row = rgb.data() + size_t(c.next_scanline) * size_t(w) * 3;
    jpeg_write_scanlines(&c, &row, 1);
  }
  jpeg_finish_compress(&c);
  std::vector<uint8_t> jpeg(data, data + size);
  std::free(data);
  jpeg_destroy_compress(&c);
  return jpeg;
}

/// TurboJPEG's decode of the whole picture, the reference.
std::vector<uint8_t> wholeDecode(const std::vector<uint8_t>& jpeg, int w, int h) {
  tjhandle t = tjInitDecompress();
  std::vector<uint8_t> out(size_t(w) * size_t(h) * kDecodedPixelSize);
  int failed = tjDecompress2(t, const_cast<uint8_t*>(jpeg.data()), jpeg.size(), out.data(), w, 0, h,
                             TJPF_BGRX, 0);
  tjDestroy(t);
  if (failed) throw std::runtime_error("reference decode failed");
  return out;
}

std::vector<uint8_t> decodeWith(JpegDecoder& d, const std::vector<uint8_t>& jpeg, int w, int h,
                                RowOrder order = RowOrder::TopDown) {
  std::vector<uint8_t> out(size_t(w) * size_t(h) * kDecodedPixelSize);
  d.decode(jpeg, w, h, out, order);
  return out;
}

std::string rejection(JpegDecoder& d, const std::vector<uint8_t>& jpeg, int w, int h) {
  try {
    decodeWith(d, jpeg, w, h);
  } catch (const JpegRejected& e) {
    return e.what();
  }
  return "";
}

TEST(JpegBands, DecodeToTheSamePixelsAsTheWholePicture) {
  struct Case {
    int w, h;
    Encoding e;
  };
  const Case cases[] = {{1280, 720, {}},       {333, 250, {}},        {64, 129, {}},
                        {17, 500, {}},         {640, 127, {2, 1, 1}}, {300, 200, {1, 1, 1}},
                        {200, 300, {1, 1, 3}}, {130, 400, {2, 2, 2}}, {1000, 64, {}},
                        {96, 96, {1, 2, 1}}};
  for (int threads : {2, 3, 4}) {
    JpegDecoder d(4096, threads);
    for (const Case& c : cases) {
      auto jpeg = encode(c.w, c.h, c.e);
      SCOPED_TRACE(std::to_string(c.w) + "x" + std::to_string(c.h) + " sampling " +
                   std::to_string(c.e.hSamp) + "x" + std::to_string(c.e.vSamp) + ", restart rows " +
                   std::to_string(c.e.restartRows) + ", threads " + std::to_string(threads));
      EXPECT_EQ(decodeWith(d, jpeg, c.w, c.h), wholeDecode(jpeg, c.w, c.h));
      RestartLayout layout;
      ASSERT_TRUE(findRestartLayout(jpeg, layout));
      const size_t expected = std::min<size_t>(size_t(threads), layout.intervals.size() / 4);
      EXPECT_EQ(d.lastBands(), std::max<size_t>(1, expected));
    }
  }
}

TEST(JpegBands, BottomUpRowsAreTheTopDownOnesFlipped) {
  JpegDecoder d(4096, 2);
  const int w = 200, h = 150;
  auto jpeg = encode(w, h, {});
  auto top = decodeWith(d, jpeg, w, h, RowOrder::TopDown);
  auto bottom = decodeWith(d, jpeg, w, h, RowOrder::BottomUp);
  EXPECT_EQ(d.lastBands(), 2);
  const size_t stride = size_t(w) * kDecodedPixelSize;
  for (int r = 0; r < h; ++r)
    ASSERT_TRUE(std::equal(top.begin() + std::ptrdiff_t(stride * size_t(r)),
                           top.begin() + std::ptrdiff_t(stride * size_t(r + 1)),
                           bottom.begin() + std::ptrdiff_t(stride * size_t(h - 1 - r))))
        << "row " << r;
}

TEST(JpegBands, JpegsThatCannotBeCutAreDecodedWhole) {
  JpegDecoder d(4096, 2);
  const int w = 160, h = 160;  // 10 rows of 10 MCUs
  for (Encoding e : {Encoding{.restartRows = 0}, Encoding{.restartRows = 0, .restartMcus = 15}}) {
    auto jpeg = encode(w, h, e);
    RestartLayout layout;
    EXPECT_FALSE(findRestartLayout(jpeg, layout));
    EXPECT_EQ(decodeWith(d, jpeg, w, h), wholeDecode(jpeg, w, h));
    EXPECT_EQ(d.lastBands(), 1);
  }
  JpegDecoder single(4096, 1);  // one thread: never cut
  auto jpeg = encode(w, h, {});
  EXPECT_EQ(decodeWith(single, jpeg, w, h), wholeDecode(jpeg, w, h));
  EXPECT_EQ(single.lastBands(), 1);
}

TEST(JpegBands, TheLayoutListsEveryRowOfMcus) {
  auto jpeg = encode(1280, 720, {});
  RestartLayout layout;
  ASSERT_TRUE(findRestartLayout(jpeg, layout));
  EXPECT_EQ(layout.intervals.size(), 45u);
  EXPECT_EQ(layout.mcuHeight, 16);
  EXPECT_EQ(layout.rowOf(44), 704);
  EXPECT_EQ(layout.rowOf(45), 720);
  // A band is a JPEG of its own: rows 160..399 of the picture.
  std::vector<uint8_t> band;
  cutBand(jpeg, layout, 10, 25, band);
  auto whole = wholeDecode(jpeg, 1280, 720), part = wholeDecode(band, 1280, 240);
  const size_t stride = 1280 * kDecodedPixelSize;
  // Away from its edges (where the chroma upsampling lacks the neighbours)
  // the band's rows are the picture's.
  EXPECT_TRUE(std::equal(part.begin() + std::ptrdiff_t(stride * 16),
                         part.end() - std::ptrdiff_t(stride * 16),
                         whole.begin() + std::ptrdiff_t(stride * 176)));
}

TEST(JpegBands, CorruptDataInsideABandIsRejectedWithLibjpegsReason) {
  JpegDecoder d(4096, 2);
  auto jpeg = encode(320, 320, {});  // 20 intervals: bands of 10
  RestartLayout layout;
  ASSERT_TRUE(findRestartLayout(jpeg, layout));
  // Ones where a Huffman code should be, stuffed as the format wants: the
  // markers stay in place, so the bands are cut, and the second one fails.
  RestartLayout::Span s = layout.intervals[15];
  for (size_t i = s.begin; i + 1 < s.end; i += 2) jpeg[i] = 0xFF, jpeg[i + 1] = 0x00;
  ASSERT_TRUE(findRestartLayout(jpeg, layout));
  EXPECT_EQ(rejection(d, jpeg, 320, 320).rfind("JPEG: Corrupt JPEG data", 0), 0u);
  // The decoder is still good for the next frame.
  auto good = encode(320, 320, {});
  EXPECT_EQ(decodeWith(d, good, 320, 320), wholeDecode(good, 320, 320));
}

TEST(JpegBands, MisnumberedOrMissingMarkersAreLeftToTheWholeDecode) {
  JpegDecoder d(4096, 2);
  auto jpeg = encode(320, 320, {});
  RestartLayout layout;
  ASSERT_TRUE(findRestartLayout(jpeg, layout));
  auto misnumbered = jpeg;
  misnumbered[layout.intervals[5].end + 1] ^= 1;  // RST4 becomes RST5
  EXPECT_FALSE(findRestartLayout(misnumbered, layout));
  EXPECT_NE(rejection(d, misnumbered, 320, 320), "");  // TurboJPEG stops at the warning
  auto cut = jpeg;
  cut.resize(cut.size() / 2);
  EXPECT_FALSE(findRestartLayout(cut, layout));
  EXPECT_NE(rejection(d, cut, 320, 320), "");
  std::vector<uint8_t> headerOnly(jpeg.begin(), jpeg.begin() + std::ptrdiff_t(layout.scanStart));
  EXPECT_FALSE(findRestartLayout(headerOnly, layout));
}

TEST(WorkerThreads, RunsEveryPartOfEveryJobOnce) {
  WorkerThreads workers(3);
  std::atomic<int> counts[4] = {};
  for (int job = 0; job < 2000; ++job) {
    const int parts = 1 + job % 4;
    auto part = [&](int i) { counts[i].fetch_add(1); };
    workers.run(parts, part);
  }
  EXPECT_EQ(counts[0], 2000);
  EXPECT_EQ(counts[1], 1500);
  EXPECT_EQ(counts[2], 1000);
  EXPECT_EQ(counts[3], 500);
  auto nothing = [](int) {};
  EXPECT_THROW(workers.run(5, nothing), std::invalid_argument);
}

}  // namespace
}  // namespace paprsek::client
