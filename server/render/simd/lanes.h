#pragma once
// SIMD lanes written once over the lane count: the standard's data-parallel
// types (std::experimental::simd) on AVX-512 (16 floats), AVX2 (8) or
// narrower registers.

#include <experimental/simd>

#if defined(__GNUC__) && !defined(__clang__)
// GCC 12 takes the deliberately undefined register of AVX-512 intrinsics
// (_mm512_undefined_ps, under std::experimental::sqrt) for an uninitialised
// variable wherever it is inlined.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif

// GCC 12 leaves small simd operations (masked assignment, min, max) as
// out-of-line calls once a function is large; the hot kernels inline them.
#define PAPRSEK_SIMD_INLINE [[gnu::always_inline]] inline
#define PAPRSEK_SIMD_FLATTEN [[gnu::flatten]]
// The same for a lambda (after its parameter list).
#define PAPRSEK_SIMD_INLINE_LAMBDA __attribute__((always_inline))

namespace paprsek {

namespace stdx = std::experimental;

// A lane count the CPU has natively gets its native ABI, whose masks are
// vector registers; only wider packets (16 lanes on AVX2) are fixed_size,
// whose masks are bit sets that each blend converts back. Function
// templates over N therefore cannot deduce N from a vfloat<N> argument.
template <int N>
using vfloat = stdx::simd<float, stdx::simd_abi::deduce_t<float, N>>;
template <int N>
using vint = stdx::simd<int32_t, stdx::simd_abi::deduce_t<int32_t, N>>;
template <int N>
using vmask = typename vfloat<N>::mask_type;

/// The widest packet this build's CPU target runs natively.
#if defined(__AVX512F__)
inline constexpr int kNativeLanes = 16;
#elif defined(__AVX2__) || defined(__AVX__)
inline constexpr int kNativeLanes = 8;
#else
inline constexpr int kNativeLanes = 4;
#endif

template <int N>
using vimask = typename vint<N>::mask_type;

/// The same lanes as a mask over int32 lanes (libstdc++ casts masks too).
template <int N>
inline vimask<N> toIntMask(const vmask<N>& m) {
  return stdx::__proposed::static_simd_cast<vint<N>>(m);
}

template <int N>
inline vmask<N> toFloatMask(const vimask<N>& m) {
  return stdx::__proposed::static_simd_cast<vfloat<N>>(m);
}

namespace detail {

/// libstdc++ 12 keeps a fixed_size vector as a tuple of native chunks and
/// leaves stdx::min and stdx::max on it as out-of-line calls per chunk,
/// even in flattened functions; this applies f to the chunks' registers in
/// place. Where the layout differs, the standard's operation is used.
template <class Tuple, class F>
PAPRSEK_SIMD_INLINE void chunkwise(Tuple& r, const Tuple& a, const Tuple& b, F f) {
  r.first._M_data = f(a.first._M_data, b.first._M_data);
  if constexpr (Tuple::_S_tuple_size > 1) chunkwise(r.second, a.second, b.second, f);
}

template <class V>
concept ChunkedFloats = requires(V v) {
  stdx::__data(v).first._M_data;
  stdx::__data(v).second;
};

}  // namespace detail

// Lane-wise minimum and maximum with stdx::min's and stdx::max's rules
// (a < b ? a : b, a > b ? a : b; a NaN gives b). On 16-lane packets a
// masked assignment (r = b; where(a < b, r) = a) turns each comparison
// into a bit set and back before its blends, and stdx::min is a call per
// chunk: a 640x480 frame of a million spheres took 403M instructions the
// first way, 366M the second and 308M this way.
template <class V>
PAPRSEK_SIMD_INLINE V vmin(const V& a, const V& b) {
  if constexpr (detail::ChunkedFloats<V>) {
    V r;
    detail::chunkwise(stdx::__data(r), stdx::__data(a), stdx::__data(b),
                      [](auto x, auto y) { return x < y ? x : y; });
    return r;
  } else {
    return stdx::min(a, b);
  }
}

template <class V>
PAPRSEK_SIMD_INLINE V vmax(const V& a, const V& b) {
  if constexpr (detail::ChunkedFloats<V>) {
    V r;
    detail::chunkwise(stdx::__data(r), stdx::__data(a), stdx::__data(b),
                      [](auto x, auto y) { return x > y ? x : y; });
    return r;
  } else {
    return stdx::max(a, b);
  }
}

/// stdx::clamp: vmin(hi, vmax(lo, v)).
template <class V>
PAPRSEK_SIMD_INLINE V vclamp(const V& v, const V& lo, const V& hi) {
  return vmin(hi, vmax(lo, v));
}

}  // namespace paprsek
