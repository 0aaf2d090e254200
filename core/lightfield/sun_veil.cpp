// The sun's first scattering along a ray, in a volume with sun_split (uniform
// water): what the solve leaves out of its stored source, computed exactly.
// Along p + s d, 0 <= s <= t, with the refracted beam travelling along u_s
// (mu0 = -u_s.z) and h0 the depth of p below the top,
//   L = sum over suns of b E integral p(mu) exp(-K' s - k (h0 - s d_z) / mu0) ds,
//   mu = u_s . (-d): the angle through which the beam turns toward p,
// with the exact phase function p and the unscaled b (Nakajima & Tanaka 1988's
// TMS correction). The beam's leg is attenuated by the delta-M scaled K' = c - f b
// (the truncated peak travels with the beam, k = K') for p without its forward
// peak, and by c (k = c) for the peak itself: light the peak turns toward the
// camera is counted where it first scattered in the peak, once. With K' on both
// legs the peak would count each of its scatterings along the way, f b D / (1 -
// e^(-f b D)) times what arrives looking toward the sun (docs/validation.md,
// radiances); the lamps' veil avoids the same overcount with points. Light that
// scattered n times in the peak is spread as the peak convolved n times
// (optics::peak_convolutions): n is Poisson with mean f b D over the beam's path
// D to the ray's origin, as if every point of the ray lay on it (the peak is
// seen only near the sun's direction, where that holds).
// The camera's leg keeps K': what scatters in the peak after turning toward
// the camera still arrives. Probes (VeilPhase::irradiance) scatter with the
// truncated phase function and K' on both legs, as the solve does.
// Each exponent is linear in s, so the integral is closed:
// exp(-k h0 / mu0) (1 - exp(-alpha t)) / alpha with alpha = K' - k d_z / mu0.
// With open sides the beam reaches only the points whose path up to the top
// stays in the box, an interval of s. The objects' shadows in the water are left
// out (they shade a cable's width of the beam).

#include <algorithm>
#include <cmath>

#include "murk/core/lightfield/light_field_internal.h"

