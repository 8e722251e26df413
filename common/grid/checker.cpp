#include "grid/checker.h"

namespace paprsek::grid {
namespace {

// Whether a coordinate (in checks) lies further from its check's edges than
// blends of such coordinates can round: a margin that grows with its size.
bool wellInside(float c) {
  const float f = c - std::floor(c), margin = 1e-4f + 1e-5f * std::fabs(c);
  return f > margin && 1 - f > margin;  // false for NaN and infinities
}

}  // namespace

bool cellInOneCheck(const GridFrame& grid, const Cell& cell, float checks) {
  const Sample& first = grid.samples[cell.corners[kTopLeft]];
  const float u0 = std::floor(first.u * checks), v0 = std::floor(first.v * checks);
  for (uint32_t corner : cell.corners) {
    const Sample& s = grid.samples[corner];
    const float u = s.u * checks, v = s.v * checks;
    if (s.texture != first.texture || std::floor(u) != u0 || std::floor(v) != v0 ||
        !wellInside(u) || !wellInside(v))
      return false;
  }
  return true;
}

}  // namespace paprsek::grid
