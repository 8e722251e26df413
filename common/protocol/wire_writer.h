#pragma once
// Appends little-endian values to a byte buffer.

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace paprsek::proto {

class WireWriter {
 public:
  explicit WireWriter(std::vector<uint8_t>& out) : out_(out) {}

  void u8(uint8_t v) { out_.push_back(v); }
  void u16(uint16_t v) { little(v, 2); }
  void u32(uint32_t v) { little(v, 4); }
  void u64(uint64_t v) { little(v, 8); }
  void i64(int64_t v) { u64(uint64_t(v)); }
  void f32(float v);
  void f64(double v);
  /// u16 length, then the bytes. The caller keeps the length within the
  /// field's limit (the decoder enforces it).
  void string(std::string_view s);
  void bytes(std::span<const uint8_t> b) { out_.insert(out_.end(), b.begin(), b.end()); }

  size_t size() const { return out_.size(); }
  /// Overwrites 4 bytes at `offset` (a length written before it was known).
  void patchU32(size_t offset, uint32_t v);

 private:
  void little(uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out_.push_back(uint8_t(v >> (8 * i)));
  }
  std::vector<uint8_t>& out_;
};

}  // namespace paprsek::proto
