// validate: murk against published slab problems (bench/validation/*.csv,
// each with its source), at each quality preset. A problem is a laterally
// uniform slab (periodic sides) of one water, lit by a beam and/or isotropic
// radiance from above, over a black or Lambertian bottom; the figures are
// the downward and upward irradiance at tabulated optical depths and, where
// published (--radiance-data), the diffuse radiance at the top and bottom in
// tabulated directions. Writes a Markdown table and a CSV (docs/validation.md).
//   validate [--data FILE] [--radiance-data FILE] [--quality fast,default,high] [--problems A,B,...]
//            [--md OUT.md] [--csv OUT.csv] [--check TOL] [--check-radiance TOL] [--solver "KEY: VALUE, ..."]
// --solver: overrides beside each preset (e.g. "grid: [4, 4, 256]"), for
// refinement studies.
// --check TOL: exit 1 unless every flux at or above 1 % of the incident flux
// is within TOL (relative) of the reference; --check-radiance TOL the same for
// every radiance at or above 1 % of the incident flux over pi.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "murk/core/base/memory.h"
#include "murk/core/lightfield/light_field.h"
#include "murk/core/scene/map_reader.h"
#include "murk/core/scene/scene_loader.h"
#include "murk/core/solver/solver.h"

using namespace murk;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Level {
  double tau = 0.0, e_down = 0.0, e_up = 0.0;
};

// A published diffuse radiance: at optical depth tau, in the direction of
// cosine mu (DISORT's sign: positive moving up).
struct RadianceLevel {
  double tau = 0.0, mu = 0.0, intensity = 0.0;
};

struct Problem {
  std::string id, phase;
  double tau_total = 0.0, omega = 0.0, mu0 = 0.0, fbeam = 0.0, fisot = 0.0, bottom_albedo = 0.0;
  std::vector<Level> levels;
  std::vector<RadianceLevel> radiances;
  double incident() const { return fbeam * mu0 + kPi * fisot; }
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, sep);) out.push_back(item);
  return out;
}

// The data rows of a CSV with `columns` fields (after its comment lines and
// its header), split.
std::vector<std::vector<std::string>> read_rows(const std::string& path, std::size_t columns) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::vector<std::vector<std::string>> rows;
  bool header = true;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    rows.push_back(split(line, ','));
    if (rows.back().size() != columns)
      throw std::runtime_error(path + ": expected " + std::to_string(columns) + " columns: " + line);
  }
  return rows;
}

std::vector<Problem> read_problems(const std::string& path) {
  std::vector<Problem> out;
  for (const auto& f : read_rows(path, 11)) {
    if (out.empty() || out.back().id != f[0]) {
      Problem p;
      p.id = f[0];
      p.tau_total = std::stod(f[1]);
      p.omega = std::stod(f[2]);
      p.phase = f[3];
      p.mu0 = std::stod(f[4]);
      p.fbeam = std::stod(f[5]);
      p.fisot = std::stod(f[6]);
      p.bottom_albedo = std::stod(f[7]);
      out.push_back(p);
    }
    out.back().levels.push_back({std::stod(f[8]), std::stod(f[9]), std::stod(f[10])});
  }
  return out;
}

// Adds each problem's published radiances (problem,tau,mu,intensity rows).
void read_radiances(const std::string& path, std::vector<Problem>& problems) {
  for (const auto& f : read_rows(path, 4)) {
    const auto it = std::find_if(problems.begin(), problems.end(), [&](const Problem& p) { return p.id == f[0]; });
    if (it == problems.end()) throw std::runtime_error(path + ": no problem " + f[0] + " in the slab data");
    it->radiances.push_back({std::stod(f[1]), std::stod(f[2]), std::stod(f[3])});
  }
}

constexpr double kDepth = 10.0;  // m; the slab's optical thickness sets its coefficients

