#include "protocol/wire_writer.h"

#include <bit>
#include <stdexcept>

namespace paprsek::proto {

void WireWriter::f32(float v) { u32(std::bit_cast<uint32_t>(v)); }
void WireWriter::f64(double v) { u64(std::bit_cast<uint64_t>(v)); }

void WireWriter::string(std::string_view s) {
  if (s.size() > 0xFFFF) throw std::length_error("string too long for the wire");
  u16(uint16_t(s.size()));
  out_.insert(out_.end(), s.begin(), s.end());
}

void WireWriter::patchU32(size_t offset, uint32_t v) {
  if (offset + 4 > out_.size()) throw std::out_of_range("patchU32 past the end");
  for (int i = 0; i < 4; ++i) out_[offset + size_t(i)] = uint8_t(v >> (8 * i));
}

}  // namespace paprsek::proto
