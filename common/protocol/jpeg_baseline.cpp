#include "protocol/jpeg_baseline.h"

#include <cstddef>

namespace paprsek::proto {
namespace {

bool isStartOfFrame(uint8_t marker) {
  // SOF0..SOF15 except DHT (C4), JPG (C8) and DAC (CC), which share the range.
  return marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
}

}  // namespace

bool isBaselineJpeg(std::span<const uint8_t> j) {
  if (j.size() < 4 || j[0] != 0xFF || j[1] != 0xD8) return false;
  size_t i = 2;
  while (i + 4 <= j.size()) {
    if (j[i] != 0xFF) return false;
    const uint8_t marker = j[i + 1];
    if (marker == 0xFF) {  // fill byte before a marker
      ++i;
      continue;
    }
    if (isStartOfFrame(marker)) return marker == 0xC0;
    if (marker == 0xDA || marker == 0xD9) return false;  // scan or end before any frame
    const size_t length = size_t(j[i + 2]) << 8 | j[i + 3];
    if (length < 2) return false;
    i += 2 + length;
  }
  return false;
}

}  // namespace paprsek::proto
