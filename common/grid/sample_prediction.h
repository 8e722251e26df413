#pragma once
// Predictive coding of the grid's sample values (docs/GRID.md, "Wire
// form"): each value travels as its difference from a prediction made of
// earlier samples in canonical order (canonical_order.h), so smooth
// regions cost a few bits a sample. The encoder and the decoder walk the
// samples through the same function; only what they do with each
// prediction differs.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "grid/canonical_order.h"

namespace paprsek::grid {

/// Predicts sample i's value from the values of earlier samples. Samples
/// that do not carry the value (`present` false, such as untextured ones
/// for texture coordinates) are skipped; a predictor that names one of
/// them falls back to the last value that was present. `present` must not
/// change while the prediction is in use.
class SamplePrediction {
 public:
  SamplePrediction(const std::vector<Predictor>& predictors, const std::vector<bool>& present)
      : predictors_(predictors),
        present_(present),
        allPresent_(std::find(present.begin(), present.end(), false) == present.end()) {}

  bool everyOnePresent() const { return allPresent_; }

  /// Calls code(i, prediction) for every present sample in order; code
  /// reads or writes values[i]. values has one entry per sample.
  template <class Code>
  void walk(std::vector<int64_t>& values, Code&& code) const {
    // Every sample carries a colour: that walk needs no presence tests.
    if (allPresent_) return walkPresent<true>(values, code);
    walkPresent<false>(values, code);
  }

 private:
  template <bool kAll, class Code>
  void walkPresent(std::vector<int64_t>& values, Code& code) const {
    int64_t last = 0;
    for (size_t i = 0; i < values.size(); ++i) {
      if (!kAll && !present_[i]) continue;
      const Predictor& p = predictors_[i];
      code(i, kAll || parentsPresent(p) ? predict(p, values, last) : last);
      last = values[i];
    }
  }

  bool parentsPresent(const Predictor& p) const {
    static constexpr int kParents[] = {0, 1, 3, 2, 4};  // by Predictor::Kind
    for (int k = 0; k < kParents[p.kind]; ++k)
      if (!present_[p.from[size_t(k)]]) return false;
    return true;
  }

  static int64_t predict(const Predictor& p, const std::vector<int64_t>& v, int64_t last) {
    const auto at = [&](int k) { return v[p.from[size_t(k)]]; };
    switch (p.kind) {
      case Predictor::None:
        return last;
      case Predictor::One:
        return at(0);
      case Predictor::Mean2:
        return (at(0) + at(1) + 1) >> 1;
      case Predictor::Mean4:
        return (at(0) + at(1) + at(2) + at(3) + 2) >> 2;
      case Predictor::Median:
        return median(at(0), at(1), at(2));
    }
    return last;
  }

  // LOCO-I's edge-detecting predictor from the left, upper and upper-left.
  static int64_t median(int64_t left, int64_t up, int64_t corner) {
    if (corner >= std::max(left, up)) return std::min(left, up);
    if (corner <= std::min(left, up)) return std::max(left, up);
    return left + up - corner;
  }

  const std::vector<Predictor>& predictors_;
  const std::vector<bool>& present_;
  bool allPresent_;
};

}  // namespace paprsek::grid
