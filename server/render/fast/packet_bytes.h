#pragma once
// A packet's colours as the image stores them: toByte (texture/image.h) on
// every lane at once, instead of a lane's three channels at a time.

#include <bit>
#include <cstdint>
#include <cstring>

#include "render/fast/packet_shader.h"
#include "render/simd/lanes.h"

namespace paprsek {

/// toByte of every lane: clamped to [0, 1] with the same comparisons, then
/// times 255 plus a half, truncated.
template <int N>
PAPRSEK_SIMD_INLINE vint<N> channelBytes(const vfloat<N>& v) {
  const vfloat<N> c = vmin(vfloat<N>(1.0f), vmax(vfloat<N>(0.0f), v));
  return stdx::static_simd_cast<vint<N>>(c * 255.0f + 0.5f);
}

/// A packet's pixels as words, r in the low byte, then g and b.
template <int N>
struct PacketBytes {
  static_assert(std::endian::native == std::endian::little, "r is a word's first byte");
  alignas(64) uint32_t words[N];

  explicit PacketBytes(const ColorPacket<N>& c) {
    const vint<N> rgb =
        channelBytes<N>(c.r) | channelBytes<N>(c.g) << 8 | channelBytes<N>(c.b) << 16;
    rgb.copy_to(reinterpret_cast<int32_t*>(words), stdx::element_aligned);
  }
  /// Writes lane `lane`'s pixel at `p` (three bytes).
  void store(int lane, uint8_t* p) const { std::memcpy(p, &words[lane], 3); }
  /// Writes the `count` pixels of lanes first.. side by side from `p`, four
  /// bytes at a time (the next pixel overwrites the fourth), touching no
  /// byte past them.
  void storeRow(int first, int count, uint8_t* p) const {
    for (int i = 0; i + 1 < count; ++i, p += 3) std::memcpy(p, &words[first + i], 4);
    std::memcpy(p, &words[first + count - 1], 3);
  }
};

}  // namespace paprsek
