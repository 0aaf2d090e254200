#pragma once
// Detection rate against the followed cable's contrast-to-noise ratio
// (docs/evaluation.md), pooled over every visible frame of a campaign: the
// curve a vision team sets beside its own field data.

#include <optional>
#include <string>
#include <vector>

#include "murk/client/evaluation/sequence_evaluator.h"

namespace murk::evaluation {

struct ContrastBin {
  double lo = 0.0, hi = 0.0;  // [lo, hi) of the contrast-to-noise ratio; hi infinite for the last
  std::string label;          // "2-4", "64+"
  int visible = 0, correct = 0;
  std::optional<double> detection_rate;
};

// Octave bins [0, 1), [1, 2), [2, 4), ... [32, 64), [64, inf): a ratio
// spans orders of magnitude between frames. Visible frames without a
// measured ratio (version-1 truth) fall in none; `unmeasured` counts them.
std::vector<ContrastBin> rates_by_contrast(const std::vector<EvaluatedSequence>& seqs, int* unmeasured = nullptr);

}  // namespace murk::evaluation
