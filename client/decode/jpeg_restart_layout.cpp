#include "decode/jpeg_restart_layout.h"

#include <algorithm>
#include <cstring>

#include "protocol/jpeg_baseline.h"

namespace paprsek::client {
namespace {

constexpr uint8_t kSof0 = 0xC0, kDri = 0xDD, kSos = 0xDA, kEoi = 0xD9, kRst0 = 0xD0;

uint16_t be16(std::span<const uint8_t> j, size_t at) { return uint16_t(j[at] << 8 | j[at + 1]); }

struct Header {
  int width = 0, height = 0, components = 0, maxH = 0, maxV = 0, restartMcus = 0;
  size_t heightField = 0, scanStart = 0;
};

bool readFrame(std::span<const uint8_t> j, size_t at, size_t length, Header& h) {
  // P(1) Y(2) X(2) Nf(1), then Nf x {id, HV, table}
  if (length < 8 || j[at + 4] != 8) return false;
  h.heightField = at + 5;
  h.height = be16(j, at + 5), h.width = be16(j, at + 7), h.components = j[at + 9];
  if (h.components != 3 || length != 8 + 3u * 3u) return false;
  for (int c = 0; c < 3; ++c) {
    const uint8_t hv = j[at + 11 + 3 * c];
    if ((hv >> 4) == 0 || (hv & 15) == 0) return false;
    h.maxH = std::max(h.maxH, hv >> 4), h.maxV = std::max(h.maxV, hv & 15);
  }
  return h.width > 0 && h.height > 0;  // 0 would mean a DNL marker gives the height
}

/// The segments up to the scan's; false unless the frame and scan suit bands.
bool readHeader(std::span<const uint8_t> j, Header& h) {
  bool suits = false;
  proto::walkJpegSegments(j, [&](uint8_t marker, size_t at, size_t length) {
    if (length < 2 || at + 2 + length > j.size()) return false;
    if (proto::isStartOfFrame(marker) && (marker != kSof0 || !readFrame(j, at, length, h)))
      return false;
    if (marker == kDri && length == 4) h.restartMcus = be16(j, at + 4);
    if (marker != kSos) return true;
    h.scanStart = at + 2 + length;
    suits = h.components == 3 && length >= 3 && j[at + 4] == 3;  // one interleaved scan
    return false;
  });
  return suits;
}

/// Each interval's bytes, from the markers that end them; false unless the
/// markers count up as they must and the last interval ends with EOI.
bool readIntervals(std::span<const uint8_t> j, size_t start, size_t expected,
                   std::vector<RestartLayout::Span>& intervals) {
  intervals.clear();
  size_t begin = start, i = start;
  for (;;) {
    const void* ff = i < j.size() ? std::memchr(j.data() + i, 0xFF, j.size() - i) : nullptr;
    if (!ff) return false;
    i = size_t(static_cast<const uint8_t*>(ff) - j.data());
    size_t m = i + 1;
    while (m < j.size() && j[m] == 0xFF) ++m;  // fill bytes before a marker
    if (m >= j.size()) return false;
    const uint8_t marker = j[m];
    if (marker == 0x00) {  // a stuffed data byte
      i = m + 1;
      continue;
    }
    intervals.push_back({begin, i});
    if (marker == kEoi) return intervals.size() == expected;
    if (marker != kRst0 + (intervals.size() - 1) % 8 || intervals.size() >= expected) return false;
    begin = i = m + 1;
  }
}

}  // namespace

int RestartLayout::rowOf(size_t interval) const {
  return std::min(height, int(interval) * rowsPerInterval * mcuHeight);
}

bool findRestartLayout(std::span<const uint8_t> jpeg, RestartLayout& layout) {
  Header h;
  if (!readHeader(jpeg, h) || h.restartMcus == 0) return false;
  const int mcuWidth = 8 * h.maxH, mcuHeight = 8 * h.maxV;
  const int mcusPerRow = (h.width + mcuWidth - 1) / mcuWidth;
  const int mcuRows = (h.height + mcuHeight - 1) / mcuHeight;
  if (h.restartMcus % mcusPerRow != 0) return false;
  const int rowsPerInterval = h.restartMcus / mcusPerRow;
  const size_t expected = size_t((mcuRows + rowsPerInterval - 1) / rowsPerInterval);
  if (!readIntervals(jpeg, h.scanStart, expected, layout.intervals)) return false;
  layout.width = h.width, layout.height = h.height;
  layout.mcuHeight = mcuHeight, layout.rowsPerInterval = rowsPerInterval;
  layout.heightField = h.heightField, layout.scanStart = h.scanStart;
  return true;
}

void cutBand(std::span<const uint8_t> jpeg, const RestartLayout& layout, size_t first, size_t last,
             std::vector<uint8_t>& out) {
  out.assign(jpeg.begin(), jpeg.begin() + std::ptrdiff_t(layout.scanStart));
  const int rows = layout.rowOf(last) - layout.rowOf(first);
  out[layout.heightField] = uint8_t(rows >> 8), out[layout.heightField + 1] = uint8_t(rows);
  for (size_t k = first; k < last; ++k) {
    if (k > first) out.insert(out.end(), {0xFF, uint8_t(kRst0 + (k - first - 1) % 8)});
    const RestartLayout::Span s = layout.intervals[k];
    out.insert(out.end(), jpeg.begin() + std::ptrdiff_t(s.begin),
               jpeg.begin() + std::ptrdiff_t(s.end));
  }
  out.insert(out.end(), {0xFF, kEoi});
}

}  // namespace paprsek::client
