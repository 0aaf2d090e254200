// How much of the veiled lamps' first scattering the objects hide from a
// seabed point (a cable's contact shadow, for the share frames add per point:
// seabed_first.cpp). That light comes mostly from near each lamp's direction,
// so a cable that shades q from a lamp's beam hides much of it too, and on the
// cable's lit side little of it; open_sky's isotropic share gets both wrong.
//
// A point lamp's single scattering reaches q along u, at angle gamma from the
// lamp (distance R), with radiance
//   L(gamma) = I b / R integral p(mu) e^(-tau (s + r)) / r^2 ds   (lengths in R),
// tau = c R. With s = cos(gamma) + sin(gamma) tan(psi), r = sin(gamma) / cos(psi)
// and mu = -sin(psi), the light per unit gamma is
//   2 pi sin(gamma) L  ~  integral over psi in [gamma - pi/2, pi/2] of p(-sin psi) e^(-tau (s + r)) dpsi,
// (pi - gamma) for isotropic scattering without attenuation. GlowTable keeps
// its quantiles in gamma per tau; rays drawn from them, at uniform azimuth
// about the lamp, each weigh their cosine (irradiance), those into the seabed
// none, and the objects block some. On a surface with normal n each ray
// lights it by u.n instead (irradiance on the seabed's plane is what the table
// of seabed_first holds). The lamps weigh by their direct
// irradiance at q, unshadowed. Left out: the objects' shadows in the water
// (a cable's wedge behind it; 0.03 of the share in the test scene) and the
// spot's cone around the lamp.

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "murk/core/base/parallel.h"
#include "murk/core/lightfield/light_field_internal.h"

namespace murk::lightfield::detail {

namespace {
constexpr int kTauRows = 48;       // tau = c R, spaced as tau = row^2 / 100 (0 to 22)
constexpr int kGammaSteps = 128;   // the density's grid over [0, pi]
constexpr int kPsiSteps = 256;
constexpr int kLampOcclusionRays = 32;  // one per quantile

double tau_of_row(int row) { return row * row / 100.0; }

// The exact phase function of band k at cos mu, from the field's table.
double phase_at(const LightField::Shared& sh, int k, double mu) {
  const double u = std::sqrt(std::sqrt(std::clamp(0.5 * (1.0 - mu), 0.0, 1.0))) * (kPhaseEntries - 1);
  const int i0 = std::min(static_cast<int>(u), kPhaseEntries - 2);
  const double f = u - i0;
  const float* p = sh.phase.data() + std::size_t(i0) * sh.stride + k;
  return (1.0 - f) * double(p[0]) + f * double(p[sh.stride]);
}

// Light per unit gamma, up to a constant (the header's integral).
double glow_density(const LightField::Shared& sh, int k, double tau, double gamma) {
  const double lo = gamma - 0.5 * kPi, width = kPi - gamma;
  const double sg = std::sin(gamma), cg = std::cos(gamma);
  double sum = 0.0;
  for (int i = 0; i < kPsiSteps; ++i) {
    // Denser toward psi = -pi/2, forward scattering, where a peaked p lives.
    const double t = (i + 0.5) / kPsiSteps, psi = lo + width * t * t, dpsi = width * 2.0 * t / kPsiSteps;
    const double cp = std::cos(psi);
    if (!(cp > 1e-9)) continue;
    const double path = cg + sg * std::tan(psi) + sg / cp;
    sum += phase_at(sh, k, -std::sin(psi)) * std::exp(-tau * path) * dpsi;
  }
  return sum;
}

}  // namespace

GlowTable build_glow_table(const LightField::Shared& sh) {
  GlowTable t;
  t.rows = kTauRows;
  t.quantiles = kLampOcclusionRays;
  t.band = (sh.nb - 1) / 2;  // a middle one
  t.gamma.assign(std::size_t(kTauRows) * kLampOcclusionRays, 0.0f);
  const int k = t.band;
  base::parallel_rows(kTauRows, 0, [&](int row, int) {
    std::vector<double> cdf(kGammaSteps + 1, 0.0);
    const double tau = tau_of_row(row);
    for (int i = 0; i < kGammaSteps; ++i) {
      const double gamma = kPi * (i + 0.5) / kGammaSteps;
      cdf[std::size_t(i) + 1] = cdf[std::size_t(i)] + glow_density(sh, k, tau, gamma);
    }
    const double total = cdf.back();
    for (int q = 0; q < kLampOcclusionRays; ++q) {
      const double want = total * (q + 0.5) / kLampOcclusionRays;
      const auto it = std::upper_bound(cdf.begin(), cdf.end(), want);
      const int i = std::clamp(static_cast<int>(it - cdf.begin()) - 1, 0, kGammaSteps - 1);
      const double span = cdf[std::size_t(i) + 1] - cdf[std::size_t(i)];
      const double frac = span > 0.0 ? (want - cdf[std::size_t(i)]) / span : 0.5;
      t.gamma[std::size_t(row) * kLampOcclusionRays + q] = static_cast<float>(kPi * (i + frac) / kGammaSteps);
    }
  });
  return t;
}

float open_to_lamps(const LightField::Shared& s, const LightField::Pose& pose, const Vec3& q, const Vec3& n,
                    bool on_object) {
  const double h = s.clearance.top - q.z();
  const auto isotropic = static_cast<float>(0.5 * (1.0 + n.z()));  // a tilted surface's share of the sky
  if (pose.veil_lamps.empty() || s.glow.gamma.empty()) return isotropic;
  if (!on_object && occlusion_band(s, q) < kMinOcclusion) return isotropic;
  const double spin = occlusion_spin(q);
  double open = 0.0, weights = 0.0;
  for (const int li : pose.veil_lamps) {
    const Lamp& lamp = pose.lamps[std::size_t(li)];
    const Vec3 to = lamp.pos - q;
    const double r = to.norm();
    if (!(r > 1e-9)) continue;
    const Vec3 l = to / r;
    const double w = lamp.falloff(-l.dot(lamp.axis)) / (r * r);
    if (!(w > 0.0)) continue;
    const double tau = double(s.c[std::size_t(s.glow.band)]) * r;  // the base water's c (cell 0)
    const int row = std::min(static_cast<int>(std::lround(std::sqrt(100.0 * tau))), s.glow.rows - 1);
    const float* gammas = s.glow.gamma.data() + std::size_t(row) * s.glow.quantiles;
    const Vec3 a = std::abs(l.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    const Vec3 e1 = l.cross(a).normalized(), e2 = l.cross(e1);
    double lit = 0.0, all = 0.0;
    for (int i = 0; i < kLampOcclusionRays; ++i) {
      // One per quantile of gamma, at the Hammersley azimuths.
      const double gamma = double(gammas[i]), phi = 2.0 * kPi * (radical_inverse(static_cast<unsigned>(i)) + spin);
      const Vec3 u = std::cos(gamma) * l + std::sin(gamma) * (std::cos(phi) * e1 + std::sin(phi) * e2);
      if (!(u.z() > 1e-6)) continue;
      all += u.z();
      const double facing = u.dot(n);
      if (!(facing > 0.0)) continue;
      const bool blocked = h > 0.0 && !s.clearance.clear(q, u) && s.objects.intersect(q + 1e-6 * n, u, 1e-6, h / u.z());
      if (!blocked) lit += facing;
    }
    if (!(all > 0.0)) continue;
    open += w * lit / all;
    weights += w;
  }
  return weights > 0.0 ? static_cast<float>(open / weights) : isotropic;
}

}  // namespace murk::lightfield::detail
