#pragma once
// The procedural checker as every reader evaluates it: the renderer's
// texture, and the grid's receivers, which draw it from this formula (its
// GLSL twin in the client) rather than from a baked bitmap (docs/GRID.md,
// "Textures").

#include <cmath>

#include "grid/grid_frame.h"

namespace paprsek::grid {

struct CheckerPattern {
  Rgb even, odd;     // the colours of the two kinds of check
  float checks = 1;  // checks per texture-space unit in u and in v
  bool operator==(const CheckerPattern&) const = default;
};

/// Whether (u, v) lies in an odd check: floor(u k) and floor(v k) of
/// different parities, in float arithmetic as a GPU has it. The parity of
/// an integral float x is x - 2 floor(x / 2), exact at any size (every
/// float from 2^24 on is even); a non-finite coordinate gives an even check
/// (a NaN never equals 1). For a float, or lane by lane for a SIMD vector
/// of floats (whose floor and abs argument-dependent lookup finds): a bool
/// or a mask. Always inlined: the per-pixel fills call it.
template <class F>
[[gnu::always_inline]] inline auto checkerOdd(F u, F v, float checks) {
  using std::abs, std::floor;
  const F cu = floor(u * checks), cv = floor(v * checks);
  const F pu = cu - 2.0f * floor(cu * 0.5f), pv = cv - 2.0f * floor(cv * 0.5f);
  return abs(pu - pv) == 1.0f;
}

inline bool checkerEven(float u, float v, float checks) { return !checkerOdd(u, v, checks); }

inline Rgb sampleChecker(const CheckerPattern& c, float u, float v) {
  return checkerEven(u, v, c.checks) ? c.even : c.odd;
}

/// Whether a textured cell's corners, all on the top-left one's texture,
/// lie well inside one check of `checks` per unit. Every pixel of the cell
/// then does too, whatever the rounding of its blends (its coordinates
/// blend the corners' with positive weights, and the margin exceeds the
/// rounding), so one texel serves the whole cell.
bool cellInOneCheck(const GridFrame& grid, const Cell& cell, float checks);

}  // namespace paprsek::grid
