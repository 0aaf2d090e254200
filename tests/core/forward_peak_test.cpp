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

TEST(DeltaMPeak, IsTheForwardLobeAlone) {
  // Past its forward lobe the series rings about p; where it dips below p,
  // that is side scattering, and the rest must keep it. Before the peak was
  // cut at the lobe's end, HG 0.9's rest at SH order 3 was 5 % of p at 80
  // degrees, and at order 7 71 % of it at 40 degrees (Fournier-Forand and
  // Petzold alike). The peak must still hold the cut share.
  for (const PhaseFunction& p : {PhaseFunction::henyey_greenstein(0.9), PhaseFunction::petzold()})
    for (int order : {3, 7, 11}) {
      const double f = p.legendre_moments(order + 1)[std::size_t(order) + 1];
      const DeltaMPeak peak(p, order, f);
      for (double deg = 35.0; deg < 180.0; deg += 5.0) {
        const double theta = deg * kPi / 180.0;
        EXPECT_EQ(peak.rest(theta), p.eval_angle(theta)) << "order " << order << ", " << deg << " degrees";
      }
      const double mass = solid_integral([&](double t) { return peak.peak(t); }, 1e-7, kPi);
      EXPECT_NEAR(mass, f, 0.005 * f) << "order " << order << ": the peak holds the cut share";
      EXPECT_GT(peak.peak(0.01), 0.0) << "order " << order << ": the lobe is in front";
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

TEST(PeakConvolutions, OfHenyeyGreensteinAreHenyeyGreenstein) {
  // HG g's Legendre moments are g^l, so HG g convolved with itself n times on
  // the sphere is HG g^n: an exact answer for the series.
  const double g = 0.7;
  const PhaseFunction hg = PhaseFunction::henyey_greenstein(g);
  ForwardPeak fp;  // HG 0.7 over the whole sphere, in bins as forward_peak makes them
  const int bins = 6000;
  for (int i = 0; i < bins; ++i) fp.theta.push_back(1e-6 * std::pow(kPi / 1e-6, double(i) / (bins - 1)));
  for (std::size_t i = 0; i < fp.theta.size(); ++i) {
    const double lo = i ? 0.5 * (fp.theta[i] + fp.theta[i - 1]) : 0.0;
    const double hi = i + 1 < fp.theta.size() ? 0.5 * (fp.theta[i] + fp.theta[i + 1]) : kPi;
    fp.weight.push_back(hg.eval_angle(fp.theta[i]) * 2 * kPi * (std::cos(lo) - std::cos(hi)));
  }
  const std::vector<double> angles{0.0, 0.1, 0.5, 1.0, 2.0, kPi};
  const auto spread = peak_convolutions(fp, 3, angles);
  ASSERT_EQ(spread.size(), 2u) << "rows for n = 2 and 3";
  for (int n = 2; n <= 3; ++n) {
    const PhaseFunction expected = PhaseFunction::henyey_greenstein(std::pow(g, n));
    for (std::size_t j = 0; j < angles.size(); ++j)
      // 1e-3: the bins' midpoint weights; the series itself has converged to 1e-6.
      EXPECT_NEAR(spread[std::size_t(n) - 2][j] / expected.eval_angle(angles[j]), 1.0, 1e-3)
          << "n " << n << " at " << angles[j] << " rad";
  }
}

TEST(PeakConvolutions, SpreadANarrowPeakWiderAndKeepItsLight) {
  // The cut peak of HG 0.95 at order 3: each scattering in it spreads the light
  // further, so the value straight ahead falls with n while each spread still
  // holds all of it (the series is cut at l = 1024, and clamped at 0).
  const double g = 0.95;
  const ForwardPeak fp = forward_peak(DeltaMPeak(PhaseFunction::henyey_greenstein(g), 3, std::pow(g, 4)));
  std::vector<double> angles;
  for (int i = 0; i <= 4000; ++i) angles.push_back(kPi * std::pow(double(i) / 4000, 2.0));
  const auto spread = peak_convolutions(fp, 6, angles);
  double previous = 1e300;
  for (std::size_t r = 0; r < spread.size(); ++r) {
    EXPECT_LT(spread[r][0], previous) << "n " << r + 2 << " straight ahead";
    previous = spread[r][0];
    double total = 0.0;
    for (std::size_t j = 0; j + 1 < angles.size(); ++j)
      total += 0.5 * (spread[r][j] + spread[r][j + 1]) * 2 * kPi * (std::cos(angles[j]) - std::cos(angles[j + 1]));
    // 1 %: the trapezoid on this grid and the clamp.
    EXPECT_NEAR(total, 1.0, 1e-2) << "n " << r + 2;
  }
}
