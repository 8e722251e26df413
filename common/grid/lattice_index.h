#pragma once
// Lattice point -> sample index for the samples that neighbouring cells
// share (the midpoints of their common edges). One level is split at a
// time, so the table holds one level's points; it hashes them by their
// Morton order at that level's spacing, so neighbouring cells' points sit
// in neighbouring slots and the lookups stay in cache. Its memory is kept
// from frame to frame: splitting allocates nothing in the steady state.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace paprsek::grid {

class LatticeIndex {
 public:
  /// Empties the table for about `expected` points spaced 1 << spacingShift.
  void reset(size_t expected, int spacingShift) {
    size_t capacity = 64;
    while (capacity < expected * 2) capacity *= 2;
    if (slots_.size() < capacity) slots_.resize(capacity);
    mask_ = capacity - 1;
    std::fill(slots_.begin(), slots_.begin() + ptrdiff_t(capacity), Slot{});
    size_ = 0;
    shift_ = spacingShift;
  }

  /// The index stored for (x, y), or the one `make()` returns, stored.
  template <class Make>
  uint32_t findOrAdd(uint32_t x, uint32_t y, Make&& make) {
    if ((size_ + 1) * 2 > mask_ + 1) grow();
    const uint64_t key = (uint64_t(x) << 32 | y) + 1;  // 0 marks an empty slot
    for (size_t i = home(x, y);; i = (i + 1) & mask_) {
      Slot& s = slots_[i];
      if (s.key == key) return s.value;
      if (s.key == 0) {
        ++size_;
        s = {key, make()};
        return s.value;
      }
    }
  }

 private:
  struct Slot {
    uint64_t key = 0;
    uint32_t value = 0;
  };

  static uint64_t spreadBits(uint32_t v) {  // bit i to bit 2i
    uint64_t x = v;
    x = (x | x << 16) & 0x0000ffff0000ffffull;
    x = (x | x << 8) & 0x00ff00ff00ff00ffull;
    x = (x | x << 4) & 0x0f0f0f0f0f0f0f0full;
    x = (x | x << 2) & 0x3333333333333333ull;
    x = (x | x << 1) & 0x5555555555555555ull;
    return x;
  }
  size_t home(uint32_t x, uint32_t y) const {
    return size_t(spreadBits(x >> shift_) | spreadBits(y >> shift_) << 1) & mask_;
  }
  void grow() {
    std::vector<Slot> old(slots_.begin(), slots_.begin() + ptrdiff_t(mask_ + 1));
    const size_t capacity = (mask_ + 1) * 2;
    if (slots_.size() < capacity) slots_.resize(capacity);
    mask_ = capacity - 1;
    std::fill(slots_.begin(), slots_.begin() + ptrdiff_t(capacity), Slot{});
    size_ = 0;
    for (const Slot& s : old)
      if (s.key != 0)
        findOrAdd(uint32_t((s.key - 1) >> 32), uint32_t(s.key - 1), [&] { return s.value; });
  }

  std::vector<Slot> slots_;
  size_t mask_ = 0;
  size_t size_ = 0;
  int shift_ = 0;
};

}  // namespace paprsek::grid
