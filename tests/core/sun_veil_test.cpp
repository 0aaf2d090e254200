// The sun's first scattering along camera rays (core/lightfield/sun_veil.cpp):
// exact phase function, the delta-M scaled K' on both legs for the phase
// function without its forward peak, and the unscaled c on the beam's leg for
// the peak, so that light the peak turns toward the camera is counted once,
// spread by as many scatterings in it as it took on the way.

#include <gtest/gtest.h>

#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "murk/core/lightfield/light_field.h"
#include "murk/core/optics/forward_peak.h"
#include "murk/core/optics/phase_function.h"
#include "murk/core/scene/scene_loader.h"
#include "murk/core/solver/solver.h"

using namespace murk;

namespace {

constexpr double kA = 0.02, kB = 0.3, kG = 0.75;  // 1/m, 1/m; HG as DISORT's problem 3
constexpr int kOrder = 3;
constexpr double kPi = 3.14159265358979323846;

// A 10 m periodic slab under an overhead sun of unit irradiance.
solver::SolvedVolume slab(bool delta_m) {
  const scene::SceneDesc s = scene::load_scene_string(
      "spectrum: {bands: [500]}\n"
      "domain: {size: [2.5, 2.5, 10], lateral: periodic, bottom: open}\n"
      "water: {absorption: " + std::to_string(kA) + ", scattering: " + std::to_string(kB) +
      ", phase: {type: henyey_greenstein, g: " + std::to_string(kG) + "}}\n"
      "lights: [{type: sun, zenith_deg: 0, azimuth_deg: 0, irradiance: 1}]\n"
      "solver: {grid: [2, 2, 20], directions: S8, sh_order: " + std::to_string(kOrder) +
      ", delta_m: " + (delta_m ? "true" : "false") + "}\n");
  solver::SolverSettings st = solver::resolve_settings(s);
  st.threads = 2;
  return solver::solve(s, st);
}

// The veil straight up toward the sun from depth d.
double veil_up(const lightfield::LightField& f, double d) {
  float out = 0.0f;
  f.add_lamp_veil({1.0, 1.0, 10.0 - d}, {0.0, 0.0, 1.0}, d, std::span<float>(&out, 1));
  return out;
}

// The sun's irradiance on a plane facing it, just inside the top.
double sun_irradiance(const lightfield::LightField& f) {
  std::vector<lightfield::LightField::Beam> beams;
  f.direct_beams({1.0, 1.0, 10.0 - 1e-9}, beams);
  EXPECT_EQ(beams.size(), 1u) << "one sun";
  return beams.empty() ? 0.0 : double(beams[0].irradiance[0]);
}

}  // namespace

TEST(SunVeil, LookingAtTheSunCountsThePeakOnce) {
  // Toward the sun every point of the ray is d from the top along both legs
  // together. The peak's light arrives if the beam scattered in it at least
  // once, e^(-K' d) (1 - e^(-f b d)) of it, spread by its n scatterings in it
  // (n Poisson with mean f b d). With K' on the beam's leg too it was counted
  // at each scattering, f b d e^(-K' d), each at the single scattering's spread.
  const solver::SolvedVolume v = slab(true);
  ASSERT_TRUE(v.sun_split) << "the solve must leave the sun's first scattering to the field";
  const lightfield::LightField f(v);
  const optics::PhaseFunction p = optics::PhaseFunction::henyey_greenstein(kG);
  const double fpk = std::pow(kG, kOrder + 1), kt = kA + kB - fpk * kB;
  const optics::DeltaMPeak peak(p, kOrder, fpk);
  const std::vector<double> ahead{0.0};
  const auto spread = optics::peak_convolutions(optics::forward_peak(peak), 8, ahead);
  for (const double d : {1.0, 4.0, 9.0}) {
    const double lambda = fpk * kB * d;
    double share = std::exp(-lambda) * lambda, scattered = share * peak.peak(0.0) / fpk;
    for (int n = 2; n <= 8; ++n) {
      share *= lambda / n;
      scattered += share * spread[std::size_t(n) - 2][0];
    }
    const double expected = sun_irradiance(f) * std::exp(-kt * d) * (kB * peak.rest(0.0) * d + scattered);
    // 1e-3: the phase tables are float.
    EXPECT_NEAR(veil_up(f, d) / expected, 1.0, 1e-3) << "looking up from " << d << " m";
  }
}

TEST(SunVeil, WithoutDeltaMItIsTheExactSingleScattering) {
  // No peak is cut, so both legs carry c: b E p(0) d e^(-c d) looking up.
  const solver::SolvedVolume v = slab(false);
  const lightfield::LightField f(v);
  const double p0 = optics::PhaseFunction::henyey_greenstein(kG).eval_angle(0.0);
  for (const double d : {1.0, 9.0}) {
    const double expected = kB * sun_irradiance(f) * p0 * d * std::exp(-(kA + kB) * d);
    EXPECT_NEAR(veil_up(f, d) / expected, 1.0, 1e-3) << "looking up from " << d << " m (float table)";
  }
}

TEST(SunVeil, AwayFromThePeakTheBeamKeepsKPrime) {
  // Straight down, 180 degrees from the sun, where HG 0.75 has no peak: the
  // beam's leg and the ray's both carry K', b p(pi) integral of e^(-K' (h + 2 s)).
  const solver::SolvedVolume v = slab(true);
  const lightfield::LightField f(v);
  const optics::PhaseFunction p = optics::PhaseFunction::henyey_greenstein(kG);
  const double fpk = std::pow(kG, kOrder + 1), kt = kA + kB - fpk * kB;
  const optics::DeltaMPeak peak(p, kOrder, fpk);
  ASSERT_EQ(peak.peak(kPi), 0.0) << "the peak holds nothing behind";
  const double h = 2.0, t = 5.0;
  float out = 0.0f;
  f.add_lamp_veil({1.0, 1.0, 10.0 - h}, {0.0, 0.0, -1.0}, t, std::span<float>(&out, 1));
  const double expected = kB * sun_irradiance(f) * p.eval_angle(kPi) * std::exp(-kt * h) * -std::expm1(-2.0 * kt * t) / (2.0 * kt);
  EXPECT_NEAR(double(out) / expected, 1.0, 1e-3) << "looking down (float table)";
}
