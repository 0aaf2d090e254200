#pragma once
// Published inherent optical properties of the Jerlov water types: the total
// absorption a(l) and scattering b(l) (pure water included) that
//  - Solonenko & Mobley (2015), Appl. Opt. 54, 5392, tabulate for all ten
//    types (retrieved from Jerlov's K_d with their bio-optical model), and
//  - Williamson & Hollins (2022), Appl. Opt. 61, 9951, give for six types
//    (IB, II, III, 1C, 3C, 5C) from measured a and b,
// on their own wavelengths (tables/solonenko_mobley_2015_tables.h,
// tables/williamson_hollins_2022_tables.h), with where every value came from.
// They are not a mix of murk's bio-optical constituents (bio_optical.h) and
// are not forced into one: both papers built their spectra with their own
// models (Haltrin's two-component scattering, their own absorption terms).

#include <string>
#include <vector>

namespace murk::optics {

enum class IopSource { solonenko_mobley_2015, williamson_hollins_2022 };

// One coefficient on the source's wavelengths, with a note per point: empty
// for a value used as published, else what it is instead.
struct TabulatedCoefficient {
  std::vector<double> nm, value;
  std::vector<std::string> note;
};

struct PublishedIops {
  std::string type;      // Jerlov's label: "I", "IA", ..., "9C"
  IopSource source = IopSource::solonenko_mobley_2015;
  std::string citation;  // the source of a and b
  TabulatedCoefficient a, b;  // 1/m, total: pure water included
  // The pure-water share of b in the source's own scattering model,
  // b_w = b_water_400 (400 / l)^b_water_exponent; the rest is particles.
  double b_water_400 = 0.0, b_water_exponent = 0.0;
};

// nullptr when the source has no such type.
const PublishedIops* published_iops(IopSource source, const std::string& type);
// The types a source covers, in Jerlov's order.
const std::vector<std::string>& published_types(IopSource source);
// "Solonenko & Mobley (2015), Appl. Opt. 54, 5392" etc.
std::string citation(IopSource source);

// A coefficient at one wavelength and where it came from (empty: as published).
struct IopValue {
  double value = 0.0;
  std::string note;
};
// Linear in wavelength between tabulated points. Beyond the table the
// constituents' share is held at the end value: a = pure water (pure_water.h)
// + the table's excess over it there; b = the source's water term + its
// particles' share there.
IopValue absorption_at(const PublishedIops& p, double nm);
IopValue scattering_at(const PublishedIops& p, double nm);
double water_scattering_at(const PublishedIops& p, double nm);

}  // namespace murk::optics
