// The sun's first scattering along a ray, in a volume with sun_split (uniform
// water): what the solve leaves out of its stored source, computed exactly.
// Along p + s d, 0 <= s <= t, with the refracted beam travelling along u_s
// (mu0 = -u_s.z) and h0 the depth of p below the top,
//   L = sum over suns of b p(mu) E integral exp(-K' (s + (h0 - s d_z) / mu0)) ds,
//   mu = u_s . (-d): the angle through which the beam turns toward p,
// with the exact phase function p and the unscaled b, attenuated by the delta-M
// scaled K' as the solve's direct beam is (the truncated peak travels with the
// beam: Nakajima & Tanaka 1988's TMS correction). The exponent is linear in s,
// so the integral is closed: exp(-K' h0 / mu0) (1 - exp(-alpha t)) / alpha with
// alpha = K' (1 - d_z / mu0). With open sides the beam reaches only the points
// whose path up to the top stays in the box, an interval of s. The objects'
// shadows in the water are left out (they shade a cable's width of the beam).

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

}  // namespace

void add_sun_veil(const LightField::Shared& sh, const LightField::Pose& pose, const Ray& ray, InScattered into,
                  VeilPhase phase) {
  if (!sh.sun_split || pose.suns.empty()) return;
  const float* table = phase == VeilPhase::truncated ? sh.phase_truncated.data() : sh.phase.data();
  const int st = sh.stride;
  const double top = sh.grid.origin.z() + sh.grid.extent().z();
  const double h0 = std::max(0.0, top - ray.p.z());
  for (const auto& sun : pose.suns) {
    const Vec3 up = -sun.direction;
    const double mu0 = up.z();
    if (!(mu0 > 1e-6)) continue;
    double s0 = 0.0, s1 = ray.t;
    if (!lit_interval(sh, ray.p, ray.d, up, ray.t, s0, s1)) continue;
    const double mu = sun.direction.dot(-ray.d);
    const double u = std::sqrt(std::sqrt(std::clamp(0.5 * (1.0 - mu), 0.0, 1.0))) * (kPhaseEntries - 1);
    const int i0 = std::min(static_cast<int>(u), kPhaseEntries - 2);
    const double fu = u - i0;
    const float* p0 = table + std::size_t(i0) * st;
    const float* p1 = p0 + st;
    const double slope = 1.0 - ray.d.z() / mu0;  // alpha / K'
    for (int k = 0; k < sh.nb; ++k) {
      const double kt = double(sh.kt[k]);
      const double ph = double(p0[k]) + fu * double(p1[k] - p0[k]);
      const double scale = double(sh.visible[k]) * double(sh.sigma_s[k]) * ph * double(sun.irradiance[k]);
      if (scale == 0.0) continue;
      // exp(-K' (s + (h0 - s d_z) / mu0)) at s0 and s1: both exponents are <= 0.
      const double e0 = std::exp(-kt * (h0 / mu0 + slope * s0)), e1 = std::exp(-kt * (h0 / mu0 + slope * s1));
      const double alpha = kt * slope;
      const double integral = std::abs(alpha * (s1 - s0)) < 1e-6 ? e0 * (s1 - s0) : (e0 - e1) / alpha;
      into.out[k] += static_cast<float>(scale * integral);
      if (into.rate && s1 >= ray.t) into.rate[k] += static_cast<float>(scale * e1);
    }
  }
}

}  // namespace murk::lightfield::detail
