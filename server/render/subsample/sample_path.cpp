#include "render/subsample/sample_path.h"

#include <bit>

namespace paprsek {

bool SamplePath::operator==(const SamplePath& o) const {
  if (count != o.count || overflow != o.overflow) return false;
  for (int i = 0; i < count; ++i)
    if (nodes[size_t(i)] != o.nodes[size_t(i)]) return false;
  return true;
}

KeyLayout::KeyLayout(size_t objectCount, size_t lightCount)
    : missCode_(uint32_t(objectCount + 1)),
      objectBits_(int(std::bit_width(objectCount + 1))),
      lightBits_(int(lightCount)) {
  // Code 0 marks "no node", so shorter paths never equal longer ones.
  const int nodeBits = objectBits_ + lightBits_;
  nodesThatFit_ = nodeBits <= 64 ? 64 / nodeBits : 0;
}

SampleKey KeyLayout::key(const SamplePath& path) const {
  SampleKey k;
  if (path.overflow) {
    k.unique = true;
    return k;
  }
  if (path.count <= nodesThatFit_ && lightBits_ <= kMaxPathLights) {
    k.exact = true;
    for (int i = 0; i < path.count; ++i) {
      const PathNode& n = path.nodes[size_t(i)];
      const uint64_t code = n.object == kMissCode ? missCode_ : n.object;
      const uint64_t node = code | (uint64_t(n.lights) << objectBits_);
      const int shift = (objectBits_ + lightBits_) * i;
      k.value |= shift < 64 ? node << shift : 0;
    }
    return k;
  }
  uint64_t h = 0x9e3779b97f4a7c15ull ^ path.count;  // splitmix64 over the nodes
  for (int i = 0; i < path.count; ++i) {
    const PathNode& n = path.nodes[size_t(i)];
    h ^= (uint64_t(n.object) << 32 | n.lights) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ull;
    h = (h ^ (h >> 27)) * 0x94d049bb133111ebull;
    h ^= h >> 31;
  }
  k.value = h;
  return k;
}

}  // namespace paprsek
