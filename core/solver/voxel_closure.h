#pragma once
// How a sweep closes one voxel's balance for one ordinate.
//
// With c_a = |omega_a| / d_a for the axes a = x, y, z, the voxel's balance is
//   sum_a c_a (o_a - f_a) + sigma_t L = S,
// f_a the radiance entering through the upwind face of axis a, o_a the one
// leaving through the downwind face, L the voxel's mean and S its source. A
// closure per axis, L = theta_a o_a + (1 - theta_a) f_a, completes it:
//   L = (S + sum_a k_a f_a) / (sigma_t + sum_a k_a),  k_a = c_a / theta_a,
//   o_a = L / theta_a - (1 / theta_a - 1) f_a.
// theta = 1/2 is diamond difference, second order in the voxel; theta = 1 is
// the step scheme, first order. Diamond difference alone is not positive in
// 3-D: o_a takes f_a with the weight 4 c_a / (sigma_t + 2 sum c) - 1, near -1
// on an axis the ordinate crosses at a grazing angle, so an error there is
// handed on without damping and the periodic sides return it (source
// iteration then stalls). The weights here are the smallest theta_a >= 1/2 that
// keep every weight in o_a non-negative:
//   theta_a (1 - theta_a) <= c_a / D,  D = sigma_t + sum_b c_b / theta_b,
// so the sweep is linear, positive and conservative, and second order where
// the voxel allows it.

#include <algorithm>
#include <array>
#include <vector>

namespace murk::solver {

struct ClosureWeights {
  std::array<double, 3> theta{0.5, 0.5, 0.5};
};

// The smallest positive weights for crossing rates c (1/m) and sigma_t (1/m).
ClosureWeights positive_closure(const std::array<double, 3>& c, double sigma_t);

// One entry of an ordinate's closure table, in the sweep's single precision.
struct ClosureEntry {
  float k[3];         // c_a / theta_a
  float k_sum;        // k_x + k_y + k_z
  float inv_theta[3]; // 1 / theta_a
  // 1 / theta_a - 1, rounded from double: near theta = 1 it is small, and
  // taking it from the float inv_theta would lose its digits.
  float carry[3];
};

// An ordinate's closures over the band's range of sigma_t. The weights only
// tighten as sigma_t grows, so each entry is computed at the top of its
// interval and stays positive for every sigma_t below it.
class ClosureTable {
 public:
  static constexpr int kEntries = 64;
  ClosureTable() = default;
  ClosureTable(const std::array<double, 3>& c, double sigma_min, double sigma_max);
  // The entry for sigma_t, which must lie in [sigma_min, sigma_max].
  const ClosureEntry& at(float sigma_t) const {
    const int i = static_cast<int>(std::max(0.0f, (sigma_t - lo_) * inv_step_) + 0.999999f);
    return entries_[static_cast<std::size_t>(i < last_ ? i : last_)];
  }
  const ClosureEntry& single() const { return entries_.front(); }

 private:
  std::vector<ClosureEntry> entries_;
  float lo_ = 0.0f, inv_step_ = 0.0f;
  int last_ = 0;
};

}  // namespace murk::solver
