#include "murk/core/optics/forward_peak.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace murk::optics {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr int kAngles = 3000;       // the distribution's grid: log-spaced through the peak
constexpr double kSmallest = 1e-7;  // radians
constexpr int kMaxMoment = 1024;    // the convolutions' series
constexpr double kSmallMoment = 1e-6;  // m_l^2: where the series of n >= 2 has converged

// Edge i of the constructor's log grid of kAngles bins from kSmallest to pi.
double log_edge(int i) { return kSmallest * std::pow(kPi / kSmallest, double(i) / kAngles); }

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
  // The lobe ends where p first falls to the series, on the log grid from
  // the front (a hair past the smallest angle, where both may be flat).
  lobe_end_ = 0.5 * kPi;
  for (int i = 1; i < kAngles; ++i) {
    const double theta = log_edge(i);
    if (theta >= lobe_end_) break;
    if (!(p_.eval_angle(theta) > series(theta))) {
      lobe_end_ = theta;
      break;
    }
  }
  // What p has above the series in its lobe holds more than f (1.03-1.4 times
  // it for HG, Petzold and Fournier-Forand at orders 1-11); scaled to hold f,
  // the rest and the peak keep delta-M's split of the light, with
  // K' = c - f b. Were it to hold less, scaling it up could lift the peak
  // above p, so it is left as it is and the beam carries a little more.
  double mass = 0.0;
  for (int i = 0; i < kAngles; ++i) {
    const double lo = log_edge(i), hi = log_edge(i + 1);
    mass += above_series(std::sqrt(lo * hi)) * 2.0 * kPi * (std::cos(lo) - std::cos(hi));
  }
  if (mass > f_) scale_ = f_ / mass;
}

double DeltaMPeak::series(double theta) const {
  const double mu = std::cos(theta);
  double s = 0.0;
  for (int l = 0; l <= order_; ++l) s += (2 * l + 1) / (4 * kPi) * (chi_[std::size_t(l)] - f_) * legendre(l, mu);
  return s;
}

double DeltaMPeak::above_series(double theta) const {
  if (!(theta < lobe_end_)) return 0.0;
  return std::max(0.0, p_.eval_angle(theta) - series(theta));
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

std::vector<std::vector<double>> peak_convolutions(const ForwardPeak& peak, int n_max,
                                                   std::span<const double> theta) {
  const int rows = std::max(0, n_max - 1);
  std::vector<std::vector<double>> out(std::size_t(rows), std::vector<double>(theta.size(), 0.0));
  // m_l = sum over the bins of weight P_l(cos theta), all bins a degree at a time.
  const std::size_t bins = peak.theta.size();
  std::vector<double> m(kMaxMoment + 1, 0.0), x(bins), p0(bins, 1.0), p1(bins);
  for (std::size_t i = 0; i < bins; ++i) {
    x[i] = p1[i] = std::cos(peak.theta[i]);
    m[0] += peak.weight[i];
    m[1] += peak.weight[i] * p1[i];
  }
  if (!(m[0] > 0.0) || rows == 0) return out;
  int l_max = 1;
  for (int l = 2; l <= kMaxMoment && m[std::size_t(l) - 1] * m[std::size_t(l) - 1] > kSmallMoment; ++l) {
    double sum = 0.0;
    for (std::size_t i = 0; i < bins; ++i) {
      const double p2 = ((2 * l - 1) * x[i] * p1[i] - (l - 1) * p0[i]) / l;
      p0[i] = p1[i];
      p1[i] = p2;
      sum += peak.weight[i] * p2;
    }
    m[std::size_t(l)] = sum;
    l_max = l;
  }
  // (2l + 1) / 4pi sigma_l m_l^n per row, with Lanczos's sigma_l where the
  // series is cut before it converged.
  const bool cut = l_max == kMaxMoment;
  std::vector<double> coef(std::size_t(l_max + 1) * rows);
  for (int l = 0; l <= l_max; ++l) {
    const double u = kPi * l / (l_max + 1);
    const double sigma = l == 0 || !cut ? 1.0 : std::sin(u) / u;
    double power = m[std::size_t(l)];
    for (int r = 0; r < rows; ++r) {
      power *= m[std::size_t(l)];
      coef[std::size_t(l) * rows + r] = (2 * l + 1) / (4 * kPi) * sigma * power;
    }
  }
  // Every row's series at once, one Legendre recurrence per angle.
  std::vector<double> sum(static_cast<std::size_t>(rows));
  for (std::size_t j = 0; j < theta.size(); ++j) {
    const double c = std::cos(theta[j]);
    double a = 1.0, b = c;
    for (int r = 0; r < rows; ++r) sum[std::size_t(r)] = coef[std::size_t(r)] + coef[std::size_t(rows + r)] * c;
    for (int l = 2; l <= l_max; ++l) {
      const double pl = ((2 * l - 1) * c * b - (l - 1) * a) / l;
      a = b;
      b = pl;
      const double* cl = coef.data() + std::size_t(l) * rows;
      for (int r = 0; r < rows; ++r) sum[std::size_t(r)] += cl[r] * pl;
    }
    for (int r = 0; r < rows; ++r) out[std::size_t(r)][j] = std::max(0.0, sum[std::size_t(r)]);
  }
  return out;
}

}  // namespace murk::optics
