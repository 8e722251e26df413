#pragma once
// The grid's compact wire form (docs/GRID.md, "Wire form"): the split
// structure as bits, sample colours as 12.4 fixed point delta-coded in a
// canonical order (so cells need not name their corners), textured
// samples' texture, coordinates and lighting split, the traced cells'
// pixels, all compressed with zstd. Encoding a grid whose colours are
// already quantised (quantizeChannel) and decoding it gives the same grid.

#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include "grid/grid_frame.h"
#include "grid/parallel_pair.h"
#include "grid/quantize.h"

namespace paprsek::grid {

/// Thrown on input that is not a well-formed grid; the message says what.
class GridCodecError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr size_t kMaxDecodedGridBytes = size_t(256) << 20;

std::vector<uint8_t> encodeGrid(const GridFrame& grid);
/// Decodes and validates; throws GridCodecError naming what is wrong.
/// With a `pair` that runs its jobs on two threads, about a third faster.
GridFrame decodeGrid(std::span<const uint8_t> bytes, ParallelPair& pair);
inline GridFrame decodeGrid(std::span<const uint8_t> bytes) {
  SerialPair serial;
  return decodeGrid(bytes, serial);
}

}  // namespace paprsek::grid
