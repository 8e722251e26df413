// The grid decoder on two threads: the same grid as on one, or the same
// refusal. Here, among the tests the TSan pass runs, so that a race
// between the decode's parts is caught.

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "grid/grid_codec.h"
#include "grid/parallel_pair.h"
#include "grid/zstd_frame.h"

namespace paprsek::grid {
namespace {

std::vector<uint8_t> vectorBytes(const char* name) {
  std::ifstream in(std::string(PAPRSEK_SOURCE_DIR) + "/tests/data/grid/" + name + "/grid.bin",
                   std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The grid decoded, or the error's message.
std::pair<std::optional<GridFrame>, std::string> decodedOrError(std::span<const uint8_t> wire,
                                                                ParallelPair& pair) {
  try {
    return {decodeGrid(wire, pair), ""};
  } catch (const GridCodecError& e) {
    return {std::nullopt, e.what()};
  }
}

TEST(GridDecode, TwoThreadsDecodeAsOneDoes) {
  SerialPair serial;
  ThreadPair threads;
  for (const char* name : {"mirrors", "textured"}) {
    const std::vector<uint8_t> wire = vectorBytes(name);
    ASSERT_FALSE(wire.empty()) << name;
    const GridFrame g = decodeGrid(wire, serial);
    ASSERT_FALSE(g.tracedPixels.empty()) << name;  // every part of the decode has work
    EXPECT_EQ(decodeGrid(wire, threads), g) << name;
    // Any byte of the content changed: the same grid, or the same refusal.
    const std::vector<uint8_t> raw = zstdDecompress(wire, kMaxDecodedGridBytes, "test");
    int refused = 0;
    for (size_t at = 5; at < raw.size(); at += 53) {
      std::vector<uint8_t> bad = raw;
      bad[at] ^= uint8_t(0x5a + at);
      const std::vector<uint8_t> badWire = zstdCompress(bad, "test");
      const auto one = decodedOrError(badWire, serial), two = decodedOrError(badWire, threads);
      EXPECT_EQ(two.second, one.second) << name << " byte " << at;
      EXPECT_EQ(two.first, one.first) << name << " byte " << at;
      refused += one.second.empty() ? 0 : 1;
    }
    EXPECT_GT(refused, 10) << name;
  }
}

}  // namespace
}  // namespace paprsek::grid
