#include "protocol/jpeg_baseline.h"

namespace paprsek::proto {

bool isStartOfFrame(uint8_t marker) {
  return marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
}

bool isBaselineJpeg(std::span<const uint8_t> j) {
  bool baseline = false;
  const bool stopped = walkJpegSegments(j, [&](uint8_t marker, size_t, size_t) {
    if (isStartOfFrame(marker)) {
      baseline = marker == 0xC0;
      return false;
    }
    return marker != 0xDA && marker != 0xD9;  // a scan or the end before any frame: not
  });
  return stopped && baseline;
}

}  // namespace paprsek::proto
