#pragma once
// Named waters (presets). Each is either published IOPs or a bio-optical mix:
//  - jerlov_i ... jerlov_9c: the a(l) and b(l) Solonenko & Mobley (2015,
//    Appl. Opt. 54, 5392) tabulate for the ten Jerlov types (published_iops.h).
//  - jerlov_ib_measured ... jerlov_5c_measured: the a(l) and b(l) Williamson &
//    Hollins (2022, Appl. Opt. 61, 9951) derive from measurements, for the six
//    types they cover (IB, II, III, 1C, 3C, 5C).
//    In both, b's pure-water share (the source's own water term) scatters with
//    pure water's phase function and the rest with Petzold's average-particle
//    function, the one Solonenko & Mobley's HydroLight runs used (Williamson &
//    Hollins give none).
//  - clear_ocean, coastal, turbid_harbor: a bio-optical mix (bio_optical.h),
//    chlorophyll matched to Petzold's (1972) scattering b and CDOM to his
//    absorption a, at 514 nm; particles scatter with Petzold's function.

#include <string>
#include <vector>

#include "murk/core/optics/bio_optical.h"
#include "murk/core/optics/published_iops.h"
#include "murk/core/spectral/band_vector.h"

namespace murk::optics {

// Bumped when what a preset name means changes (2: the Jerlov types became
// published IOPs, issue 17). Content ids hash it, so a volume solved with the
// old meaning is not served for the new.
inline constexpr int kWaterPresetsRevision = 2;

struct WaterPreset {
  std::string name;
  std::string source;
  std::string type;                     // Jerlov's label ("3C") of a Jerlov preset, else empty
  const PublishedIops* iops = nullptr;  // set: the preset is these published IOPs
  Constituents constituents;            // otherwise: this bio-optical mix
};

// All presets, derived on first use.
const std::vector<WaterPreset>& water_presets();
// nullptr when unknown.
const WaterPreset* find_water_preset(const std::string& name);

// Jerlov's (1976) K_d(lambda) table of a Jerlov preset's type (empty for other presets).
spectral::SpectralTable jerlov_kd_table(const std::string& preset);

// The wavelength (nm) and (a, b) of Petzold's measurement behind a Petzold preset.
struct PetzoldMeasurement {
  double nm, a, b;
};
bool petzold_measurement(const std::string& preset, PetzoldMeasurement& out);

}  // namespace murk::optics
