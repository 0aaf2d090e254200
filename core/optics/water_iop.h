#pragma once
// A water's inherent optical properties on a set of bands: sigma_a, sigma_s and
// a phase function per band, built from a typed WaterDesc.

#include <string>
#include <vector>

#include "murk/core/optics/phase_function.h"
#include "murk/core/optics/tables/bio_optical_tables.h"
#include "murk/core/spectral/band_vector.h"

namespace murk::optics {

// Each description struct lists its fields in `fields` for the scene archive
// (core/scene/scene_archive.h): a field missing there is lost from volume
// files and content ids.

using spectral::BandVector;
using spectral::Wavelengths;

// A phase function as a scene states it.
struct PhaseDesc {
  PhaseKind kind = PhaseKind::petzold;
  double g = 0.0;                 // henyey_greenstein, two_term_hg (forward lobe)
  double g_backward = 0.0;        // two_term_hg
  double weight_forward = 1.0;    // two_term_hg
  double ff_n = 1.10;             // fournier_forand refractive index
  double ff_mu = 0.0;             // Junge slope; 0: derive from backscatter_fraction
  double backscatter_fraction = 0.0183;  // fournier_forand, when ff_mu is 0 (Petzold's value)
  std::vector<double> table_angle_deg, table_value;  // tabulated

  template <class A, class Self>
  static void fields(A& a, Self& s) {
    a(s.kind, s.g, s.g_backward, s.weight_forward, s.ff_n, s.ff_mu, s.backscatter_fraction, s.table_angle_deg, s.table_value);
  }
};

PhaseFunction make_phase(const PhaseDesc& desc);

// A bio-optical mix (see bio_optical.h for the model and its sources).
struct BioOpticalDesc {
  double chlorophyll_mg_m3 = 0.0;
  double cdom_a440 = 0.0;       // 1/m, absorption of CDOM at 440 nm
  double cdom_slope = tables::kCdomSlopeBricaud1981PerNm;  // 1/nm
  double minerals_g_m3 = 0.0;
  PhaseDesc particle_phase;     // phase of all particles (default Petzold)

  template <class A, class Self>
  static void fields(A& a, Self& s) {
    a(s.chlorophyll_mg_m3, s.cdom_a440, s.cdom_slope, s.minerals_g_m3, s.particle_phase);
  }
};

enum class WaterKind { preset, explicit_iop, bio_optical };

struct WaterDesc {
  WaterKind kind = WaterKind::preset;
  std::string preset = "coastal";
  // explicit_iop: total absorption and scattering, 1/m per band.
  BandVector absorption, scattering;
  PhaseDesc phase;
  // bio_optical.
  BioOpticalDesc bio;

  template <class A, class Self>
  static void fields(A& a, Self& s) {
    a(s.kind, s.preset, s.absorption, s.scattering, s.phase, s.bio);
  }
};

// Names of the presets (jerlov.h): the Jerlov types from Solonenko & Mobley (2015),
// the measured ones from Williamson & Hollins (2022) and Petzold's three waters.
const std::vector<std::string>& water_preset_names();
bool is_water_preset(const std::string& name);

struct WaterIop {
  Wavelengths wavelengths;
  BandVector sigma_a;  // absorption a, 1/m
  BandVector sigma_s;  // scattering b, 1/m
  std::vector<PhaseFunction> phase;  // one per band
  std::string description;

  BandVector sigma_t() const { return sigma_a + sigma_s; }
  BandVector albedo() const;
  BandVector backscatter_fraction() const;
  // Backscattering coefficient b_b = b * B, 1/m.
  BandVector sigma_bs() const { return sigma_s * backscatter_fraction(); }
};

// Throws std::invalid_argument for an unknown preset or a bad phase description.
WaterIop make_water_iop(const WaterDesc& desc, const Wavelengths& wl);

// Adds particles (e.g. a plume's minerals) to a water: a and b add, phases mix by b.
WaterIop add_minerals(const WaterIop& water, double minerals_g_m3, const PhaseDesc& phase);

}  // namespace murk::optics
