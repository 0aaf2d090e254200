// What every pose of a light field shares (LightField::Shared): the scene,
// the media's extinction tables, the stored SH sources, and the phase tables
// the veil integrates with.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "murk/core/base/parallel.h"
#include "murk/core/lightfield/light_field_internal.h"
#include "murk/core/optics/forward_peak.h"
#include "murk/core/optics/phase_function.h"
#include "murk/core/optics/water_iop.h"
#include "murk/core/scene/boundaries.h"
#include "murk/core/solver/direct_light.h"
#include "murk/core/solver/spherical_harmonics.h"

namespace murk::lightfield {

namespace detail {
namespace {

// P_0(mu) .. P_L(mu) by Bonnet's recursion.
void legendre_polynomials(double mu, std::vector<double>& p) {
  p[0] = 1.0;
  if (p.size() > 1) p[1] = mu;
  for (std::size_t l = 2; l < p.size(); ++l) {
    const auto n = static_cast<double>(l);
    p[l] = ((2.0 * n - 1.0) * mu * p[l - 1] - (n - 1.0) * p[l - 2]) / n;
  }
}

}  // namespace
}  // namespace detail

using detail::heading_of;
using detail::kAttenuationStep;
using detail::kMaxCoef;
using detail::kMaxStride;
using detail::kPhaseEntries;
using detail::kPi;
using detail::legendre_polynomials;

namespace {
// The scattering angle of phase-table entry i: sin(theta / 2) = x^2, x = i / (entries - 1).
double entry_angle(int i) {
  const double x = double(i) / (kPhaseEntries - 1);
  return 2.0 * std::asin(std::min(1.0, x * x));
}
}  // namespace

LightField::Shared::Shared(const solver::SolvedVolume& v)
    : scene(v.scene),
      split(v.vehicle_split),
      world_split(v.world_split),
      sun_split(v.sun_split),
      grid(v.grid),
      bounds(scene::boundaries_of(v.scene.domain)),
      objects(v.scene),
      clearance(v.scene) {
  for (const auto& b : v.bands) media.push_back(b.medium);
  nb = static_cast<int>(v.bands.size());
  stride = (nb + 3) / 4 * 4;
  if (stride > kMaxStride) throw std::invalid_argument("light field: too many bands");
  order = v.sh_order;
  ncoef = solver::sh_count(order);
  if (ncoef > kMaxCoef) throw std::invalid_argument("light field: SH order above 24");
  uniform = std::all_of(media.begin(), media.end(),
                        [](const solver::BandMedium& m) { return m.stride == 0; });
  lamp_offsets = solver::lamp_images(grid, bounds, media, solver::kFrameLampImageDepth);
  veil_cells = v.veil_cells;
  const int nx = bounds.periodic_x ? veil_cells : 0, ny = bounds.periodic_y ? veil_cells : 0;
  veil_offsets.push_back(Eigen::Vector2i::Zero());
  for (int j = -ny; j <= ny; ++j)
    for (int i = -nx; i <= nx; ++i)
      if (i || j) veil_offsets.emplace_back(i, j);
  const std::size_t cells = uniform ? 1 : grid.count();
  kt.assign(cells * stride, 0.0f);
  c.assign(cells * stride, 0.0f);
  sigma_s.assign(cells * stride, 0.0f);
  visible.assign(std::size_t(stride), 0.0f);
  for (int k = 0; k < nb; ++k) {
    const solver::BandMedium& m = media[k];
    visible[k] = v.bands[k].skipped ? 0.0f : 1.0f;
    for (std::size_t i = 0; i < cells; ++i) {
      const std::size_t mi = m.at(i);
      kt[i * stride + k] = static_cast<float>(m.sigma_t[mi]);
      if (!v.bands[k].skipped) kt_max = std::max(kt_max, m.sigma_t[mi]);
      if (!v.bands[k].skipped && (kt_min == 0.0 || m.sigma_t[mi] < kt_min)) kt_min = m.sigma_t[mi];
      c[i * stride + k] = static_cast<float>(m.sigma_a[mi] + m.sigma_s_unscaled[mi]);
      sigma_s[i * stride + k] = static_cast<float>(m.sigma_s_unscaled[mi]);
    }
  }
  if (uniform) {
    const auto n = static_cast<std::size_t>(2.0 * grid.extent().norm() / kAttenuationStep) + 2;
    attenuation.resize(n * stride);
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < stride; ++k)
        attenuation[i * stride + k] =
            std::exp(-kt[k] * static_cast<float>(double(i) * kAttenuationStep));
  }
  seabed_albedo.assign(std::size_t(stride), 0.0f);
  if (v.scene.seabed)
    for (int k = 0; k < nb; ++k) seabed_albedo[k] = static_cast<float>(v.scene.seabed->albedo[k]);
  solve_position = v.scene.vehicle.position;
  solve_heading = heading_of(v.scene.vehicle);
  load_sources(v);
  build_phase_tables(v);
  if (seabed_per_point && !objects.empty()) glow = detail::build_glow_table(*this);
  glow_shades_all = !glow.gamma.empty() && std::all_of(v.scene.lights.begin(), v.scene.lights.end(), [](const scene::LightDesc& l) {
                      return std::holds_alternative<scene::LampDesc>(l.light);
                    });
}

