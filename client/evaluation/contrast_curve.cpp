#include "murk/client/evaluation/contrast_curve.h"

#include <limits>

namespace murk::evaluation {

std::vector<ContrastBin> rates_by_contrast(const std::vector<EvaluatedSequence>& seqs, int* unmeasured) {
  std::vector<ContrastBin> bins;
  auto bin = [&](double lo, double hi, std::string label) {
    ContrastBin b;
    b.lo = lo;
    b.hi = hi;
    b.label = std::move(label);
    bins.push_back(b);
  };
  bin(0.0, 1.0, "0-1");
  for (double lo = 1.0; lo < 64.0; lo *= 2.0) bin(lo, 2.0 * lo, std::to_string(int(lo)) + "-" + std::to_string(int(2.0 * lo)));
  bin(64.0, std::numeric_limits<double>::infinity(), "64+");
  int none = 0;
  for (const auto& s : seqs)
    for (const auto& f : s.frames) {
      if (f.match.truth != TruthKind::visible) continue;
      if (!f.contrast_to_noise) {
        ++none;
        continue;
      }
      for (auto& b : bins)
        if (*f.contrast_to_noise >= b.lo && *f.contrast_to_noise < b.hi) {
          ++b.visible;
          b.correct += f.has_centreline() && f.match.correct;
          break;
        }
    }
  for (auto& b : bins)
    if (b.visible > 0) b.detection_rate = double(b.correct) / b.visible;
  if (unmeasured) *unmeasured = none;
  return bins;
}

}  // namespace murk::evaluation
