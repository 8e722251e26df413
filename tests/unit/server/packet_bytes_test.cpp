// A packet's colours to bytes on all lanes at once against toByte lane by lane.

#include "render/fast/packet_bytes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "render/texture/image.h"

namespace paprsek {
namespace {

/// Every byte's rounding edge ((k + 1/2) / 255) and its float neighbours,
/// the ends of [0, 1] and what lies beyond them.
std::vector<float> edgeValues() {
  std::vector<float> v = {-1.0f,
                          -0.0f,
                          0.0f,
                          1.0f,
                          1.5f,
                          std::numeric_limits<float>::infinity(),
                          -std::numeric_limits<float>::infinity(),
                          std::numeric_limits<float>::denorm_min()};
  for (int k = 0; k < 256; ++k) {
    const float edge = (float(k) + 0.5f) / 255.0f;
    v.insert(v.end(),
             {std::nextafter(edge, 0.0f), edge, std::nextafter(edge, 2.0f), float(k) / 255.0f});
  }
  return v;
}

TEST(PacketBytes, EqualToByteOnEveryLane) {
  constexpr int N = 16;
  const std::vector<float> values = edgeValues();
  for (size_t first = 0; first < values.size(); first += N) {
    ColorPacket<N> c;
    for (int lane = 0; lane < N; ++lane) {
      c.r[lane] = values[(first + size_t(lane)) % values.size()];
      c.g[lane] = values[(first + size_t(lane) + 1) % values.size()];
      c.b[lane] = values[(first + size_t(lane) + 2) % values.size()];
    }
    const PacketBytes<N> bytes(c);
    for (int lane = 0; lane < N; ++lane) {
      uint8_t packed[3], expected[3];
      bytes.store(lane, packed);
      storeColor(expected, Color{c.r[lane], c.g[lane], c.b[lane]});
      ASSERT_EQ(packed[0], expected[0]) << c.r[lane];
      ASSERT_EQ(packed[1], expected[1]) << c.g[lane];
      ASSERT_EQ(packed[2], expected[2]) << c.b[lane];
    }
  }
}

// A row of lanes lands as RGB bytes side by side; the byte after the row
// (another cell's, perhaps being written by another thread) is not touched.
TEST(PacketBytes, RowsLandInPlaceAndTouchNothingPast) {
  constexpr int N = 16;
  ColorPacket<N> c;
  for (int lane = 0; lane < N; ++lane) {
    c.r[lane] = float(lane) / 255.0f;
    c.g[lane] = float(lane + 100) / 255.0f;
    c.b[lane] = float(lane + 200) / 255.0f;
  }
  const PacketBytes<N> bytes(c);
  for (int first = 0; first < N; first += 4)
    for (int count = 1; first + count <= N; ++count) {
      std::vector<uint8_t> row(size_t(count) * 3 + 4, 0xee);
      bytes.storeRow(first, count, row.data());
      for (int i = 0; i < count; ++i) {
        EXPECT_EQ(row[size_t(i) * 3], first + i);
        EXPECT_EQ(row[size_t(i) * 3 + 1], first + i + 100);
        EXPECT_EQ(row[size_t(i) * 3 + 2], first + i + 200);
      }
      for (size_t k = size_t(count) * 3; k < row.size(); ++k) EXPECT_EQ(row[k], 0xee);
    }
}

}  // namespace
}  // namespace paprsek