void LightField::Shared::load_sources(const solver::SolvedVolume& v) {
  const std::size_t nv = grid.count(), nc = std::size_t(ncoef), s = std::size_t(stride);
  auto gather = [&](auto member, std::vector<float>& out) {
    bool any = false;
    for (const auto& b : v.bands) any = any || !(b.*member).empty();
    if (!any) return;
    out.assign(nv * nc * s, 0.0f);
    for (int k = 0; k < nb; ++k) {
      const std::vector<float>& src = v.bands[k].*member;
      if (v.bands[k].skipped || src.empty()) continue;
      for (std::size_t vox = 0; vox < nv; ++vox)
        for (std::size_t cc = 0; cc < nc; ++cc) out[(vox * nc + cc) * s + k] = src[vox * nc + cc];
    }
  };
  gather(&solver::SolvedBand::source, fixed);
  gather(&solver::SolvedBand::vehicle_source, vehicle);
  const std::size_t cols = grid.columns();
  seabed_fixed.assign(cols * s, 0.0f);
  if (v.vehicle_split) seabed_vehicle.assign(cols * s, 0.0f);
  // The lamps' first scattering comes back per point (seabed_first_*), unless
  // that would cost too much.
  int lamps = 0;
  for (const auto& l : v.scene.lights)
    if (const auto* lamp = std::get_if<scene::LampDesc>(&l.light))
      lamps += (lamp->mount == scene::Mount::vehicle ? v.vehicle_split : v.world_split) ? 1 : 0;
  seabed_nodes = detail::seabed_nodes_per_column(cols, lamps);
  seabed_per_point = seabed_nodes > 0 && std::any_of(v.bands.begin(), v.bands.end(), [](const solver::SolvedBand& b) {
                       return !b.seabed_first.empty();
                     });
  const std::vector<double> none;
  for (int k = 0; k < nb; ++k) {
    const solver::SolvedBand& b = v.bands[k];
    if (b.skipped || b.seabed_diffuse.empty()) continue;
    const auto& first = seabed_per_point ? b.seabed_first : none;
    const auto& first_vehicle = seabed_per_point ? b.seabed_first_vehicle : none;
    auto at = [](const std::vector<double>& a, std::size_t i) { return a.empty() ? 0.0 : a[i]; };
    for (std::size_t col = 0; col < cols; ++col) {
      const double veh = at(b.seabed_diffuse_vehicle, col);
      seabed_fixed[col * s + k] = static_cast<float>(b.seabed_diffuse[col] - veh - at(first, col));
      if (v.vehicle_split) seabed_vehicle[col * s + k] = static_cast<float>(veh - at(first_vehicle, col));
    }
  }
}

void LightField::Shared::build_sun_peak(const std::vector<optics::DeltaMPeak>& peaks, const std::vector<double>& f) {
  if (std::none_of(f.begin(), f.end(), [](double x) { return x > 0.0; })) return;
  std::vector<double> theta(kPhaseEntries);
  for (int i = 0; i < kPhaseEntries; ++i) theta[std::size_t(i)] = entry_angle(i);
  const int rows = detail::kSunPeakScatterings - 1;
  sun_peak.assign(std::size_t(rows) * kPhaseEntries * stride, 0.0f);
  base::parallel_rows(nb, 0, [&](int k, int) {
    if (!(f[std::size_t(k)] > 0.0)) return;
    const auto spread = optics::peak_convolutions(optics::forward_peak(peaks[std::size_t(k)]),
                                                  detail::kSunPeakScatterings, theta);
    // In the forward hemisphere only, as the peak itself: behind, light would
    // have turned through several wide scatterings, off the beam's path that
    // the spread assumes (sun_veil.cpp).
    for (int n = 0; n < rows; ++n)
      for (int i = 0; i < kPhaseEntries && theta[std::size_t(i)] < 0.5 * kPi; ++i)
        sun_peak[(std::size_t(n) * kPhaseEntries + i) * stride + k] =
            static_cast<float>(f[std::size_t(k)] * spread[std::size_t(n)][std::size_t(i)]);
  });
}

