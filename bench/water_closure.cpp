// water_closure: the Jerlov presets' K_d, solved, against the published K_d.
// Each Jerlov type (Solonenko & Mobley's a and b, jerlov.h) fills a deep
// laterally periodic slab under the sun; murk's DOM solves it, and K_d is the
// log-linear least-squares slope of the probes' E_d between 1 and 10 m. It is
// compared at the published wavelengths with
//  - Solonenko & Mobley's (2015) HydroLight K_d on the same a and b (a second
//    radiative-transfer code on the same water), and
//  - Jerlov's own K_d, the types' definition: the 1968 table S&M fitted and
//    the 1976 table (tables/jerlov_1968_tables.h, tables/jerlov_tables.h).
// Two suns: at the zenith over an open top, and S&M's own (their model's
// mu_w: 15 deg for the oceanic types, 45 deg for the coastal ones) through a
// flat surface. Writes a Markdown table and a CSV (docs/water.md).
//   water_closure [--types I,1C,...] [--nm 450,550,...] [--quality high]
//                 [--sun DEG] [--md OUT.md] [--csv OUT.csv] [--check TOL]
// --sun DEG: the second sun at DEG from the zenith for every type (a study of
// the sun's angle) instead of S&M's 15 / 45 deg.
// --check TOL: exit 1 unless murk's K_d under S&M's sun is within TOL
// (relative) of HydroLight's at every compared point.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "murk/core/base/memory.h"
#include "murk/core/lightfield/light_field.h"
#include "murk/core/optics/tables/jerlov_1968_tables.h"
#include "murk/core/optics/tables/jerlov_tables.h"
#include "murk/core/optics/tables/solonenko_mobley_2015_tables.h"
#include "murk/core/optics/water_iop.h"
#include "murk/core/scene/scene_loader.h"
#include "murk/core/solver/solver.h"

using namespace murk;
namespace tables = optics::tables;

namespace {

constexpr double kDepth = 20.0;  // m: the slab; probes reach 10 m, the open bottom is twice as deep
constexpr double kSide = 2.5;    // m: periodic sides
constexpr double kFitTop = 1.0, kFitBottom = 10.0, kFitStep = 0.5;  // m: the K_d fit's depths
constexpr double kOceanicSunDeg = 15.0, kCoastalSunDeg = 45.0;      // S&M's mu_w = 0.98 and 0.85
double g_sun_override = -1.0;                                        // --sun

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, sep);) out.push_back(item);
  return out;
}

int type_index(const std::string& type) {
  for (int k = 0; k < 10; ++k)
    if (type == tables::kJerlovIopTypeNames[k]) return k;
  throw std::invalid_argument("water_closure: unknown Jerlov type " + type);
}

