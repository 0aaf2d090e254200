#include "murk/core/solver/voxel_closure.h"

#include <cmath>

namespace murk::solver {

namespace {
// The weight that makes axis a's constraint tight for a given D.
double theta_at(double c, double d) { return 0.5 * (1.0 + std::sqrt(std::max(0.0, 1.0 - 4.0 * c / d))); }
}  // namespace

ClosureWeights positive_closure(const std::array<double, 3>& c, double sigma_t) {
  // Each theta_a(D) rises with D, so D - sigma_t - sum_b c_b / theta_b(D) rises
  // with D and has one root between sigma_t + sum c (every theta 1) and
  // sigma_t + 2 sum c (every theta 1/2).
  const double c_sum = c[0] + c[1] + c[2];
  double lo = sigma_t + c_sum, hi = sigma_t + 2.0 * c_sum;
  auto excess = [&](double d) {
    double k = 0.0;
    for (double ca : c) k += ca / theta_at(ca, d);
    return d - sigma_t - k;
  };
  if (excess(hi) > 0.0 && c_sum > 0.0)
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (excess(mid) > 0.0 ? hi : lo) = mid;
    }
  // The upper end: its weights are a little larger than the root's, and D
  // computed from them is at most hi, so every constraint holds.
  ClosureWeights w;
  for (int a = 0; a < 3; ++a) w.theta[a] = c_sum > 0.0 ? theta_at(c[a], hi) : 1.0;
  return w;
}

ClosureTable::ClosureTable(const std::array<double, 3>& c, double sigma_min, double sigma_max) {
  const int n = sigma_max > sigma_min ? kEntries : 1;
  const double step = n > 1 ? (sigma_max - sigma_min) / (n - 1) : 0.0;
  entries_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    // A hair above the entry's sigma, so that rounding the index in single
    // precision never picks weights looser than the voxel needs.
    const double sigma = (sigma_min + step * i) * (1.0 + 1e-6);
    const ClosureWeights w = positive_closure(c, sigma);
    ClosureEntry& e = entries_[static_cast<std::size_t>(i)];
    e.k_sum = 0.0f;
    for (int a = 0; a < 3; ++a) {
      e.k[a] = static_cast<float>(c[a] / w.theta[a]);
      e.inv_theta[a] = static_cast<float>(1.0 / w.theta[a]);
      e.carry[a] = static_cast<float>(1.0 / w.theta[a] - 1.0);
      e.k_sum += e.k[a];
    }
  }
  lo_ = static_cast<float>(sigma_min);
  inv_step_ = step > 0.0 ? static_cast<float>(1.0 / step) : 0.0f;
  last_ = n - 1;
}

}  // namespace murk::solver
