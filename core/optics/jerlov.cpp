#include "murk/core/optics/jerlov.h"

#include <cmath>

#include "murk/core/optics/tables/jerlov_tables.h"

namespace murk::optics {

namespace {

// Petzold's measurements' nominal wavelength (Petzold 1972).
constexpr double kPetzoldNm = 514.0;

struct JerlovType {
  const char* name;
  const char* label;
  spectral::SpectralTable kd;
};

const std::vector<JerlovType>& jerlov_types() {
  static const std::vector<JerlovType> types = {
      {"jerlov_i", "I", spectral::make_table(tables::kJerlov1976Kd_I)},
      {"jerlov_ia", "IA", spectral::make_table(tables::kJerlov1976Kd_IA)},
      {"jerlov_ib", "IB", spectral::make_table(tables::kJerlov1976Kd_IB)},
      {"jerlov_ii", "II", spectral::make_table(tables::kJerlov1976Kd_II)},
      {"jerlov_iii", "III", spectral::make_table(tables::kJerlov1976Kd_III)},
      {"jerlov_1c", "1C", spectral::make_table(tables::kJerlov1976Kd_1C)},
      {"jerlov_3c", "3C", spectral::make_table(tables::kJerlov1976Kd_3C)},
      {"jerlov_5c", "5C", spectral::make_table(tables::kJerlov1976Kd_5C)},
      {"jerlov_7c", "7C", spectral::make_table(tables::kJerlov1976Kd_7C)},
      {"jerlov_9c", "9C", spectral::make_table(tables::kJerlov1976Kd_9C)},
  };
  return types;
}

// Chlorophyll from b, then CDOM from what a still lacks.
Constituents match_petzold(const tables::PetzoldWaterIops& p) {
  auto b_of = [](double chl) {
    Constituents c;
    c.chlorophyll_mg_m3 = chl;
    return bio_optical_iops(c, kPetzoldNm).b();
  };
  double lo = 0.0, hi = 1000.0;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (b_of(mid) < p.b ? lo : hi) = mid;
  }
  Constituents c;
  c.chlorophyll_mg_m3 = 0.5 * (lo + hi);
  const double a_missing = p.a - bio_optical_iops(c, kPetzoldNm).a();
  if (a_missing > 0.0)
    c.cdom_a440 = a_missing / std::exp(-c.cdom_slope * (kPetzoldNm - 440.0));
  return c;
}

WaterPreset published(const std::string& name, IopSource source, const std::string& label) {
  WaterPreset p;
  p.name = name;
  p.type = label;
  p.iops = published_iops(source, label);
  p.source = p.iops->citation + ": a and b as tabulated; particles' phase Petzold average-particle";
  return p;
}

WaterPreset petzold(const std::string& name, const std::string& source, const tables::PetzoldWaterIops& m) {
  WaterPreset p;
  p.name = name;
  p.source = source;
  p.constituents = match_petzold(m);
  return p;
}

}  // namespace

const std::vector<WaterPreset>& water_presets() {
  static const std::vector<WaterPreset> presets = [] {
    std::vector<WaterPreset> v;
    for (const auto& t : jerlov_types()) v.push_back(published(t.name, IopSource::solonenko_mobley_2015, t.label));
    for (const auto& t : jerlov_types())
      if (published_iops(IopSource::williamson_hollins_2022, t.label))
        v.push_back(published(std::string(t.name) + "_measured", IopSource::williamson_hollins_2022, t.label));
    v.push_back(petzold("clear_ocean", "Petzold (1972) clear ocean, a and b at 514 nm", tables::kPetzoldClearOcean));
    v.push_back(petzold("coastal", "Petzold (1972) coastal ocean, a and b at 514 nm", tables::kPetzoldCoastalOcean));
    v.push_back(
        petzold("turbid_harbor", "Petzold (1972) turbid harbor, a and b at 514 nm", tables::kPetzoldTurbidHarbor));
    return v;
  }();
  return presets;
}

const WaterPreset* find_water_preset(const std::string& name) {
  for (const auto& p : water_presets())
    if (p.name == name) return &p;
  return nullptr;
}

spectral::SpectralTable jerlov_kd_table(const std::string& preset) {
  const WaterPreset* p = find_water_preset(preset);
  if (!p || p->type.empty()) return {};
  for (const auto& t : jerlov_types())
    if (p->type == t.label) return t.kd;
  return {};
}

bool petzold_measurement(const std::string& preset, PetzoldMeasurement& out) {
  const tables::PetzoldWaterIops* p = preset == "clear_ocean"     ? &tables::kPetzoldClearOcean
                                      : preset == "coastal"       ? &tables::kPetzoldCoastalOcean
                                      : preset == "turbid_harbor" ? &tables::kPetzoldTurbidHarbor
                                                                  : nullptr;
  if (!p) return false;
  out = {kPetzoldNm, p->a, p->b};
  return true;
}

}  // namespace murk::optics
