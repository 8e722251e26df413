#pragma once
// Predictive coding of the grid's sample values (docs/GRID.md, "Wire
// form"): each value travels as its difference from a prediction made of
// earlier samples in canonical order (canonical_order.h), so smooth
// regions cost a few bits a sample. The encoder and the decoder walk the
// samples through the same function; only what they do with each
// prediction differs.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "grid/canonical_order.h"

namespace paprsek::grid {

/// Predicts sample i's value from the values of earlier samples. Samples
/// that do not carry the value (`present` false, such as untextured ones
/// for texture coordinates) are skipped; a predictor that names one of
/// them falls back to the last value that was present.
class SamplePrediction {
 public:
  SamplePrediction(const std::vector<Predictor>& predictors, const std::vector<bool>& present)
      : predictors_(predictors),
        allPresent_(std::find(present.begin(), present.end(), false) == present.end()) {
    if (allPresent_) return;
    // The present samples and whether each one's predictor may be used,
    // worked out once: a prediction serves every field of its samples.
    for (size_t i = 0; i < present.size(); ++i)
      if (present[i]) steps_.push_back({uint32_t(i), parentsPresent(predictors[i], present)});
  }

  /// Calls code(i, predicted) for every present sample i in order, where
  /// predicted[f] predicts rows[i * N + f] from the values code has stored
  /// there for earlier samples: N fields of the samples walked at once,
  /// stored sample by sample so that a prediction reads its parents'
  /// fields side by side (of 32 or 64 bits; predictions are made in 64).
  template <size_t N, class T, class Code>
  void walk(T* rows, Code&& code) const {
    std::array<int64_t, N> last{}, predicted;
    const auto step = [&](size_t i, bool usePredictor) {
      if (usePredictor)
        predict(predictors_[i], rows, last, predicted);
      else
        predicted = last;
      code(i, predicted);
      for (size_t f = 0; f < N; ++f) last[f] = rows[i * N + f];
    };
    if (allPresent_) {  // colours: every sample carries one, no presence to test
      for (size_t i = 0; i < predictors_.size(); ++i) step(i, true);
      return;
    }
    for (const Step& s : steps_) step(size_t(s.sample), s.predicted);
  }

  /// One field: code(i, prediction) reads or writes values[i].
  template <class Code>
  void walk(std::vector<int64_t>& values, Code&& code) const {
    walk<1>(values.data(),
            [&](size_t i, const std::array<int64_t, 1>& predicted) { code(i, predicted[0]); });
  }

  /// How many samples there are, present or not.
  size_t sampleCount() const { return predictors_.size(); }

 private:
  struct Step {
    uint32_t sample;
    bool predicted;  // every sample its predictor names is present
  };

  static bool parentsPresent(const Predictor& p, const std::vector<bool>& present) {
    static constexpr int kParents[] = {0, 1, 3, 2, 4};  // by Predictor::Kind
    for (int k = 0; k < kParents[p.kind]; ++k)
      if (!present[p.from[size_t(k)]]) return false;
    return true;
  }

  // One switch on the predictor for all N fields.
  template <size_t N, class T>
  static void predict(const Predictor& p, const T* rows, const std::array<int64_t, N>& last,
                      std::array<int64_t, N>& out) {
    const auto each = [&](auto&& value) {
      for (size_t f = 0; f < N; ++f)
        out[f] = value([&](int k) { return int64_t(rows[size_t(p.from[size_t(k)]) * N + f]); });
    };
    switch (p.kind) {
      case Predictor::None:
        out = last;
        return;
      case Predictor::One:
        return each([](auto at) { return at(0); });
      case Predictor::Mean2:
        return each([](auto at) { return (at(0) + at(1) + 1) >> 1; });
      case Predictor::Mean4:
        return each([](auto at) { return (at(0) + at(1) + at(2) + at(3) + 2) >> 2; });
      case Predictor::Median:
        return each([](auto at) { return median(at(0), at(1), at(2)); });
    }
    out = last;
  }

  // LOCO-I's edge-detecting predictor from the left, upper and upper-left.
  static int64_t median(int64_t left, int64_t up, int64_t corner) {
    if (corner >= std::max(left, up)) return std::min(left, up);
    if (corner <= std::min(left, up)) return std::max(left, up);
    return left + up - corner;
  }

  const std::vector<Predictor>& predictors_;
  bool allPresent_;
  std::vector<Step> steps_;  // when some sample is absent
};

}  // namespace paprsek::grid
