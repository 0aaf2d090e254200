#pragma once
// The distance blur: light from a surface that scattered in the phase
// function's forward peak on its way to the camera. Delta-M cuts that peak out
// of the solve (it travels with the unscattered light, attenuated by the
// scaled K' = c - f b), so a frame splits what a surface sends:
//   e^{-c D}                  arrives unscattered: sharp;
//   e^{-K' D} - e^{-c D}      scattered in the peak at least once: blurred.
// One scattering by angle theta at a fraction u of the way from the camera
// shifts the apparent direction by alpha = theta (1 - u); alpha's
// distribution follows from the peak's shape (optics::DeltaMPeak). n peak
// scatterings, Poisson with mean lambda = f b D, add their turns (sampled).
// The blur is a sum of Gaussians from an image pyramid, one per octave of
// alpha, each weighted by the share of alpha in its octave; it preserves the
// image's total light (up to what it spreads past the image's edges).

#include <span>
#include <vector>

#include "murk/core/solver/solver.h"

namespace murk::render {

class PeakBlur {
 public:
  // The forward peaks of the volume's water (the base water where it varies),
  // for a camera whose central pixels are `pixels_per_radian` apart in water.
  PeakBlur(const solver::SolvedVolume& volume, double pixels_per_radian);

  int bands() const { return static_cast<int>(theta_quantile_.size()); }
  // f b per band, 1/m: the rate of peak scattering along a ray.
  double peak_rate(int band) const { return rate_[static_cast<std::size_t>(band)]; }

  // Blurs `light` ([pixel][stride] floats, bands first) in place, band k as
  // for rays of peak optical depth lambda[k] (the frame's typical f b D).
  void apply(int width, int height, int stride, std::span<float> light, std::span<const double> lambda,
             int threads = 0) const;

  // For band k at peak depth lambda: the share of the light each pyramid
  // level receives (level 0: left sharp) and the levels' Gaussian widths in
  // pixels (level 0: 0).
  std::vector<double> level_weights(int band, double lambda, int levels) const;
  static std::vector<double> level_sigmas(int levels);

 private:
  // Per band, the peak's scattering angle (radians) at equal shares of it.
  std::vector<std::vector<double>> theta_quantile_;
  std::vector<double> rate_;
  double pixels_per_radian_ = 1.0;
};

}  // namespace murk::render
