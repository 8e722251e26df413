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

  bool everyOnePresent() const { return allPresent_; }

  /// Calls code(i, prediction) for every present sample in order; code
  /// reads or writes values[i]. values has one entry per sample.
  template <class Code>
  void walk(std::vector<int64_t>& values, Code&& code) const {
    int64_t last = 0;
    if (allPresent_) {  // colours: every sample carries one, no presence to test
      for (size_t i = 0; i < values.size(); ++i) {
        code(i, predict(predictors_[i], values, last));
        last = values[i];
      }
      return;
    }
    for (const Step& s : steps_) {
      code(size_t(s.sample), s.predicted ? predict(predictors_[s.sample], values, last) : last);
      last = values[s.sample];
    }
  }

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
  bool allPresent_;
  std::vector<Step> steps_;  // when some sample is absent
};

}  // namespace paprsek::grid
