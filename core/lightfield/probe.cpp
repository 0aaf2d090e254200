// Irradiances and radiances at a point (LightField::probe): the diffuse
// radiance integrated over a product set of directions, each veiled lamp's
// first scattering on a set pointed at the lamp, and the direct beams.

#include <Eigen/Geometry>
#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

#include "murk/core/lightfield/light_field_internal.h"
#include "murk/core/optics/phase_function.h"
#include "murk/core/solver/quadrature.h"

namespace murk::lightfield {

using detail::each_beam;
using detail::kMaxStride;
using detail::kPi;
using detail::Vec3;

ProbeResult LightField::probe(const Eigen::Vector3d& p,
                              const std::vector<Eigen::Vector3d>& directions, int polar) const {
  const int nb = bands();
  ProbeResult r;
  r.point = p;
  for (auto* v : {&r.e_down, &r.e_up, &r.e_scalar, &r.direct_down, &r.direct_up, &r.direct_scalar})
    v->assign(static_cast<std::size_t>(nb), 0.0);
  const solver::Quadrature q = solver::product_set(polar, 2 * polar);
  float l[kMaxStride];
  auto add = [&](const Vec3& omega, double weight) {
    for (int k = 0; k < nb; ++k) {
      const double lk = l[k];
      r.e_scalar[k] += weight * lk;
      if (omega.z() > 0.0)
        r.e_down[k] += weight * omega.z() * lk;
      else
        r.e_up[k] -= weight * omega.z() * lk;
    }
  };
  // o.omega is where the light comes from; it travels along -o.omega. First
  // the stored sources and the surfaces.
  // The sun's first scattering (sun_split) with the truncated phase functions,
  // as the solve scattered: its cut peak travels with the direct beam. With
  // periodic sides, so are the veiled lamps' copies beyond `near` cells of p,
  // far enough for this set (the nearer ones get their own sets below).
  const Shared& s = *shared_;
  const bool periodic = s.bounds.periodic_x || s.bounds.periodic_y;
  const int near = periodic ? s.veil_cells + 1 : 0;
  for (const auto& o : q.ordinates) {
    RayStop stop;
    radiance_into(p, o.omega, 0, false, std::span<float>(l, std::size_t(s.stride)), &stop);
    if (periodic && !pose_->veil_lamps.empty()) {
      detail::track_ray(s, p, o.omega, stop.t, detail::ray_track);
      detail::add_veil(s, *pose_, {p, o.omega, stop.t}, detail::ray_track, {l, nullptr},
                       {detail::VeilPhase::truncated, std::nullopt, std::nullopt, near, {}});
    } else {
      detail::add_sun_veil(s, *pose_, {p, o.omega, stop.t}, {l, nullptr}, detail::VeilPhase::truncated);
    }
    add(o.omega, o.weight);
  }
  // Then each veiled lamp's first scattering, on a set whose pole points at
  // the lamp, Gauss-Legendre in the angle theta from it: the radiance grows as
  // 1 / theta toward a point lamp, which the solid angle's sin theta cancels.
  // (A set fixed to the zenith, Gauss in cos theta, misses 4 % of E_0 at
  // 1.6 m from a lamp with 16 polar angles.) With the truncated phase
  // functions, as the solve scattered: the direct beams carry the cut peak.
  if (!pose_->veil_lamps.empty()) {
    const int n_theta = 2 * polar, n_phi = 2 * polar;
    std::vector<double> x, w;
    optics::gauss_legendre(n_theta, x, w);
    const Vec3 ext = s.grid.extent();
    const int cx = s.bounds.periodic_x ? near : 0, cy = s.bounds.periodic_y ? near : 0;
    for (std::size_t li = 0; li < pose_->veil_lamps.size(); ++li)
      for (int cj = -cy; cj <= cy; ++cj)
        for (int ci = -cx; ci <= cx; ++ci) {
          const Vec3 to = pose_->lamps[std::size_t(pose_->veil_lamps[li])].pos +
                          Vec3(ci * ext.x(), cj * ext.y(), 0.0) - p;
          if (to.norm() < 1e-9) continue;
          const Eigen::Matrix3d turn =
              Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), to.normalized()).toRotationMatrix();
          for (int i = 0; i < n_theta; ++i) {
            const double theta = 0.5 * kPi * (x[std::size_t(i)] + 1.0);
            const double weight = 0.5 * kPi * w[std::size_t(i)] * std::sin(theta) * 2.0 * kPi / n_phi;
            for (int j = 0; j < n_phi; ++j) {
              const double phi = 2.0 * kPi * (j + 0.5) / n_phi;
              const Vec3 omega = turn * Vec3(std::sin(theta) * std::cos(phi),
                                             std::sin(theta) * std::sin(phi), std::cos(theta));
              for (int k = 0; k < s.stride; ++k) l[k] = 0.0f;
              veil_into(p, omega, static_cast<int>(li), Eigen::Vector2i(ci, cj), 0, l);
              add(omega, weight);
            }
          }
        }
  }
  each_beam(*shared_, *pose_, p, [&](const Vec3& d, const float* e) {
    for (int k = 0; k < nb; ++k) {
      const double ek = e[k];
      r.direct_scalar[k] += ek;
      if (d.z() < 0.0)
        r.direct_down[k] -= ek * d.z();
      else
        r.direct_up[k] += ek * d.z();
    }
  });
  for (int k = 0; k < nb; ++k) {
    r.e_scalar[k] += r.direct_scalar[k];
    r.e_down[k] += r.direct_down[k];
    r.e_up[k] += r.direct_up[k];
  }
  for (const auto& d : directions) r.radiance.push_back(radiance(p, d));
  return r;
}

}  // namespace murk::lightfield
