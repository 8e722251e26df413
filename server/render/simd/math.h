#pragma once
// Vectorised log2, exp2 and pow for the SIMD shading path. The standard's
// data-parallel maths falls back to one scalar call per lane; these stay
// on the vector registers with relative errors below 1e-6.

#include <cmath>
#include <cstdint>

#include "render/simd/lanes.h"

namespace paprsek {

template <int N>
vint<N> asInt(const vfloat<N>& v) {
  return stdx::__proposed::simd_bit_cast<vint<N>>(v);  // libstdc++'s bit cast for simd
}

template <int N>
vfloat<N> asFloat(const vint<N>& v) {
  return stdx::__proposed::simd_bit_cast<vfloat<N>>(v);
}

/// log2 of positive, finite x (others: unspecified).
template <int N>
vfloat<N> log2Positive(const vfloat<N>& x) {
  // x = m * 2^e with m in [sqrt(1/2), sqrt(2)); ln m = 2 atanh(s), s = (m-1)/(m+1).
  const vint<N> bits = asInt<N>(x);
  vint<N> e = ((bits >> 23) & 0xff) - 127;
  vfloat<N> m = asFloat<N>((bits & 0x007fffff) | 0x3f800000);  // [1, 2)
  const vmask<N> high = m > 1.41421356f;
  where(high, m) = m * 0.5f;
  where(toIntMask<N>(high), e) = e + 1;
  const vfloat<N> s = (m - 1.0f) / (m + 1.0f), s2 = s * s;
  const vfloat<N> series =
      1.0f +
      s2 * (1.0f / 3 + s2 * (1.0f / 5 + s2 * (1.0f / 7 + s2 * (1.0f / 9 + s2 * (1.0f / 11)))));
  constexpr float kTwoOverLn2 = 2.8853900817779268f;  // 2 / ln 2
  return stdx::static_simd_cast<vfloat<N>>(e) + s * series * kTwoOverLn2;
}

/// 2^y, flushing to 0 below 2^-126 and saturating to +inf above 2^128.
template <int N>
vfloat<N> exp2Fast(vfloat<N> y) {
  y = vclamp(y, vfloat<N>(-126.0f), vfloat<N>(128.0f));
  const vfloat<N> whole = stdx::round(y);
  const vfloat<N> f = (y - whole) * 0.69314718055994531f;  // in [-ln2/2, ln2/2]
  const vfloat<N> p =
      1.0f +
      f * (1.0f + f * (0.5f + f * (1.0f / 6 +
                                   f * (1.0f / 24 +
                                        f * (1.0f / 120 + f * (1.0f / 720 + f * (1.0f / 5040)))))));
  const vint<N> e = stdx::static_simd_cast<vint<N>>(whole);
  vfloat<N> scaled = p * asFloat<N>((vclamp(e, vint<N>(-126), vint<N>(127)) + 127) << 23);
  where(y <= -126.0f, scaled) = 0.0f;
  where(y >= 128.0f, scaled) = std::numeric_limits<float>::infinity();
  return scaled;
}

/// x^y for x > 0 (the Phong highlight (R.V)^shininess); 0 for x <= 0.
template <int N>
vfloat<N> powPositive(const vfloat<N>& x, const vfloat<N>& y) {
  vfloat<N> r = exp2Fast<N>(y * log2Positive<N>(vmax(x, vfloat<N>(1e-30f))));
  where(x <= 0.0f, r) = 0.0f;
  return r;
}

/// x^n for a whole n >= 1 and x >= 0, by squaring: about 2 log2(n)
/// multiplications, a relative error of about n / 2^24. Flushes to 0 where
/// x^n would fall below 2^-126, as exp2Fast does, so that no product is
/// subnormal.
template <int N>
vfloat<N> powWhole(vfloat<N> x, unsigned n) {
  const float smallest = std::exp2(-126.0f / float(n));  // from here every product is normal
  where(x < smallest, x) = 0.0f;
  vfloat<N> r(1.0f);
  for (;;) {
    if (n & 1) r *= x;
    n >>= 1;
    if (n == 0) return r;
    x *= x;
  }
}

}  // namespace paprsek
