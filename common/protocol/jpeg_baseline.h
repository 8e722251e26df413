#pragma once
// A Frame's JPEG must be baseline (docs/PROTOCOL.md): progressive images
// can hold thousands of scans, which TurboJPEG 2.1 decodes without limit.
// Both receivers check this before decoding.

#include <cstdint>
#include <span>

namespace paprsek::proto {

/// True when the first frame marker (SOFn) is baseline (SOF0); false for
/// any other, or when a scan or the end comes first, or the markers are
/// malformed.
bool isBaselineJpeg(std::span<const uint8_t> jpeg);

}  // namespace paprsek::proto
