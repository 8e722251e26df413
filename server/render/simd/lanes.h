#pragma once
// SIMD lanes written once over the lane count: the standard's data-parallel
// types (std::experimental::simd) on AVX-512 (16 floats), AVX2 (8) or
// narrower registers.

#include <experimental/simd>

#if defined(__AVX__)
#include <immintrin.h>
#endif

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

/// The chunks of a fixed_size vector, as libstdc++ 12 lays it out: a tuple
/// of native registers (and, for odd sizes, scalars at the end).
template <class V>
concept ChunkedFloats = requires(V v) {
  stdx::__data(v).first;
  stdx::__data(v).second;
};

template <class Tuple, class F>
PAPRSEK_SIMD_INLINE void eachChunk(Tuple& r, const Tuple& a, const Tuple& b, F f) {
  if constexpr (requires { r.first._M_data; })
    r.first._M_data = f(a.first._M_data, b.first._M_data);
  else
    r.first = f(a.first, b.first);
  if constexpr (Tuple::_S_tuple_size > 1) eachChunk(r.second, a.second, b.second, f);
}

/// f(a, b) lane-wise on the chunks' registers in place: libstdc++ 12
/// leaves stdx::min and stdx::max on fixed_size vectors as an out-of-line
/// call per chunk, even inside flattened functions.
template <class V, class F>
PAPRSEK_SIMD_INLINE V chunkwise(const V& a, const V& b, F f) {
  V r;
  eachChunk(stdx::__data(r), stdx::__data(a), stdx::__data(b), f);
  return r;
}

}  // namespace detail

// Lane-wise minimum and maximum with stdx::min's and stdx::max's rules
// (a < b ? a : b, a > b ? a : b; a NaN gives b); native vectors use those.
// On 16-lane packets a masked assignment (r = b; where(a < b, r) = a)
// turns each comparison into a bit set and back before its blends: in a
// 640x480 frame of a million spheres stdx::min took 7 % fewer instructions
// than that, and the chunks' registers 16 % fewer than stdx::min.
template <class V>
PAPRSEK_SIMD_INLINE V vmin(const V& a, const V& b) {
  if constexpr (detail::ChunkedFloats<V>)
    return detail::chunkwise(a, b, [](auto x, auto y) { return x < y ? x : y; });
  else
    return stdx::min(a, b);
}

template <class V>
PAPRSEK_SIMD_INLINE V vmax(const V& a, const V& b) {
  if constexpr (detail::ChunkedFloats<V>)
    return detail::chunkwise(a, b, [](auto x, auto y) { return x > y ? x : y; });
  else
    return stdx::max(a, b);
}

namespace detail {

/// A 16-lane vector of two AVX registers (fixed_size on AVX2).
template <class V>
concept TwoAvxChunks = ChunkedFloats<V> && sizeof(V) == 64 && requires(V v) {
  stdx::__data(v).second.first._M_data;
};

/// The two registers of `v` folded into one float by `op`, a lane-wise
/// minimum or maximum of __m256 and of __m128 alike.
#if defined(__AVX__)
template <class V, class Op>
PAPRSEK_SIMD_INLINE float foldChunks(const V& v, Op op) {
  const auto& d = stdx::__data(v);
  const __m256 m = op(d.first._M_data, d.second.first._M_data);
  __m128 x = op(_mm256_castps256_ps128(m), _mm256_extractf128_ps(m, 1));
  x = op(x, _mm_movehl_ps(x, x));
  return _mm_cvtss_f32(op(x, _mm_shuffle_ps(x, x, 1)));
}

struct MinOp {
  __m256 operator()(__m256 a, __m256 b) const { return _mm256_min_ps(a, b); }
  __m128 operator()(__m128 a, __m128 b) const { return _mm_min_ps(a, b); }
};

struct MaxOp {
  __m256 operator()(__m256 a, __m256 b) const { return _mm256_max_ps(a, b); }
  __m128 operator()(__m128 a, __m128 b) const { return _mm_max_ps(a, b); }
};
#endif

}  // namespace detail

// Horizontal minimum and maximum. On 16-lane packets libstdc++ 12 calls an
// out-of-line reduction per chunk; here the two registers are folded
// (scene 1 at 1280x720: 2 % fewer instructions a frame).
template <class V>
PAPRSEK_SIMD_INLINE float vhmin(const V& v) {
#if defined(__AVX__)
  if constexpr (detail::TwoAvxChunks<V>) return detail::foldChunks(v, detail::MinOp{});
#endif
  return stdx::hmin(v);
}

template <class V>
PAPRSEK_SIMD_INLINE float vhmax(const V& v) {
#if defined(__AVX__)
  if constexpr (detail::TwoAvxChunks<V>) return detail::foldChunks(v, detail::MaxOp{});
#endif
  return stdx::hmax(v);
}

/// stdx::clamp: vmin(hi, vmax(lo, v)).
template <class V>
PAPRSEK_SIMD_INLINE V vclamp(const V& v, const V& lo, const V& hi) {
  return vmin(hi, vmax(lo, v));
}

}  // namespace paprsek
