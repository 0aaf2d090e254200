#include "murk/core/optics/forward_peak.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

using namespace murk::optics;

namespace {
constexpr double kPi = std::numbers::pi;

// 2 pi times the integral of f(theta) sin(theta) over [a, b], in log(theta)
// (midpoint rule on 4000 panels): the peaks are narrow.
template <class F>
double solid_integral(F f, double a, double b) {
  const int n = 4000;
  double s = 0.0;
  for (int i = 0; i < n; ++i) {
    const double t0 = a * std::pow(b / a, double(i) / n), t1 = a * std::pow(b / a, double(i + 1) / n);
    const double t = std::sqrt(t0 * t1);
    s += f(t) * 2 * kPi * (std::cos(t0) - std::cos(t1));
  }
  return s;
}
}  // namespace

TEST(DeltaMPeak, HoldsTheCutShare) {
  // HG g: chi_l = g^l, so delta-M of order 1 cuts f = g^2; the peak holds
  // exactly that (the share K' = c - f b lets through), for Petzold's
  // measured function too. Nothing is behind.
  const double g = 0.9;
  const PhaseFunction petzold = PhaseFunction::petzold();
  for (const auto& [p, f] : {std::pair{PhaseFunction::henyey_greenstein(g), g * g},
                             std::pair{petzold, petzold.legendre_moments(2)[2]}}) {
    const DeltaMPeak peak(p, 1, f);
    const double mass = solid_integral([&](double t) { return peak.peak(t); }, 1e-7, kPi);
    EXPECT_NEAR(mass, f, 0.005 * f) << "the peak holds the cut share";
    EXPECT_EQ(peak.peak(0.6 * kPi), 0.0) << "nothing behind";
  }
}

TEST(DeltaMPeak, RestIsNonNegativeAndAddsUpToP) {
  // The veil scatters with the rest: it must stay a (non-negative) phase
  // function, and rest + peak must be p, for a peaked analytic and a measured one.
  for (const PhaseFunction& p : {PhaseFunction::henyey_greenstein(0.95), PhaseFunction::petzold()}) {
    const std::vector<double> chi = p.legendre_moments(2);
    const DeltaMPeak peak(p, 1, chi[2]);
    for (double t = 1e-6; t < kPi; t *= 1.3) {
      EXPECT_GE(peak.rest(t), 0.0) << "theta " << t;
      EXPECT_NEAR(peak.rest(t) + peak.peak(t), p.eval_angle(t), 1e-12 * p.eval_angle(t)) << "theta " << t;
    }
  }
}

TEST(ForwardPeak, IsANormalisedDistributionOfSmallTurns) {
  const double g = 0.9;
  const ForwardPeak fp = forward_peak(DeltaMPeak(PhaseFunction::henyey_greenstein(g), 1, g * g));
  double sum = 0.0, within = 0.0;
  for (std::size_t i = 0; i < fp.theta.size(); ++i) {
    sum += fp.weight[i];
    if (fp.theta[i] < 0.5) within += fp.weight[i];
  }
  EXPECT_NEAR(sum, 1.0, 1e-9);
  EXPECT_GT(within, 0.9) << "the peak of HG 0.9 lies mostly within 0.5 rad";
  const ForwardPeak none = forward_peak(DeltaMPeak(PhaseFunction::henyey_greenstein(g), 1, 0.0));
  for (double w : none.weight) EXPECT_EQ(w, 0.0);
}