namespace murk::lightfield::detail {

namespace {

// The part [s0, s1] of [0, t] where the sun's beam reaches p + s d (open sides).
bool lit_interval(const LightField::Shared& sh, const Vec3& p, const Vec3& d, const Vec3& up, double t,
                  double& s0, double& s1) {
  s0 = 0.0;
  s1 = t;
  const Vec3 lo = sh.grid.origin, hi = sh.grid.origin + sh.grid.extent();
  // Where p + s d's path up toward the sun meets the top: q0 + s v.
  const Vec3 q0 = p + (hi.z() - p.z()) / up.z() * up;
  const Vec3 v = d - d.z() / up.z() * up;
  for (int a = 0; a < 2; ++a) {
    if (a == 0 ? sh.bounds.periodic_x : sh.bounds.periodic_y) continue;
    if (std::abs(v[a]) < 1e-12) {
      if (q0[a] < lo[a] || q0[a] > hi[a]) return false;
      continue;
    }
    double ta = (lo[a] - q0[a]) / v[a], tb = (hi[a] - q0[a]) / v[a];
    if (ta > tb) std::swap(ta, tb);
    s0 = std::max(s0, ta);
    s1 = std::min(s1, tb);
  }
  return s1 > s0;
}

// b E integral over [s0, s1] of exp(-K' s - k (h0 - s d_z) / mu0) ds, and the
// integrand at s1 (into rate).
struct BeamLeg {
  double h0, mu0, dz, s0, s1;
  void add(double scale, double kt, double k, double& out, double& rate) const {
    const double alpha = kt - k * dz / mu0;
    // Both exponents are <= 0 (s and the lit path up are), whatever alpha's sign.
    const double e0 = std::exp(-k * h0 / mu0 - alpha * s0), e1 = std::exp(-k * h0 / mu0 - alpha * s1);
    out += scale * (std::abs(alpha * (s1 - s0)) < 1e-6 ? e0 * (s1 - s0) : (e0 - e1) / alpha);
    rate += scale * e1;
  }
};

// The peak's share toward the ray, f times the mean over the Poisson number n
// >= 1 of scatterings in the peak along the beam's path D to p (lambda = f b D)
// of its n-fold spread: the light that scattered in it at least once. once is
// f P_1 at this angle, the single scattering's.
double spread_peak(const LightField::Shared& sh, std::size_t at0, std::size_t at1, double fu, int k, double once,
                   double lambda) {
  if (sh.sun_peak.empty() || !(lambda > 0.0)) return once;
  const double any = -std::expm1(-lambda);
  double share = std::exp(-lambda) * lambda;  // n = 1
  double left = any - share, sum = share * once;
  const std::size_t row = std::size_t(kPhaseEntries) * std::size_t(sh.stride);
  for (int n = 2; n <= kSunPeakScatterings; ++n) {
    share = n < kSunPeakScatterings ? share * lambda / n : left;  // the last takes the tail
    left -= share;
    const float* table = sh.sun_peak.data() + std::size_t(n - 2) * row;
    sum += share * (double(table[at0 + k]) + fu * double(table[at1 + k] - table[at0 + k]));
  }
  return sum / any;
}

}  // namespace

void add_sun_veil(const LightField::Shared& sh, const LightField::Pose& pose, const Ray& ray, InScattered into,
                  VeilPhase phase) {
  if (!sh.sun_split || pose.suns.empty()) return;
  // Irradiances scatter with the series and leave the peak to the direct beam.
  const bool irradiance = phase == VeilPhase::irradiance;
  // The peak is phase - phase_no_peak; phase_no_peak is the whole of it without delta-M.
  const float* table = irradiance ? sh.phase_series.data() : sh.phase_no_peak.data();
  const float* whole = sh.phase.data();
  const int st = sh.stride;
  const double top = sh.grid.origin.z() + sh.grid.extent().z();
  const double h0 = std::max(0.0, top - ray.p.z());
  for (const auto& sun : pose.suns) {
    const Vec3 up = -sun.direction;
    const double mu0 = up.z();
    if (!(mu0 > 1e-6)) continue;
    double s0 = 0.0, s1 = ray.t;
    if (!lit_interval(sh, ray.p, ray.d, up, ray.t, s0, s1)) continue;
    const BeamLeg leg{h0, mu0, ray.d.z(), s0, s1};
    const double mu = sun.direction.dot(-ray.d);
    const double u = std::sqrt(std::sqrt(std::clamp(0.5 * (1.0 - mu), 0.0, 1.0))) * (kPhaseEntries - 1);
    const int i0 = std::min(static_cast<int>(u), kPhaseEntries - 2);
    const double fu = u - i0;
    const std::size_t at0 = std::size_t(i0) * st, at1 = at0 + std::size_t(st);
    for (int k = 0; k < sh.nb; ++k) {
      const double lerp_rest = double(table[at0 + k]) + fu * double(table[at1 + k] - table[at0 + k]);
      const double lerp_whole = double(whole[at0 + k]) + fu * double(whole[at1 + k] - whole[at0 + k]);
      const double beam = double(sh.visible[k]) * double(sh.sigma_s[k]) * double(sun.irradiance[k]);
      if (beam == 0.0) continue;
      const double kt = double(sh.kt[k]);
      double out = 0.0, rate = 0.0;
      leg.add(beam * lerp_rest, kt, kt, out, rate);
      if (!irradiance) {
        const double peak = spread_peak(sh, at0, at1, fu, k, std::max(0.0, lerp_whole - lerp_rest),
                                        (double(sh.c[k]) - kt) * h0 / mu0);
        leg.add(beam * peak, kt, double(sh.c[k]), out, rate);
      }
      into.out[k] += static_cast<float>(out);
      if (into.rate && s1 >= ray.t) into.rate[k] += static_cast<float>(rate);
    }
  }
}

}  // namespace murk::lightfield::detail
