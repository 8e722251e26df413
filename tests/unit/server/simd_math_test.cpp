#include "render/simd/math.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace paprsek {
namespace {

TEST(SimdMath, PowMatchesTheStandardLibrary) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> base(0, 1), exponent(1, 300);
  double worst = 0;
  for (int i = 0; i < 20000; ++i) {
    vfloat<16> x([&](int) { return base(rng); }), y([&](int) { return exponent(rng); });
    vfloat<16> r = powPositive<16>(x, y);
    for (int lane = 0; lane < 16; ++lane) {
      double expected = std::pow(double(x[lane]), double(y[lane]));
      double err = std::fabs(double(r[lane]) - expected);
      worst = std::max(worst, err / std::max(expected, 1e-6));  // relative, absolute near 0
    }
  }
  EXPECT_LT(worst, 2e-5);
}

TEST(SimdMath, WholePowersMatchTheStandardLibraryAndFlushTinyResults) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> base(0, 1);
  for (unsigned n : {1u, 2u, 3u, 20u, 40u, 60u, 80u, 120u, 255u, 256u}) {
    double worst = 0;
    for (int i = 0; i < 2000; ++i) {
      vfloat<16> x([&](int) { return base(rng); });
      vfloat<16> r = powWhole<16>(x, n);
      for (int lane = 0; lane < 16; ++lane) {
        const double expected = std::pow(double(x[lane]), double(n));
        const float got = r[lane];
        EXPECT_TRUE(got == 0 || std::isnormal(got)) << x[lane] << "^" << n;
        if (expected < 0x1p-120) continue;  // flushed or not: invisible either way
        worst = std::max(worst, std::fabs(double(got) - expected) / expected);
      }
    }
    EXPECT_LT(worst, 2e-5) << "n = " << n;
  }
  vfloat<4> edge([](int i) { return i == 0 ? 0.0f : (i == 1 ? 1.0f : (i == 2 ? 0.5f : 1e-20f)); });
  vfloat<4> p = powWhole<4>(edge, 40);
  EXPECT_EQ(p[0], 0.0f);
  EXPECT_EQ(p[1], 1.0f);
  EXPECT_EQ(p[2], std::ldexp(1.0f, -40));  // exact: powers of two
  EXPECT_EQ(p[3], 0.0f);
}

TEST(SimdMath, Log2AndExp2AtExactPoints) {
  vfloat<8> x([](int i) { return float(1 << i); });
  vfloat<8> l = log2Positive<8>(x);
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(l[i], float(i), 1e-6);
  vfloat<8> e = exp2Fast<8>(vfloat<8>([](int i) { return float(i) - 3.5f; }));
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(e[i], std::exp2(float(i) - 3.5f), 1e-6 * e[i]);
  vfloat<4> edge([](int i) { return i == 0 ? 0.0f : (i == 1 ? -1.0f : (i == 2 ? 1.0f : 1e-20f)); });
  vfloat<4> p = powPositive<4>(edge, vfloat<4>(40.0f));
  EXPECT_EQ(p[0], 0.0f);
  EXPECT_EQ(p[1], 0.0f);
  EXPECT_FLOAT_EQ(p[2], 1.0f);
  EXPECT_EQ(p[3], 0.0f);
}

// The folded reductions of 16-lane packets give the library's on every
// width, wherever the extreme lane is.
template <int N>
void checkReductions() {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-100, 100);
  for (int round = 0; round < 200; ++round) {
    vfloat<N> v([&](int) { return u(rng); });
    v[round % N] = round % 2 ? 1e30f : -1e30f;
    EXPECT_EQ(vhmin(v), stdx::hmin(v));
    EXPECT_EQ(vhmax(v), stdx::hmax(v));
  }
}

TEST(SimdMath, HorizontalMinimumAndMaximumOfEveryWidth) {
  checkReductions<4>();
  checkReductions<8>();
  checkReductions<16>();
}

}  // namespace
}  // namespace paprsek
