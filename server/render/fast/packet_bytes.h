#pragma once
// A packet's colours as the image stores them: toByte (texture/image.h) on
// every lane at once, instead of a lane's three channels at a time.

#include <cstdint>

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

template <int N>
struct PacketBytes {
  alignas(64) int32_t r[N], g[N], b[N];

  explicit PacketBytes(const ColorPacket<N>& c) {
    channelBytes<N>(c.r).copy_to(r, stdx::element_aligned);
    channelBytes<N>(c.g).copy_to(g, stdx::element_aligned);
    channelBytes<N>(c.b).copy_to(b, stdx::element_aligned);
  }
  /// Writes lane `lane`'s pixel at `p` (three bytes).
  void store(int lane, uint8_t* p) const {
    p[0] = uint8_t(r[lane]), p[1] = uint8_t(g[lane]), p[2] = uint8_t(b[lane]);
  }
};

}  // namespace paprsek
