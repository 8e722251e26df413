#pragma once
// A part's spheres as columns (centres and squared radii, each an array in
// leaf order), for testing one ray against a leaf's spheres side by side
// (column_kernels.h).

#include <cstddef>
#include <vector>

#include "render/simd/lanes.h"

namespace paprsek::fast {

/// Padded with kWidth entries more so that a leaf's last chunk loads
/// whole; the padding's lanes are masked off.
///
/// Measured and not kept (paprsek-bench --section objects, a million
/// spheres, rounds in turn): a coarse copy of sixteen spheres to a cache
/// line (a byte per coordinate and radius, conservative) with only the
/// spheres it could not rule out tested exactly made the frame 15.6 ms
/// instead of 12.7 ms: the exact test waits on a second cache miss after
/// the first, where the columns' lines are all fetched at once; with two
/// bytes a value and an inner radius as well, so that shadow rays need
/// the exact sphere only within a hair of its surface, primary rays still
/// lost a sixth (22 to 23 Mrays/s against 27.4, the machine loaded).
/// Leaves starting on a cache line (gaps between them): no faster, 12.65
/// against 12.75 ms. Eye rays tested chunk by chunk, each chunk's
/// eye-relative terms worked out once for all the lanes reaching the leaf:
/// 12.85 against 12.70 ms.
struct SphereColumns {
  // Spheres a chunk: one register, sixteen with AVX-512 (chosen with the
  // leaves of up to 48, fast_scene.cpp's bvhOptions, on AVX-512), eight
  // otherwise. Sixteen as two AVX registers gave wrong nearest hits (a
  // million spheres: 15 % of primary packets' lanes off the single rays);
  // .ci/run tests an AVX2 build for that reason.
  static constexpr int kWidth = kNativeLanes >= 16 ? 16 : 8;
  std::vector<float> x, y, z, r2;

  bool empty() const { return x.empty(); }
  void resize(size_t spheres) {
    const size_t size = spheres + kWidth;
    x.assign(size, 0), y.assign(size, 0), z.assign(size, 0), r2.assign(size, -1);
  }
};

}  // namespace paprsek::fast
