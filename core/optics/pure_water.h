#pragma once
// Pure sea water: absorption (Pope & Fry 1997, Smith & Baker 1981 outside
// 380-727.5 nm) and molecular scattering (Morel 1974), whose phase function is
// PhaseFunction::pure_water().

#include "murk/core/spectral/band_vector.h"

namespace murk::optics {

// Where pure water's absorption is tabulated; a scene's bands must lie inside.
inline constexpr double kPureWaterMinNm = 200.0;
inline constexpr double kPureWaterMaxNm = 800.0;

// a_w(lambda) in 1/m.
double pure_water_absorption(double nm);
// b_w(lambda) in 1/m, sea water of salinity 35-39 per mille.
double pure_seawater_scattering(double nm);

spectral::BandVector pure_water_absorption(const spectral::Wavelengths& wl);
spectral::BandVector pure_seawater_scattering(const spectral::Wavelengths& wl);

}  // namespace murk::optics
