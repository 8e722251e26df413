#pragma once
// Where a baseline JPEG's restart intervals lie, when they let the picture
// be cut into bands of whole rows: one interleaved scan of three
// components, and every interval a whole number of rows of MCUs (the
// server puts a restart marker after every row). Each interval's entropy-
// coded bytes stand alone (restart markers reset the DC predictions), so
// a band is a JPEG of its own: the header with the band's height, its
// intervals' bytes with their markers renumbered from RST0, and EOI.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace paprsek::client {

struct RestartLayout {
  int width = 0, height = 0;
  int mcuHeight = 0;        // pixel rows in a row of MCUs
  int rowsPerInterval = 0;  // rows of MCUs in each restart interval
  size_t heightField = 0;   // offset of the frame header's 2-byte height
  size_t scanStart = 0;     // first entropy-coded byte; the header ends here
  struct Span {
    size_t begin, end;  // an interval's entropy-coded bytes
  };
  std::vector<Span> intervals;  // top to bottom

  /// The first pixel row of an interval; the height for one past the last.
  int rowOf(size_t interval) const;
};

/// Fills `layout` (reusing its storage) and returns true when `jpeg` can be
/// cut into bands; false for a JPEG it cannot say that of, which is then
/// decoded whole. Reads within the span only, whatever the bytes.
bool findRestartLayout(std::span<const uint8_t> jpeg, RestartLayout& layout);

/// The JPEG of the intervals [first, last) of `jpeg` into `out` (reusing
/// its storage).
void cutBand(std::span<const uint8_t> jpeg, const RestartLayout& layout, size_t first, size_t last,
             std::vector<uint8_t>& out);

}  // namespace paprsek::client
