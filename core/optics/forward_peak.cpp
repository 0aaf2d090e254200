#include "murk/core/optics/forward_peak.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace murk::optics {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr int kAngles = 3000;       // the distribution's grid: log-spaced through the peak
constexpr double kSmallest = 1e-7;  // radians

double legendre(int l, double x) {
  double p0 = 1.0, p1 = x;
  if (l == 0) return p0;
  for (int k = 2; k <= l; ++k) {
    const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
    p0 = p1;
    p1 = p2;
  }
  return p1;
}
}  // namespace

DeltaMPeak::DeltaMPeak(const PhaseFunction& p, int order, double f)
    : p_(p), order_(order), f_(std::max(0.0, f)), chi_(p.legendre_moments(order)) {
  if (empty()) return;
  // What p has above the series in front holds a little more than f (the
  // series also passes above p there); scaled to hold f, the rest and the
  // peak keep delta-M's split of the light, with K' = c - f b.
  double mass = 0.0;
  for (int i = 0; i < kAngles; ++i) {
    const double lo = kSmallest * std::pow(kPi / kSmallest, double(i) / kAngles);
    const double hi = kSmallest * std::pow(kPi / kSmallest, double(i + 1) / kAngles);
    mass += above_series(std::sqrt(lo * hi)) * 2.0 * kPi * (std::cos(lo) - std::cos(hi));
  }
  if (mass > f_) scale_ = f_ / mass;
}

double DeltaMPeak::above_series(double theta) const {
  if (!(theta < 0.5 * kPi)) return 0.0;
  const double mu = std::cos(theta);
  double series = 0.0;
  for (int l = 0; l <= order_; ++l) series += (2 * l + 1) / (4 * kPi) * (chi_[std::size_t(l)] - f_) * legendre(l, mu);
  return std::max(0.0, p_.eval_angle(theta) - series);
}

double DeltaMPeak::peak(double theta) const { return empty() ? 0.0 : scale_ * above_series(theta); }

ForwardPeak forward_peak(const DeltaMPeak& peak) {
  ForwardPeak out;
  out.theta.resize(kAngles);
  out.weight.assign(kAngles, 0.0);
  for (int i = 0; i < kAngles; ++i)
    out.theta[std::size_t(i)] = kSmallest * std::pow(kPi / kSmallest, double(i) / (kAngles - 1));
  double total = 0.0;
  for (std::size_t i = 0; i < out.theta.size(); ++i) {
    const double lo = i ? 0.5 * (out.theta[i] + out.theta[i - 1]) : 0.0;
    const double hi = i + 1 < out.theta.size() ? 0.5 * (out.theta[i] + out.theta[i + 1]) : kPi;
    out.weight[i] = peak.peak(out.theta[i]) * 2.0 * kPi * (std::cos(lo) - std::cos(hi));
    total += out.weight[i];
  }
  if (total > 0.0)
    for (double& w : out.weight) w /= total;
  return out;
}

}  // namespace murk::optics
