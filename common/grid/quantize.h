#pragma once
// How sample values travel in a grid's wire form (grid_codec.h), as
// inline functions: a renderer quantises eleven values of every sample it
// makes, and a call for each cost it more than the arithmetic.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "grid/grid_frame.h"

namespace paprsek::grid {

inline constexpr float kFixedScale = 4096.0f;
inline constexpr float kCoordinateScale = 65536.0f;

namespace detail {

/// std::lround (halves away from zero) of a magnitude below 2^31, without
/// the library call and without a branch on the fraction, which no
/// predictor guesses. Adding the float just below a half rounds exactly as
/// std::round does (checked on every float), where adding a half would
/// round 0.49999997 up.
inline int32_t roundMagnitude(float a) { return int32_t(a + 0.49999997f); }

}  // namespace detail

/// A texture coordinate or depth as signed 16.16 fixed point, clamped to
/// +-16383 (textures repeat long before that).
inline int32_t coordinateToFixed(float t) {
  const float x = std::clamp(t, -16383.0f, 16383.0f) * kCoordinateScale;
  const int32_t magnitude = detail::roundMagnitude(std::fabs(x));
  return x < 0 ? -magnitude : magnitude;
}

/// Colour channels travel as unsigned 12.4 fixed point: 1/4096 steps in
/// [0, 16). The renderer stores sample colours quantised like this, so the
/// grid it reconstructs itself is the one every receiver reconstructs.
inline float quantizeChannel(float c) {
  // In this order std::max gives 0 for NaN too.
  const float fixed = std::min(65535.0f, std::max(0.0f, c * kFixedScale));
  return float(detail::roundMagnitude(fixed)) / kFixedScale;
}

inline Rgb quantize(Rgb c) {
  return {quantizeChannel(c.r), quantizeChannel(c.g), quantizeChannel(c.b)};
}

/// Texture coordinates travel as coordinateToFixed makes them.
inline float quantizeCoordinate(float t) {
  if (!(t == t)) return 0;
  return float(coordinateToFixed(t)) / kCoordinateScale;
}

/// View depths travel like coordinates, clamped to [1/65536, 16383]: never 0.
inline float quantizeDepth(float z) {
  constexpr float kNearest = 1 / kCoordinateScale;
  return quantizeCoordinate(z > kNearest ? z : kNearest);  // NaN too
}

}  // namespace paprsek::grid