void LightField::Shared::build_phase_tables(const solver::SolvedVolume& v) {
  const scene::SceneDesc& sc = v.scene;
  std::vector<std::vector<optics::PhaseFunction>> kind_phase;
  std::vector<optics::WaterIop> waters;
  waters.push_back(optics::make_water_iop(sc.water, sc.wavelengths));
  if (!uniform)
    for (const auto& l : sc.layers)
      waters.push_back(optics::make_water_iop(l.water, sc.wavelengths));
  for (const auto& w : waters) kind_phase.push_back(w.phase);
  if (!uniform && sc.plume) {
    mineral_kind = static_cast<int>(kind_phase.size());
    kind_phase.emplace_back(std::size_t(nb), optics::PhaseFunction::petzold());
  }
  kinds = static_cast<int>(kind_phase.size());
  phase.assign(std::size_t(kinds) * kPhaseEntries * stride, 0.0f);
  phase_series.assign(phase.size(), 0.0f);
  phase_no_peak.assign(phase.size(), 0.0f);
  std::vector<double> legendre(std::size_t(order) + 1);
  for (int kind = 0; kind < kinds; ++kind) {
    std::vector<std::vector<double>> chi;  // per band, l = 0..L, less the truncated share f
    std::vector<optics::DeltaMPeak> peaks;
    std::vector<double> cut;  // f per band
    for (int k = 0; k < nb; ++k) {
      chi.push_back(kind_phase[kind][k].legendre_moments(order + 1));
      const double f = v.report.settings.delta_m
                           ? std::clamp(chi.back()[std::size_t(order) + 1], 0.0, 1.0 - 1e-9)
                           : 0.0;
      for (double& moment : chi.back()) moment -= f;
      peaks.emplace_back(kind_phase[kind][k], order, f);
      cut.push_back(f);
    }
    if (kind == 0 && sun_split) build_sun_peak(peaks, cut);
    for (int i = 0; i < kPhaseEntries; ++i) {
      const double theta = entry_angle(i);
      legendre_polynomials(std::cos(theta), legendre);
      for (int k = 0; k < nb; ++k) {
        const std::size_t at = (std::size_t(kind) * kPhaseEntries + i) * stride + k;
        phase[at] = static_cast<float>(kind_phase[kind][k].eval_angle(theta));
        phase_no_peak[at] = static_cast<float>(peaks[std::size_t(k)].rest(theta));
        double p = 0.0;
        for (int l = 0; l <= order; ++l)
          p += (2 * l + 1) / (4.0 * kPi) * chi[std::size_t(k)][std::size_t(l)] *
               legendre[std::size_t(l)];
        phase_series[at] = static_cast<float>(p);
      }
    }
  }
  if (uniform) return;
  // Which water each voxel holds (as build_media decides), and the plume's share of its scattering.
  const std::size_t nv = grid.count();
  voxel_kind.assign(nv, 0);
  if (sc.plume) mineral.assign(nv * stride, 0.0f);
  for (int kz = 0; kz < grid.nz; ++kz) {
    const double z = grid.centre(0, 0, kz).z();
    std::uint8_t kind = 0;
    for (std::size_t l = 0; l < sc.layers.size(); ++l)
      if (z >= sc.layers[l].z_min && z < sc.layers[l].z_max)
        kind = static_cast<std::uint8_t>(l + 1);
    for (int j = 0; j < grid.ny; ++j)
      for (int i = 0; i < grid.nx; ++i) {
        const std::size_t vox = grid.index(i, j, kz);
        voxel_kind[vox] = kind;
        if (!sc.plume) continue;
        for (int k = 0; k < nb; ++k) {
          const double b = double(sigma_s[vox * stride + k]), bw = waters[kind].sigma_s[k];
          mineral[vox * stride + k] =
              b > 0.0 ? static_cast<float>(std::clamp(1.0 - bw / b, 0.0, 1.0)) : 0.0f;
        }
      }
  }
}

}  // namespace murk::lightfield