std::string preset_of(const std::string& type) {
  std::string p = "jerlov_" + type;
  std::transform(p.begin(), p.end(), p.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return p;
}

bool coastal(const std::string& type) { return type.back() == 'C'; }

// The value of a table aligned with `grid` at nm, or NaN.
template <std::size_t N>
double at(const double (&grid)[N], const double* values, double nm) {
  for (std::size_t i = 0; i < N; ++i)
    if (grid[i] == nm) return values[i];
  return std::nan("");
}

double jerlov_1976(int k, double nm) {
  const tables::NmValue* rows[10] = {tables::kJerlov1976Kd_I,  tables::kJerlov1976Kd_IA, tables::kJerlov1976Kd_IB,
                                     tables::kJerlov1976Kd_II, tables::kJerlov1976Kd_III, tables::kJerlov1976Kd_1C,
                                     tables::kJerlov1976Kd_3C, tables::kJerlov1976Kd_5C, tables::kJerlov1976Kd_7C,
                                     tables::kJerlov1976Kd_9C};
  for (std::size_t i = 0; i < std::size(tables::kJerlov1976Kd_I); ++i)
    if (rows[k][i].nm == nm) return rows[k][i].value;
  return std::nan("");
}

std::string fmt(double v, const char* f = "%.4g") {
  if (std::isnan(v)) return "";
  char s[32];
  std::snprintf(s, sizeof s, f, v);
  return s;
}

std::string scene_yaml(const std::string& type, const std::vector<double>& nm, bool surface_sun,
                       const std::string& quality) {
  std::ostringstream y;
  y << "name: closure_" << type << "\nspectrum: {bands: [";
  for (std::size_t i = 0; i < nm.size(); ++i) y << (i ? ", " : "") << nm[i];
  y << "]}\ndomain: {size: [" << kSide << ", " << kSide << ", " << kDepth
    << "], lateral: periodic, bottom: open, top: " << (surface_sun ? "water_surface" : "open") << "}\n"
    << "water: {preset: " << preset_of(type) << "}\n"
    << "lights: [{type: sun, zenith_deg: "
    << (!surface_sun ? 0.0 : g_sun_override >= 0.0 ? g_sun_override : coastal(type) ? kCoastalSunDeg : kOceanicSunDeg)
    << ", azimuth_deg: 0}]\nsolver: {quality: " << quality << "}\n";
  return y.str();
}

// K_d per band: the least-squares slope of ln E_d over the fit's depths.
std::vector<double> solve_kd(const std::string& type, const std::vector<double>& nm, bool surface_sun,
                             const std::string& quality, double& seconds) {
  const scene::SceneDesc s = scene::load_scene_string(scene_yaml(type, nm, surface_sun, quality), "closure");
  const solver::SolvedVolume v = solver::solve(s, solver::resolve_settings(s));
  seconds = v.report.seconds;
  const lightfield::LightField field(v);
  std::vector<double> sx(nm.size(), 0.0), sy(nm.size(), 0.0), sxx(nm.size(), 0.0), sxy(nm.size(), 0.0);
  int n = 0;
  for (double d = kFitTop; d <= kFitBottom + 1e-9; d += kFitStep, ++n) {
    const auto probe = field.probe(Eigen::Vector3d(0.5 * kSide, 0.5 * kSide, kDepth - d), {});
    for (std::size_t b = 0; b < nm.size(); ++b) {
      const double y = std::log(probe.e_down[b]);
      sx[b] += d;
      sy[b] += y;
      sxx[b] += d * d;
      sxy[b] += d * y;
    }
  }
  std::vector<double> kd(nm.size());
  for (std::size_t b = 0; b < nm.size(); ++b) kd[b] = -(n * sxy[b] - sx[b] * sy[b]) / (n * sxx[b] - sx[b] * sx[b]);
  return kd;
}

struct Row {
  std::string type;
  double nm = 0, a = 0, b = 0, zenith = 0, sm_sun = 0, hydrolight = 0, jerlov68 = 0, jerlov76 = 0;
};

double rel(double x, double ref) { return 100.0 * (x / ref - 1.0); }

void write_markdown(const std::vector<Row>& rows, std::ostream& os) {
  os << "| type | nm | a | b | murk, zenith sun | murk, S&M's sun | HydroLight (S&M) | zenith vs HL | S&M's sun vs "
        "HL | Jerlov 1968 | Jerlov 1976 | zenith vs 1976 |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows)
    os << "| " << r.type << " | " << fmt(r.nm, "%g") << " | " << fmt(r.a) << " | " << fmt(r.b) << " | "
       << fmt(r.zenith) << " | " << fmt(r.sm_sun) << " | " << fmt(r.hydrolight) << " | "
       << fmt(rel(r.zenith, r.hydrolight), "%+.1f %%") << " | " << fmt(rel(r.sm_sun, r.hydrolight), "%+.1f %%")
       << " | " << fmt(r.jerlov68) << " | " << fmt(r.jerlov76) << " | " << fmt(rel(r.zenith, r.jerlov76), "%+.1f %%")
       << " |\n";
}

void write_csv(const std::vector<Row>& rows, std::ostream& os) {
  os << "type,nm,a,b,kd_murk_zenith,kd_murk_sm_sun,kd_hydrolight,kd_jerlov1968,kd_jerlov1976\n";
  for (const Row& r : rows)
    os << r.type << "," << r.nm << "," << r.a << "," << r.b << "," << fmt(r.zenith, "%.5g") << ","
       << fmt(r.sm_sun, "%.5g") << "," << fmt(r.hydrolight) << "," << fmt(r.jerlov68) << "," << fmt(r.jerlov76)
       << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  base::keep_freed_memory();
  std::vector<std::string> types(std::begin(tables::kJerlovIopTypeNames), std::end(tables::kJerlovIopTypeNames));
  std::vector<double> nm;
  for (double w : tables::kSM2015WavelengthsNm)
    if (w >= 400.0) nm.push_back(w);
  std::string quality = "high", md, csv;
  double check = -1.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--types") types = split(v, ',');
    else if (a == "--nm") {
      nm.clear();
      for (const auto& s : split(v, ',')) nm.push_back(std::stod(s));
    } else if (a == "--quality") quality = v;
    else if (a == "--sun") g_sun_override = std::stod(v);
    else if (a == "--md") md = v;
    else if (a == "--csv") csv = v;
    else if (a == "--check") check = std::stod(v);
    else {
      std::cerr << "water_closure: unknown flag " << a << "\n";
      return 2;
    }
  }
  std::vector<Row> rows;
  for (const auto& type : types) {
    const int k = type_index(type);
    double t_zenith = 0.0, t_sm = 0.0;
    const auto zenith = solve_kd(type, nm, false, quality, t_zenith);
    const auto sm_sun = solve_kd(type, nm, true, quality, t_sm);
    optics::WaterDesc d;
    d.preset = preset_of(type);
    const optics::WaterIop w = optics::make_water_iop(d, spectral::Wavelengths(nm));
    for (std::size_t b = 0; b < nm.size(); ++b) {
      Row r;
      r.type = type;
      r.nm = nm[b];
      r.a = w.sigma_a[static_cast<int>(b)];
      r.b = w.sigma_s[static_cast<int>(b)];
      r.zenith = zenith[b];
      r.sm_sun = sm_sun[b];
      r.hydrolight = at(tables::kSM2015WavelengthsNm, tables::kSM2015KdHydroLight[k], nm[b]);
      r.jerlov68 = at(tables::kJerlovKdWavelengthsNm, tables::kJerlov1968TableXXKd[k], nm[b]);
      r.jerlov76 = jerlov_1976(k, nm[b]);
      rows.push_back(r);
    }
    std::cerr << type << ": " << fmt(t_zenith, "%.1f") << " + " << fmt(t_sm, "%.1f") << " s\n";
  }
  write_markdown(rows, std::cout);
  if (!md.empty()) {
    std::ofstream out(md);
    write_markdown(rows, out);
  }
  if (!csv.empty()) {
    std::ofstream out(csv);
    write_csv(rows, out);
  }
  if (check >= 0.0) {
    int bad = 0, judged = 0;
    for (const Row& r : rows) {
      if (std::isnan(r.hydrolight)) continue;
      ++judged;
      if (std::abs(r.sm_sun / r.hydrolight - 1.0) > check) {
        ++bad;
        std::cerr << "water_closure: " << r.type << " at " << r.nm << " nm: murk " << fmt(r.sm_sun) << ", HydroLight "
                  << fmt(r.hydrolight) << " (" << fmt(rel(r.sm_sun, r.hydrolight), "%+.1f") << " %, tolerance "
                  << 100.0 * check << " %)\n";
      }
    }
    std::cout << judged - bad << " passed, " << bad << " failed\n";
    return bad || judged == 0 ? 1 : 0;
  }
  return 0;
}
