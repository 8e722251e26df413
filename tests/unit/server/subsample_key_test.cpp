// Combined sample keys (thesis 3.2.1.2): packed when they fit, hashed with
// an exact fallback when they do not; never a wrong merge.

#include <gtest/gtest.h>

#include <set>

#include "render/subsample/sample_path.h"

namespace paprsek {
namespace {

SamplePath path(std::initializer_list<std::pair<uint32_t, uint32_t>> nodes) {
  SamplePath p;
  for (auto [object, lights] : nodes) {
    p.hit(object);
    for (size_t i = 0; i < 32; ++i)
      if ((lights >> i) & 1u) p.reached(i);
  }
  return p;
}

bool agreeing(const KeyLayout& layout, const SamplePath& a, const SamplePath& b) {
  return agree(layout.key(a), a, layout.key(b), b);
}

TEST(SampleKey, DistinguishesEveryLightCombinationOfFourLights) {
  const KeyLayout layout(7, 4);
  std::set<uint64_t> keys;
  for (uint32_t mask = 0; mask < 16; ++mask) {
    SampleKey k = layout.key(path({{3, mask}}));
    EXPECT_TRUE(k.exact);
    keys.insert(k.value);
  }
  EXPECT_EQ(keys.size(), 16u);
  for (uint32_t a = 0; a < 16; ++a)
    for (uint32_t b = 0; b < 16; ++b)
      EXPECT_EQ(agreeing(layout, path({{3, a}}), path({{3, b}})), a == b) << a << " " << b;
}

TEST(SampleKey, ReflectedObjectsAndMissesAreTellApart) {
  const KeyLayout layout(7, 3);
  const SamplePath direct = path({{2, 1}});
  const SamplePath reflecting = path({{2, 1}, {5, 0}});
  const SamplePath reflectingSky = path({{2, 1}, {kMissCode, 0}});
  EXPECT_FALSE(agreeing(layout, direct, reflecting));
  EXPECT_FALSE(agreeing(layout, reflecting, reflectingSky));
  EXPECT_FALSE(agreeing(layout, direct, reflectingSky));
  EXPECT_TRUE(agreeing(layout, reflecting, path({{2, 1}, {5, 0}})));
}

TEST(SampleKey, LongPathsHashAndEqualHashesAreConfirmedExactly) {
  // 1M objects and 30 lights: 51 bits a node, so two nodes do not fit.
  const KeyLayout layout(1'000'000, 30);
  const SamplePath a = path({{999'999, 0x2aaaaaaa}, {17, 5}});
  const SamplePath b = path({{999'999, 0x2aaaaaaa}, {17, 5}});
  const SamplePath c = path({{999'999, 0x2aaaaaaa}, {17, 4}});
  EXPECT_FALSE(layout.key(a).exact);
  EXPECT_TRUE(agreeing(layout, a, b));
  EXPECT_FALSE(agreeing(layout, a, c));
  // Equal hash values alone never merge: the paths are compared as well.
  SampleKey forged = layout.key(c);
  forged.value = layout.key(a).value;
  EXPECT_FALSE(agree(layout.key(a), a, forged, c));
}

TEST(SampleKey, OverflowingPathsAgreeWithNothing) {
  const KeyLayout layout(3, 1);
  SamplePath deep;
  for (int i = 0; i < kMaxPathNodes + 1; ++i) deep.hit(1);
  EXPECT_TRUE(deep.overflow);
  EXPECT_TRUE(layout.key(deep).unique);
  EXPECT_FALSE(agree(layout.key(deep), deep, layout.key(deep), deep));
  SamplePath manyLights;
  manyLights.hit(1);
  manyLights.reached(kMaxPathLights);
  EXPECT_TRUE(layout.key(manyLights).unique);
}

}  // namespace
}  // namespace paprsek
