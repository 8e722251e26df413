#pragma once
// A part's spheres as columns (centres and squared radii, each an array in
// leaf order), for testing one ray against a leaf's spheres side by side
// (column_kernels.h).

#include <cstddef>
#include <vector>

namespace paprsek::fast {

/// Padded with kWidth entries more so that a leaf's last chunk loads
/// whole; the padding's lanes are masked off.
struct SphereColumns {
  // Spheres a chunk: one AVX-512 register (two AVX ones). Chosen with the
  // leaves of up to 48 (fast_scene.cpp, bvhOptions), on AVX-512.
  static constexpr int kWidth = 16;
  std::vector<float> x, y, z, r2;

  bool empty() const { return x.empty(); }
  void resize(size_t spheres) {
    const size_t size = spheres + kWidth;
    x.assign(size, 0), y.assign(size, 0), z.assign(size, 0), r2.assign(size, -1);
  }
};

}  // namespace paprsek::fast
