#pragma once
// What a grid sample saw (thesis 3.2.1.1-3.2.1.3): for every node of its
// ray tree, in depth-first order, the object hit and the lights that reach
// the hit point. Two samples "agree" when their paths are equal; a cell
// whose corners agree is uniform.
//
// The path is combined into one 64-bit key (3.2.1.2) so that a cell test
// compares integers: object codes and light masks packed by shifts and ORs
// when they fit, otherwise a hash of the whole path, and then equal keys
// are confirmed by comparing the paths themselves: never a wrong merge.

#include <array>
#include <cstddef>
#include <cstdint>

namespace paprsek {

struct PathNode {
  uint32_t object = 0;  // object id + 1, or kMissCode for a ray that left the scene
  uint32_t lights = 0;  // bit i: light i reaches the hit point
  bool operator==(const PathNode&) const = default;
};

inline constexpr uint32_t kMissCode = 0xffffffffu;
inline constexpr int kMaxPathNodes = 8;
inline constexpr int kMaxPathLights = 32;

struct SamplePath {
  std::array<PathNode, kMaxPathNodes> nodes{};
  // The fast tracer's primitive each node hit (-1: none or not known), so
  // that the exact fill can test it alone; not part of the identity.
  std::array<int32_t, kMaxPathNodes> prims{};
  uint8_t count = 0;
  // The tree had more nodes, or a light beyond kMaxPathLights reached it:
  // such a sample agrees with no other, so its cells split (never merge).
  bool overflow = false;

  void hit(uint32_t objectCode, int32_t prim = -1) {
    if (count == kMaxPathNodes) {
      overflow = true;
    } else {
      prims[count] = prim;
      nodes[count++] = {objectCode, 0};
    }
  }
  void reached(size_t light) {
    if (light >= size_t(kMaxPathLights))
      overflow = true;
    else if (count > 0 && !overflow)
      nodes[count - 1].lights |= 1u << light;
  }
  bool operator==(const SamplePath& o) const;
};

struct SampleKey {
  uint64_t value = 0;
  bool exact = false;   // the value is the packed path itself, not a hash
  bool unique = false;  // agrees with no other sample (path overflowed)
};

/// How paths pack into keys for one scene: bits per object code and light mask.
class KeyLayout {
 public:
  KeyLayout(size_t objectCount, size_t lightCount);
  SampleKey key(const SamplePath& path) const;

 private:
  uint32_t missCode_;  // packed stand-in for kMissCode
  int objectBits_, lightBits_;
  int nodesThatFit_;
};

/// Whether two samples saw the same objects and lights.
inline bool agree(const SampleKey& a, const SamplePath& pa, const SampleKey& b,
                  const SamplePath& pb) {
  if (a.unique || b.unique || a.value != b.value) return false;
  return (a.exact && b.exact) || pa == pb;
}

}  // namespace paprsek
