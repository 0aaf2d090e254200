#include "murk/core/optics/published_iops.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>

#include "murk/core/optics/pure_water.h"
#include "murk/core/optics/tables/solonenko_mobley_2015_tables.h"
#include "murk/core/optics/tables/williamson_hollins_2022_tables.h"

namespace murk::optics {

namespace {

// Williamson & Hollins' scattering model is Haltrin's, with its water term
// printed as 0.00583 (400/l)^4.322 (tishibashi-cpu/jerlov DATA.md s. 9), the
// same as Solonenko & Mobley's Eq. (8).
constexpr double kWH2022WaterCoeff = 0.00583;
constexpr double kWH2022WaterExponent = 4.322;
// Williamson & Hollins' measured points start at 412 nm (DATA.md s. 9).
constexpr double kWH2022FirstMeasuredNm = 412.0;

// The value of a (nm, value) list at nm, or NaN.
double fill_at(const tables::NmValue* rows, std::size_t n, double nm) {
  for (std::size_t i = 0; i < n; ++i)
    if (rows[i].nm == nm) return rows[i].value;
  return std::nan("");
}

PublishedIops solonenko_mobley(int k) {
  PublishedIops p;
  p.type = tables::kJerlovIopTypeNames[k];
  p.source = IopSource::solonenko_mobley_2015;
  p.citation = citation(p.source) + ", Tables 4-8, type " + p.type;
  p.b_water_400 = tables::kSM2015Eq8WaterCoeff;
  p.b_water_exponent = tables::kSM2015Eq8WaterExponent;
  const std::string type = p.type;
  for (std::size_t i = 0; i < std::size(tables::kSM2015WavelengthsNm); ++i) {
    const double nm = tables::kSM2015WavelengthsNm[i];
    double a = tables::kSM2015A[k][i];
    std::string a_note;
    if (std::isnan(a)) {
      // The printed row is a copy of another (DATA.md s. 1); Williamson &
      // Hollins' substitute is the only a there is.
      a = type == "3C" ? fill_at(tables::kSM2015WHFillA_3C, std::size(tables::kSM2015WHFillA_3C), nm)
                       : fill_at(tables::kSM2015WHFillA_5C, std::size(tables::kSM2015WHFillA_5C), nm);
      a_note = "printed row corrupt; Williamson & Hollins' substitute";
    }
    const bool reconstructed = (type == "3C" && nm >= 675.0) || (type == "5C" && nm >= 600.0);
    p.a.nm.push_back(nm);
    p.a.value.push_back(a);
    p.a.note.push_back(a_note);
    p.b.nm.push_back(nm);
    p.b.value.push_back(tables::kSM2015B[k][i]);
    p.b.note.push_back(reconstructed ? "printed row corrupt; the paper's Eq. (8)" : "");
  }
  return p;
}

PublishedIops williamson_hollins(int k) {
  PublishedIops p;
  p.type = tables::kWH2022TypeNames[k];
  p.source = IopSource::williamson_hollins_2022;
  p.citation = citation(p.source) + ", type " + p.type + " (Dstl spreadsheet behind Table 7)";
  p.b_water_400 = kWH2022WaterCoeff;
  p.b_water_exponent = kWH2022WaterExponent;
  for (std::size_t i = 0; i < std::size(tables::kWH2022WavelengthsNm); ++i) {
    const double nm = tables::kWH2022WavelengthsNm[i];
    const std::string note = nm < kWH2022FirstMeasuredNm ? "their model, below the first measured point" : "";
    for (auto* c : {&p.a, &p.b}) {
      c->nm.push_back(nm);
      c->note.push_back(note);
    }
    p.a.value.push_back(tables::kWH2022A[k][i]);
    p.b.value.push_back(tables::kWH2022B[k][i]);
  }
  return p;
}

const std::vector<PublishedIops>& all(IopSource source) {
  static const std::vector<PublishedIops> sm = [] {
    std::vector<PublishedIops> v;
    for (int k = 0; k < 10; ++k) v.push_back(solonenko_mobley(k));
    return v;
  }();
  static const std::vector<PublishedIops> wh = [] {
    std::vector<PublishedIops> v;
    for (int k = 0; k < 6; ++k) v.push_back(williamson_hollins(k));
    return v;
  }();
  return source == IopSource::solonenko_mobley_2015 ? sm : wh;
}

std::string format_nm(double nm) {
  char s[16];
  std::snprintf(s, sizeof s, "%g", nm);
  return s;
}

// Interpolates inside the table; outside, `beyond(edge_index)`.
template <class Beyond>
IopValue lookup(const TabulatedCoefficient& c, double nm, Beyond beyond) {
  const std::size_t n = c.nm.size();
  if (nm < c.nm.front()) return beyond(0);
  if (nm > c.nm.back()) return beyond(n - 1);
  const auto it = std::lower_bound(c.nm.begin(), c.nm.end(), nm);
  const std::size_t hi = static_cast<std::size_t>(it - c.nm.begin());
  if (c.nm[hi] == nm) return {c.value[hi], c.note[hi]};
  const std::size_t lo = hi - 1;
  const double u = (nm - c.nm[lo]) / (c.nm[hi] - c.nm[lo]);
  std::string note = "interpolated";
  for (std::size_t i : {lo, hi})
    if (!c.note[i].empty()) note += " (" + format_nm(c.nm[i]) + " nm: " + c.note[i] + ")";
  return {c.value[lo] + u * (c.value[hi] - c.value[lo]), note};
}

std::string beyond_note(const TabulatedCoefficient& c, std::size_t edge, const char* water) {
  return std::string("beyond the table (") + format_nm(c.nm.front()) + "-" + format_nm(c.nm.back()) + " nm): " +
         water + " + the rest as at " + format_nm(c.nm[edge]) + " nm";
}

}  // namespace

std::string citation(IopSource source) {
  return source == IopSource::solonenko_mobley_2015
             ? "Solonenko & Mobley (2015), Appl. Opt. 54, 5392"
             : "Williamson & Hollins (2022), Appl. Opt. 61, 9951";
}

const PublishedIops* published_iops(IopSource source, const std::string& type) {
  for (const auto& p : all(source))
    if (p.type == type) return &p;
  return nullptr;
}

const std::vector<std::string>& published_types(IopSource source) {
  static const auto names = [](IopSource s) {
    std::vector<std::string> v;
    for (const auto& p : all(s)) v.push_back(p.type);
    return v;
  };
  static const std::vector<std::string> sm = names(IopSource::solonenko_mobley_2015);
  static const std::vector<std::string> wh = names(IopSource::williamson_hollins_2022);
  return source == IopSource::solonenko_mobley_2015 ? sm : wh;
}

double water_scattering_at(const PublishedIops& p, double nm) {
  return p.b_water_400 * std::pow(400.0 / nm, p.b_water_exponent);
}

IopValue absorption_at(const PublishedIops& p, double nm) {
  return lookup(p.a, nm, [&](std::size_t edge) {
    const double excess = std::max(0.0, p.a.value[edge] - pure_water_absorption(p.a.nm[edge]));
    return IopValue{pure_water_absorption(nm) + excess, beyond_note(p.a, edge, "murk's pure water")};
  });
}

IopValue scattering_at(const PublishedIops& p, double nm) {
  return lookup(p.b, nm, [&](std::size_t edge) {
    const double particles = std::max(0.0, p.b.value[edge] - water_scattering_at(p, p.b.nm[edge]));
    return IopValue{water_scattering_at(p, nm) + particles, beyond_note(p.b, edge, "the source's water term")};
  });
}

}  // namespace murk::optics