// The problem as a murk scene: a 10 m slab, 2.5 m periodic sides.
std::string scene_yaml(const Problem& p, const std::string& quality, const std::string& overrides) {
  const double c = p.tau_total / kDepth;
  std::ostringstream y;
  y.precision(17);
  y << "name: " << p.id << "\nspectrum: {bands: [500]}\n"
    << "domain: {size: [2.5, 2.5, " << kDepth << "], origin: [0, 0, 0], lateral: periodic, bottom: "
    << (p.bottom_albedo > 0 ? "seabed" : "open") << "}\n";
  y << "water: {absorption: " << c * (1.0 - p.omega) << ", scattering: " << c * p.omega << ", phase: ";
  if (p.phase.rfind("hg:", 0) == 0) y << "{type: henyey_greenstein, g: " << p.phase.substr(3) << "}}\n";
  else y << "{type: isotropic}}\n";
  if (p.bottom_albedo > 0) y << "seabed: {albedo: " << p.bottom_albedo << "}\n";
  y << "lights:\n";
  if (p.fbeam > 0) y << "  - {type: sun, zenith_deg: " << std::acos(p.mu0) * 180.0 / kPi << ", azimuth_deg: 0}\n";
  if (p.fisot > 0) y << "  - {type: sky, radiance: 1}\n";
  y << "solver: {quality: " << quality << (overrides.empty() ? "" : ", " + overrides) << "}\n";
  return y.str();
}

// The scene with the problem's incident light set exactly (the file's
// spectral values are per nm; these are the band's own).
scene::SceneDesc problem_scene(const Problem& p, const std::string& quality, const std::string& overrides) {
  scene::SceneDesc s = scene::load_scene_string(scene_yaml(p, quality, overrides), p.id);
  for (auto& l : s.lights) {
    if (auto* sun = std::get_if<scene::SunDesc>(&l.light)) sun->irradiance_w_m2 = spectral::BandVector(1, p.fbeam);
    if (auto* sky = std::get_if<scene::SkyDesc>(&l.light))
      sky->zenith_radiance_w_m2_sr = spectral::BandVector(1, p.fisot);
  }
  return s;
}

// A flux, or a radiance (its `incident` the incident flux over pi, so that
// both are judged at or above 1 % of it).
struct Result {
  std::string problem, quality, quantity;
  double tau = 0.0, reference = 0.0, murk = 0.0, incident = 0.0, seconds = 0.0;
  bool radiance = false;
  std::array<int, 3> grid{};
  bool judged() const { return reference >= 0.01 * incident; }
  double error() const { return (murk - reference) / reference; }
};

std::string fmt(double v, const char* f = "%.4g") {
  char s[32];
  std::snprintf(s, sizeof s, f, v);
  return s;
}

std::vector<Result> run(const Problem& p, const std::string& quality, const std::string& overrides) {
  const scene::SceneDesc s = problem_scene(p, quality, overrides);
  const solver::SolverSettings settings = solver::resolve_settings(s);
  const solver::SolvedVolume v = solver::solve(s, settings);
  const lightfield::LightField field(v);
  std::vector<Result> out;
  // Just inside the water at the top and the bottom.
  auto depth = [&](double tau) {
    return std::clamp(kDepth * (1.0 - tau / p.tau_total), 1e-6 * kDepth, kDepth * (1.0 - 1e-6));
  };
  for (const Level& l : p.levels) {
    const double z = depth(l.tau);
    const auto probe = field.probe(Eigen::Vector3d(1.25, 1.25, z), {});
    for (const auto& [name, ref, got] : {std::tuple{"E_d", l.e_down, probe.e_down[0]}, {"E_u", l.e_up, probe.e_up[0]}}) {
      Result r;
      r.problem = p.id;
      r.quality = quality;
      r.quantity = name;
      r.tau = l.tau;
      r.reference = ref;
      r.murk = got;
      r.incident = p.incident();
      r.seconds = v.report.seconds;
      r.grid = settings.grid;
      out.push_back(r);
    }
  }
  for (const RadianceLevel& l : p.radiances) {
    // Light moving along cosine mu arrives from -mu's side; the problems are
    // azimuth-independent.
    const Eigen::Vector3d from(std::sqrt(std::max(0.0, 1.0 - l.mu * l.mu)), 0.0, -l.mu);
    Result r;
    r.problem = p.id;
    r.quality = quality;
    r.quantity = "L(mu " + fmt(l.mu, "%+.1f") + ")";
    r.tau = l.tau;
    r.reference = l.intensity;
    r.murk = field.radiance(Eigen::Vector3d(1.25, 1.25, depth(l.tau)), from)[0];
    r.incident = p.incident() / kPi;
    r.radiance = true;
    r.seconds = v.report.seconds;
    r.grid = settings.grid;
    out.push_back(r);
  }
  return out;
}

