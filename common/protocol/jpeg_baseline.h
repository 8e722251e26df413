#pragma once
// A Frame's JPEG must be baseline (docs/PROTOCOL.md): progressive images
// can hold thousands of scans, which TurboJPEG 2.1 decodes without limit.
// Both receivers check this before decoding.

#include <cstddef>
#include <cstdint>
#include <span>

namespace paprsek::proto {

/// True when the first frame marker (SOFn) is baseline (SOF0); false for
/// any other, or when a scan or the end comes first, or the markers are
/// malformed.
bool isBaselineJpeg(std::span<const uint8_t> jpeg);

/// Whether `marker` starts a frame (SOF0..SOF15 but DHT, JPG and DAC,
/// which share the range).
bool isStartOfFrame(uint8_t marker);

/// Calls visit(marker, at, length) for the marker segments after SOI in
/// order (`at` the offset of the segment's 0xFF, `length` its length
/// field, as read: the caller checks it against what it reads) until visit
/// returns false. Returns true when visit stopped the walk, false when the
/// bytes ended or broke the segment structure first (no SOI, a byte other
/// than a marker, a length below 2 on a segment visit let pass).
template <class Visit>
bool walkJpegSegments(std::span<const uint8_t> j, Visit&& visit) {
  if (j.size() < 4 || j[0] != 0xFF || j[1] != 0xD8) return false;
  size_t i = 2;
  while (i + 4 <= j.size()) {
    if (j[i] != 0xFF) return false;
    const uint8_t marker = j[i + 1];
    if (marker == 0xFF) {  // fill byte before a marker
      ++i;
      continue;
    }
    const size_t length = size_t(j[i + 2]) << 8 | j[i + 3];
    if (!visit(marker, i, length)) return true;
    if (length < 2) return false;
    i += 2 + length;
  }
  return false;
}

}  // namespace paprsek::proto
