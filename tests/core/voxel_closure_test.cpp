#include "murk/core/solver/voxel_closure.h"

#include <gtest/gtest.h>

#include <random>

using murk::solver::ClosureEntry;
using murk::solver::ClosureTable;
using murk::solver::ClosureWeights;
using murk::solver::positive_closure;

namespace {

// The weight of inflow b in outflow a (voxel_closure.h): o_a = L / theta_a -
// (1 / theta_a - 1) f_a, L = (S + sum k f) / D.
double outflow_weight(const ClosureWeights& w, const std::array<double, 3>& c, double sigma, int a, int b) {
  double d = sigma;
  for (int i = 0; i < 3; ++i) d += c[i] / w.theta[i];
  const double from_mean = (c[b] / w.theta[b]) / d / w.theta[a];
  return a == b ? from_mean - (1.0 / w.theta[a] - 1.0) : from_mean;
}

std::array<double, 3> random_rates(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::array<double, 3> c{};
  for (double& ci : c) ci = std::pow(10.0, -3.0 + 4.0 * u(rng)) * (u(rng) < 0.1 ? 0.0 : 1.0);
  if (c[0] + c[1] + c[2] == 0.0) c[2] = 1.0;
  return c;
}

}  // namespace

TEST(VoxelClosure, DiagonalInVacuumIsTwoThirds) {
  // Equal rates on every axis and no extinction: theta (1 - theta) = c / (3 c / theta)
  // gives theta = 2/3 exactly.
  const ClosureWeights w = positive_closure({2.0, 2.0, 2.0}, 0.0);
  for (double t : w.theta) EXPECT_NEAR(t, 2.0 / 3.0, 1e-9) << "the analytic fixed point";
}

TEST(VoxelClosure, OneAxisIsDiamondDifference) {
  // Along one axis, and optically thinner than 2 per crossing, diamond
  // difference is already positive (its weight 4c / (sigma + 2c) - 1 >= 0).
  const ClosureWeights w = positive_closure({0.0, 0.0, 1.0}, 1.5);
  EXPECT_DOUBLE_EQ(w.theta[2], 0.5);
}

TEST(VoxelClosure, ThickVoxelTendsToTheStepScheme) {
  const ClosureWeights w = positive_closure({1.0, 0.5, 0.2}, 1e5);
  for (double t : w.theta) EXPECT_GT(t, 0.999) << "an optically thick voxel keeps no memory of its inflow";
}

TEST(VoxelClosure, OutflowsArePositiveAndTheWeightsSmallest) {
  std::mt19937 rng(20261224);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n = 0; n < 20000; ++n) {
    const auto c = random_rates(rng);
    const double sigma = u(rng) < 0.1 ? 0.0 : std::pow(10.0, -3.0 + 5.0 * u(rng));
    const ClosureWeights w = positive_closure(c, sigma);
    double d = sigma;
    for (int i = 0; i < 3; ++i) d += c[i] / w.theta[i];
    for (int a = 0; a < 3; ++a) {
      ASSERT_GE(w.theta[a], 0.5);
      ASSERT_LE(w.theta[a], 1.0);
      for (int b = 0; b < 3; ++b) {
        ASSERT_GE(outflow_weight(w, c, sigma, a, b), -1e-9)
            << "c " << c[0] << " " << c[1] << " " << c[2] << " sigma " << sigma << " axes " << a << b;
      }
      // Smallest: an axis above 1/2 sits on its constraint (to the bisection's
      // resolution), or nothing would stop it moving closer to diamond difference.
      if (w.theta[a] > 0.5 + 1e-6 && c[a] > 0.0) {
        EXPECT_NEAR(w.theta[a] * (1.0 - w.theta[a]), c[a] / d, 1e-6 * c[a] / d + 1e-12) << "axis " << a;
      }
    }
  }
}

TEST(VoxelClosure, BalanceHoldsWhateverTheWeights) {
  // sum_a c_a (o_a - f_a) + sigma L = S for the closure's L and o.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n = 0; n < 1000; ++n) {
    const auto c = random_rates(rng);
    const double sigma = 3.0 * u(rng), s = u(rng);
    const std::array<double, 3> f{u(rng), u(rng), u(rng)};
    const ClosureWeights w = positive_closure(c, sigma);
    double num = s, den = sigma;
    for (int a = 0; a < 3; ++a) {
      num += c[a] / w.theta[a] * f[a];
      den += c[a] / w.theta[a];
    }
    const double l = num / den;
    double lhs = sigma * l;
    for (int a = 0; a < 3; ++a) lhs += c[a] * ((l - (1.0 - w.theta[a]) * f[a]) / w.theta[a] - f[a]);
    EXPECT_NEAR(lhs, s, 1e-12 * (1.0 + s + f[0] + f[1] + f[2]) * (1.0 + c[0] + c[1] + c[2]))
        << "the voxel's balance";
  }
}

TEST(VoxelClosure, TableIsPositiveAcrossItsRange) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n = 0; n < 200; ++n) {
    const auto c = random_rates(rng);
    const double lo = 0.05 * u(rng), hi = lo + 10.0 * u(rng);
    const ClosureTable table(c, lo, hi);
    for (int m = 0; m < 100; ++m) {
      const float sigma = static_cast<float>(lo + (hi - lo) * u(rng));
      const ClosureEntry& e = table.at(sigma);
      const double d = double(sigma) + double(e.k_sum);
      // The self weight; the cross weights k_b / (D theta_a) are positive by construction.
      for (int a = 0; a < 3; ++a) {
        ASSERT_GE(double(e.k[a]) / d * double(e.inv_theta[a]) - double(e.carry[a]), -1e-5)
            << "sigma " << sigma << " in [" << lo << ", " << hi << "] axis " << a;
      }
    }
  }
}
