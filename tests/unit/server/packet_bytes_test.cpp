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

}  // namespace
}  // namespace paprsek
