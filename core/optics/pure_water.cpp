#include "murk/core/optics/pure_water.h"

#include <cmath>
#include <iterator>

#include "murk/core/optics/tables/pure_water_tables.h"

namespace murk::optics {

static_assert(tables::kSmithBaker1981Absorption[0].nm == kPureWaterMinNm);
static_assert(std::end(tables::kSmithBaker1981Absorption)[-1].nm == kPureWaterMaxNm);

double pure_water_absorption(double nm) {
  static const spectral::SpectralTable pope_fry = spectral::make_table(tables::kPopeFry1997Absorption);
  static const spectral::SpectralTable smith_baker = spectral::make_table(tables::kSmithBaker1981Absorption);
  if (nm >= pope_fry.nm.front() && nm <= pope_fry.nm.back())
    return spectral::interpolate(pope_fry, nm);
  return spectral::interpolate(smith_baker, nm);
}

double pure_seawater_scattering(double nm) {
  return tables::kMorelSeawaterB500 * std::pow(nm / tables::kMorelReferenceNm, -tables::kMorelExponent);
}

spectral::BandVector pure_water_absorption(const spectral::Wavelengths& wl) {
  return spectral::sample_at_centres([](double nm) { return pure_water_absorption(nm); }, wl);
}

spectral::BandVector pure_seawater_scattering(const spectral::Wavelengths& wl) {
  return spectral::sample_at_centres([](double nm) { return pure_seawater_scattering(nm); }, wl);
}

}  // namespace murk::optics
