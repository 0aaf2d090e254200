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
  // Planar irradiances are half-range integrals: Gauss on each hemisphere.
  const solver::Quadrature q = solver::half_range_product_set(polar, 2 * polar);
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
  // periodic sides, the veiled lamps' copies beyond `near` cells of p too,
  // with p less its peak (VeilPhase::irradiance), far enough for this set
  // (the nearer ones get their own sets below).
  const Shared& s = *shared_;
  const bool periodic = s.bounds.periodic_x || s.bounds.periodic_y;
  const int near = periodic ? s.veil_cells + 1 : 0;
  for (const auto& o : q.ordinates) {
    RayStop stop;
    radiance_into(p, o.omega, 0, false, std::span<float>(l, std::size_t(s.stride)), &stop);
    if (periodic && !pose_->veil_lamps.empty()) {
      detail::track_ray(s, p, o.omega, stop.t, detail::ray_track);
      detail::add_veil(s, *pose_, {p, o.omega, stop.t}, detail::ray_track, {l, nullptr},
                       {detail::VeilPhase::irradiance, std::nullopt, std::nullopt, near, {}});
    } else {
      detail::add_sun_veil(s, *pose_, {p, o.omega, stop.t}, {l, nullptr}, detail::VeilPhase::irradiance);
    }
    add(o.omega, o.weight);
  }
  // Then each veiled lamp's first scattering, on sets pointed at the lamps.
  if (!pose_->veil_lamps.empty())
    add_lamp_first(p, polar, -1, true, r.e_down.data(), r.e_up.data(), r.e_scalar.data());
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

// Gauss-Legendre in the angle theta from the lamp: the radiance grows as
// 1 / theta toward a point lamp, which the solid angle's sin theta cancels.
// (A set fixed to the zenith, Gauss in cos theta, misses 4 % of E_0 at 1.6 m
// from a lamp with 16 polar angles.) With the phase functions less their
// delta-M peak: the direct beams carry the cut peak.
void LightField::add_lamp_first(const Eigen::Vector3d& p, int polar, int vehicle, bool objects, double* e_down,
                                double* e_up, double* e_scalar) const {
  const Shared& s = *shared_;
  const bool periodic = s.bounds.periodic_x || s.bounds.periodic_y;
  const int near = periodic ? s.veil_cells + 1 : 0;
  const int n_theta = 2 * polar, n_phi = 2 * polar;
  std::vector<double> x, w;
  optics::gauss_legendre(n_theta, x, w);
  const Vec3 ext = s.grid.extent();
  const int cx = s.bounds.periodic_x ? near : 0, cy = s.bounds.periodic_y ? near : 0;
  float l[kMaxStride];
  for (std::size_t li = 0; li < pose_->veil_lamps.size(); ++li) {
    const detail::Lamp& lamp = pose_->lamps[std::size_t(pose_->veil_lamps[li])];
    if (vehicle >= 0 && lamp.vehicle != (vehicle == 1)) continue;
    for (int cj = -cy; cj <= cy; ++cj)
      for (int ci = -cx; ci <= cx; ++ci) {
        const Vec3 to = lamp.pos + Vec3(ci * ext.x(), cj * ext.y(), 0.0) - p;
        if (to.norm() < 1e-9) continue;
        const Eigen::Matrix3d turn =
            Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), to.normalized()).toRotationMatrix();
        for (int i = 0; i < n_theta; ++i) {
          const double theta = 0.5 * kPi * (x[std::size_t(i)] + 1.0);
          const double weight = 0.5 * kPi * w[std::size_t(i)] * std::sin(theta) * 2.0 * kPi / n_phi;
          for (int j = 0; j < n_phi; ++j) {
            const double phi = 2.0 * kPi * (j + 0.5) / n_phi;
            const Vec3 omega = turn * Vec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                                           std::cos(theta));
            // Only light from above reaches a planar E_d alone.
            if (!e_up && !e_scalar && omega.z() <= 0.0) continue;
            for (int k = 0; k < s.stride; ++k) l[k] = 0.0f;
            veil_into(p, omega, static_cast<int>(li), Eigen::Vector2i(ci, cj), 0, l, objects);
            for (int k = 0; k < s.nb; ++k) {
              const double lk = weight * double(l[k]);
              if (e_scalar) e_scalar[k] += lk;
              if (omega.z() > 0.0) {
                if (e_down) e_down[k] += omega.z() * lk;
              } else if (e_up) {
                e_up[k] -= omega.z() * lk;
              }
            }
          }
        }
      }
  }
}

}  // namespace murk::lightfield