void write_markdown(const std::vector<Result>& results, const std::vector<std::string>& qualities, std::ostream& os) {
  os << "| problem | quantity | tau | reference / F |";
  for (const auto& q : qualities) os << " " << q << " |";
  os << "\n|---|---|---|---|";
  for (std::size_t i = 0; i < qualities.size(); ++i) os << "---|";
  os << "\n";
  std::map<std::string, std::map<std::string, const Result*>> rows;  // key -> quality -> result
  std::vector<std::string> order;
  for (const auto& r : results) {
    const std::string key = r.problem + "|" + r.quantity + "|" + fmt(r.tau, "%g");
    if (!rows.count(key)) order.push_back(key);
    rows[key][r.quality] = &r;
  }
  for (const auto& key : order) {
    const Result& first = *rows[key].begin()->second;
    os << "| " << first.problem << " | " << first.quantity << " | " << fmt(first.tau, "%g") << " | "
       << fmt(first.reference / first.incident) << " |";
    for (const auto& q : qualities) {
      const auto it = rows[key].find(q);
      if (it == rows[key].end()) os << " |";
      else if (it->second->judged()) os << " " << fmt(100.0 * it->second->error(), "%+.1f") << " % |";
      else os << " (" << fmt(it->second->murk / it->second->incident) << ") |";
    }
    os << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  base::keep_freed_memory();
  std::string data = std::string(MURK_SOURCE_DIR) + "/bench/validation/disort_slabs.csv", md, csv, overrides;
  std::string radiance_data = std::string(MURK_SOURCE_DIR) + "/bench/validation/disort_radiances.csv";
  std::vector<std::string> qualities = {"fast", "default", "high"}, only;
  double check = -1.0, check_radiance = -1.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--data") data = v;
    else if (a == "--quality") qualities = split(v, ',');
    else if (a == "--problems") only = split(v, ',');
    else if (a == "--md") md = v;
    else if (a == "--csv") csv = v;
    else if (a == "--radiance-data") radiance_data = v;
    else if (a == "--check") check = std::stod(v);
    else if (a == "--check-radiance") check_radiance = std::stod(v);
    else if (a == "--solver") overrides = v;
    else {
      std::cerr << "validate: unknown flag " << a << "\n";
      return 2;
    }
  }
  std::vector<Result> results;
  std::vector<Problem> problems = read_problems(data);
  if (!radiance_data.empty()) read_radiances(radiance_data, problems);
  for (const Problem& p : problems) {
    if (!only.empty() && std::find(only.begin(), only.end(), p.id) == only.end()) continue;
    for (const auto& q : qualities) {
      std::vector<Result> r;
      try {
        r = run(p, q, overrides);
      } catch (const scene::SceneError& e) {  // a --solver override the scene reader refused
        std::cerr << "validate: " << e.report() << "\n";
        return 2;
      }
      results.insert(results.end(), r.begin(), r.end());
      std::cerr << p.id << " " << q << ": " << fmt(r.front().seconds, "%.2f") << " s, grid " << r.front().grid[0]
                << "x" << r.front().grid[1] << "x" << r.front().grid[2] << "\n";
    }
  }
  write_markdown(results, qualities, std::cout);
  if (!md.empty()) {
    std::ofstream out(md);
    write_markdown(results, qualities, out);
  }
  if (!csv.empty()) {
    std::ofstream out(csv);
    out << "problem,quality,quantity,tau,reference,murk,incident,relative_error,solve_seconds,nx,ny,nz\n";
    for (const auto& r : results)
      out << r.problem << "," << r.quality << "," << r.quantity << "," << r.tau << "," << r.reference << "," << r.murk
          << "," << r.incident << "," << (r.judged() ? fmt(r.error(), "%.5f") : "") << "," << r.seconds << ","
          << r.grid[0] << "," << r.grid[1] << "," << r.grid[2] << "\n";
  }
  if (check >= 0.0 || check_radiance >= 0.0) {
    int bad = 0, judged = 0;
    for (const auto& r : results)
      if (r.judged() && (r.radiance ? check_radiance : check) >= 0.0) {
        const double tolerance = r.radiance ? check_radiance : check;
        ++judged;
        if (std::abs(r.error()) > tolerance) {
          ++bad;
          std::cerr << "validate: " << r.problem << " " << r.quality << " " << r.quantity << " at tau " << r.tau
                    << ": " << fmt(100.0 * r.error(), "%+.2f") << " % (tolerance " << 100.0 * tolerance << " %)\n";
        }
      }
    std::cout << judged - bad << " passed, " << bad << " failed\n";
    return bad ? 1 : 0;
  }
  return 0;
}
