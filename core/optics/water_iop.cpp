#include "murk/core/optics/water_iop.h"

#include <algorithm>
#include <stdexcept>

#include "murk/core/optics/bio_optical.h"
#include "murk/core/optics/jerlov.h"

namespace murk::optics {

PhaseFunction make_phase(const PhaseDesc& d) {
  switch (d.kind) {
    case PhaseKind::isotropic: return PhaseFunction::isotropic();
    case PhaseKind::henyey_greenstein: return PhaseFunction::henyey_greenstein(d.g);
    case PhaseKind::two_term_hg:
      return PhaseFunction::two_term_hg(d.g, d.g_backward, d.weight_forward);
    case PhaseKind::fournier_forand:
      return d.ff_mu > 0.0 ? PhaseFunction::fournier_forand(d.ff_n, d.ff_mu)
                           : PhaseFunction::fournier_forand_from_backscatter(d.backscatter_fraction,
                                                                            d.ff_n);
    case PhaseKind::petzold: return PhaseFunction::petzold();
    case PhaseKind::pure_water: return PhaseFunction::pure_water();
    case PhaseKind::tabulated:
      return PhaseFunction::tabulated(d.table_angle_deg, d.table_value);
    case PhaseKind::mixture: break;
  }
  throw std::invalid_argument("a phase description cannot be a mixture");
}

const std::vector<std::string>& water_preset_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const auto& p : water_presets()) v.push_back(p.name);
    return v;
  }();
  return names;
}

bool is_water_preset(const std::string& name) {
  const auto& n = water_preset_names();
  return std::find(n.begin(), n.end(), name) != n.end();
}

BandVector WaterIop::albedo() const {
  BandVector r = sigma_s;
  for (int b = 0; b < r.size(); ++b) {
    const double t = sigma_a[b] + sigma_s[b];
    r[b] = t > 0.0 ? sigma_s[b] / t : 0.0;
  }
  return r;
}

BandVector WaterIop::backscatter_fraction() const {
  BandVector r(wavelengths.size(), 0.0);
  for (int b = 0; b < r.size(); ++b) r[b] = phase[static_cast<std::size_t>(b)].backscatter_fraction();
  return r;
}

namespace {
// No absorption or scattering yet on these bands; the phase functions are pushed per band.
WaterIop zero_iop(const Wavelengths& wl, std::string description) {
  WaterIop w;
  w.wavelengths = wl;
  w.sigma_a = BandVector(wl.size(), 0.0);
  w.sigma_s = BandVector(wl.size(), 0.0);
  w.description = std::move(description);
  return w;
}

WaterIop from_constituents(const Constituents& c, const PhaseFunction& particle_phase,
                           const Wavelengths& wl, std::string description) {
  WaterIop w = zero_iop(wl, std::move(description));
  const PhaseFunction water_phase = PhaseFunction::pure_water();
  for (int b = 0; b < wl.size(); ++b) {
    const ConstituentIops i = bio_optical_iops(c, wl[b]);
    w.sigma_a[b] = i.a();
    w.sigma_s[b] = i.b();
    const double b_particles = i.b_particles + i.b_minerals;
    if (b_particles > 0.0)
      w.phase.push_back(
          PhaseFunction::mixture({{i.b_water, water_phase}, {b_particles, particle_phase}}));
    else
      w.phase.push_back(water_phase);
  }
  return w;
}

// Published total a and b: the source's water term scatters like pure water,
// the rest like Petzold's average particle (jerlov.h says why).
WaterIop from_published(const PublishedIops& p, const Wavelengths& wl, std::string description) {
  WaterIop w = zero_iop(wl, std::move(description));
  const PhaseFunction water_phase = PhaseFunction::pure_water();
  const PhaseFunction particle_phase = PhaseFunction::petzold();
  for (int b = 0; b < wl.size(); ++b) {
    w.sigma_a[b] = absorption_at(p, wl[b]).value;
    w.sigma_s[b] = scattering_at(p, wl[b]).value;
    const double b_water = std::min(w.sigma_s[b], water_scattering_at(p, wl[b]));
    const double b_particles = w.sigma_s[b] - b_water;
    w.phase.push_back(b_particles > 0.0
                          ? PhaseFunction::mixture({{b_water, water_phase}, {b_particles, particle_phase}})
                          : water_phase);
  }
  return w;
}

std::string describe(const Constituents& c) {
  return "chlorophyll " + std::to_string(c.chlorophyll_mg_m3) + " mg/m3, CDOM a440 " +
         std::to_string(c.cdom_a440) + " 1/m, minerals " + std::to_string(c.minerals_g_m3) +
         " g/m3";
}
}  // namespace

WaterIop make_water_iop(const WaterDesc& d, const Wavelengths& wl) {
  switch (d.kind) {
    case WaterKind::preset: {
      const WaterPreset* p = find_water_preset(d.preset);
      if (!p) throw std::invalid_argument("unknown water preset " + d.preset);
      if (p->iops) return from_published(*p->iops, wl, p->name + ": " + p->source);
      return from_constituents(p->constituents, PhaseFunction::petzold(), wl,
                               p->name + ": " + describe(p->constituents) + " (" + p->source +
                                   ")");
    }
    case WaterKind::bio_optical: {
      Constituents c;
      c.chlorophyll_mg_m3 = d.bio.chlorophyll_mg_m3;
      c.cdom_a440 = d.bio.cdom_a440;
      c.cdom_slope = d.bio.cdom_slope;
      c.minerals_g_m3 = d.bio.minerals_g_m3;
      return from_constituents(c, make_phase(d.bio.particle_phase), wl,
                               "bio-optical: " + describe(c));
    }
    case WaterKind::explicit_iop: {
      if (d.absorption.size() != wl.size() || d.scattering.size() != wl.size())
        throw std::invalid_argument("water: absorption and scattering need one value per band");
      WaterIop w;
      w.wavelengths = wl;
      w.sigma_a = d.absorption;
      w.sigma_s = d.scattering;
      w.phase.assign(static_cast<std::size_t>(wl.size()), make_phase(d.phase));
      w.description = "explicit IOPs, phase " + w.phase.front().describe();
      return w;
    }
  }
  throw std::invalid_argument("water: unknown kind");
}

WaterIop add_minerals(const WaterIop& water, double minerals_g_m3, const PhaseDesc& phase) {
  WaterIop w = water;
  if (minerals_g_m3 <= 0.0) return w;
  const PhaseFunction mineral_phase = make_phase(phase);
  Constituents only;
  only.minerals_g_m3 = minerals_g_m3;
  for (int b = 0; b < w.wavelengths.size(); ++b) {
    const ConstituentIops i = bio_optical_iops(only, w.wavelengths[b]);
    const std::size_t k = static_cast<std::size_t>(b);
    w.phase[k] = PhaseFunction::mixture({{w.sigma_s[b], w.phase[k]}, {i.b_minerals, mineral_phase}});
    w.sigma_a[b] += i.a_minerals;
    w.sigma_s[b] += i.b_minerals;
  }
  w.description += " + " + std::to_string(minerals_g_m3) + " g/m3 minerals";
  return w;
}

}  // namespace murk::optics
