#pragma once
// The delta-M forward peak of a phase function. Delta-M of order L keeps the
// series (1 - f) p' (moments chi_l - f for l <= L, f = chi_{L+1}) and lets the
// rest travel with the unscattered light, attenuated by the scaled
// K' = c - f b instead of c. Light that scattered in the peak still arrives,
// turned by a small angle: a frame blurs it (render/peak_blur.h), and a lamp
// in view becomes a blurred point (docs/renderer.md).
//
// The peak here is what p has above the series in its forward lobe,
// max(0, p - (1 - f) p') from 0 to the first angle where p falls to the
// series, and nothing beyond, scaled to hold f: the share K' lets through.
// Beyond that angle the series rings about p, and where it dips below p the
// light is side scattering, not the peak (at SH order 3, 80 degrees from the
// forward direction, HG 0.9's series is -5 % of p; counted as peak, the rest
// kept 5 % of p's light there).

#include <span>
#include <vector>

#include "murk/core/optics/phase_function.h"

namespace murk::optics {

class DeltaMPeak {
 public:
  // p's peak for delta-M of this SH order with truncated share f (0: none).
  DeltaMPeak(const PhaseFunction& p, int order, double f);

  // At a scattering angle (radians), per steradian: the peak, and p without it.
  double peak(double theta) const;
  double rest(double theta) const { return p_.eval_angle(theta) - peak(theta); }
  bool empty() const { return !(f_ > 0.0); }

 private:
  double series(double theta) const;  // delta-M's (1 - f) p'
  double above_series(double theta) const;

  PhaseFunction p_;
  int order_;
  double f_;
  std::vector<double> chi_;  // p's moments 0..order
  double scale_ = 1.0;
  double lobe_end_ = 0.0;  // radians: where p first falls to the series
};

// The peak as a distribution over the scattering angle: the share of its
// scatterings in the bin of each angle of a log-spaced grid from 1e-7 rad to
// pi. `weight` is all zero when there is no peak.
struct ForwardPeak {
  std::vector<double> theta;   // radians, increasing
  std::vector<double> weight;  // per angle, summing to 1 (or all 0)
};
ForwardPeak forward_peak(const DeltaMPeak& peak);

// Where light from a distant source scatters n times in the peak, its
// directions spread as the peak convolved with itself n times on the sphere,
// whose Legendre moments are the n-th powers of the peak's. At each angle
// (radians), per steradian, each integrating to 1: row n - 2 for n = 2..n_max.
// The series stops where the moments squared fall below 1e-6, or at l = 1024
// with Lanczos factors against ringing (the spread of a twice-scattered peak
// narrower than about 0.2 degrees is smoothed), and is clamped at 0.
std::vector<std::vector<double>> peak_convolutions(const ForwardPeak& peak, int n_max,
                                                   std::span<const double> theta);

}  // namespace murk::optics
