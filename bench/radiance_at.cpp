// radiance_at: where a frame's radiance comes from, at one point of a scene,
// against the Monte Carlo reference. For each direction it prints murk's
// diffuse radiance in its three parts (the stored sources' orders, the lamps'
// and the sun's first scattering along the ray, and the surface the ray ends
// on), the reference's, and the ratio of murk's stored light to what the
// reference leaves for it (its radiance less murk's other two parts). With
// --max-depth 1, 2, ... the reference stops after that many scatterings and
// reflections, so the orders can be told apart (docs/validation.md).
//   radiance_at --scene FILE --point X,Y,Z [--band K] [--paths N]
//               [--max-depth D] [--solver "KEY: VALUE, ..."] [--check TOL]
// --check TOL: exit 1 unless murk's E_d and E_u at the point are within TOL (relative)
// of the reference's.
// Directions: the zenith and nadir, and 30-degree steps from them in the xz
// and yz planes, each the direction the light arrives from. A direction that
// meets a lamp is singular in both (the lamp's glow grows without bound
// toward it) and its ratio means nothing.

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "murk/core/lightfield/light_field.h"
#include "murk/core/reference/path_tracer.h"
#include "murk/core/scene/scene_loader.h"
#include "murk/core/scene/yaml_document.h"
#include "murk/core/solver/solver.h"

using namespace murk;

namespace {

struct Options {
  std::string scene, overrides;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  int band = -1;  // -1: the middle one
  long long paths = 200000;
  int max_depth = 10000;
  double check = 0.0;  // 0: none
};

Eigen::Vector3d parse_point(const std::string& text) {
  std::stringstream in(text);
  Eigen::Vector3d p;
  char comma = 0;
  if (!(in >> p.x() >> comma >> p.y() >> comma >> p.z()))
    throw std::invalid_argument("--point wants X,Y,Z, got \"" + text + "\"");
  return p;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--scene") o.scene = v;
    else if (a == "--point") o.point = parse_point(v);
    else if (a == "--band") o.band = std::stoi(v);
    else if (a == "--paths") o.paths = std::stoll(v);
    else if (a == "--max-depth") o.max_depth = std::stoi(v);
    else if (a == "--solver") o.overrides = v;
    else if (a == "--check") o.check = std::stod(v);
    else throw std::invalid_argument("unknown option " + a);
  }
  if (o.scene.empty()) throw std::invalid_argument("--scene FILE is required");
  return o;
}

// The zenith, the nadir, and 30-degree steps between them in the xz and yz planes.
std::vector<Eigen::Vector3d> directions() {
  std::vector<Eigen::Vector3d> out;
  for (int step = 0; step <= 6; ++step) {
    const double t = step * std::numbers::pi / 6.0;
    if (step == 0 || step == 6) {
      out.emplace_back(0.0, 0.0, std::cos(t));
      continue;
    }
    out.emplace_back(std::sin(t), 0.0, std::cos(t));
    out.emplace_back(0.0, std::sin(t), std::cos(t));
  }
  return out;
}

scene::SceneDesc load(const Options& o) {
  if (o.overrides.empty()) return scene::load_scene_file(o.scene);
  std::ifstream in(o.scene);
  if (!in) throw std::invalid_argument("cannot read " + o.scene);
  std::stringstream text;
  text << in.rdbuf();
  return scene::load_scene_string(text.str(), o.scene, scene::parse_yaml("{" + o.overrides + "}", "--solver"));
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse(argc, argv);
    const scene::SceneDesc s = load(o);
    const int band = o.band >= 0 ? o.band : static_cast<int>(s.wavelengths.size()) / 2;
    if (band >= static_cast<int>(s.wavelengths.size())) throw std::invalid_argument("--band out of range");
    const solver::SolvedVolume v = solver::solve(s, solver::resolve_settings(s));
    const lightfield::LightField field(v);
    const std::vector<Eigen::Vector3d> from = directions();
    reference::ReferenceOptions ro;
    ro.paths = o.paths;
    ro.max_depth = o.max_depth;
    const reference::ReferenceProbe ref = reference::reference_probe(s, o.point, from, ro);
    const lightfield::ProbeResult probe = field.probe(o.point, {}, 16);
    const auto k = static_cast<std::size_t>(band);
    std::printf("# %s at (%.3f, %.3f, %.3f), %.0f nm, reference max depth %d\n", o.scene.c_str(), o.point.x(),
                o.point.y(), o.point.z(), s.wavelengths[band], o.max_depth);
    std::printf("E_d murk %.5g reference %.5g ± %.2g (%.3f); E_u murk %.5g reference %.5g ± %.2g (%.3f)\n",
                probe.e_down[k], ref.e_down.mean[k], ref.e_down.stderr_[k], probe.e_down[k] / ref.e_down.mean[k],
                probe.e_up[k], ref.e_up.mean[k], ref.e_up.stderr_[k], probe.e_up[k] / ref.e_up.mean[k]);
    std::printf("%-22s %11s %11s %11s %11s %11s %9s %7s %9s\n", "from", "murk", "stored", "first", "surface",
                "reference", "s.e.", "ratio", "stored/ms");
    std::vector<float> stored(std::size_t(field.band_stride())), first(stored.size()), t(stored.size()),
        end(stored.size());
    for (std::size_t i = 0; i < from.size(); ++i) {
      const lightfield::RayStop stop = field.trace(o.point, from[i]);
      std::fill(stored.begin(), stored.end(), 0.0f);
      std::fill(first.begin(), first.end(), 0.0f);
      field.add_stored_light(o.point, from[i], stop.t, stored);
      field.add_lamp_veil(o.point, from[i], stop.t, first);
      field.transmittance(o.point, from[i], stop.t, t);
      field.end_radiance(stop, from[i], end);
      const double st = stored[k], fs = first[k], surface = double(t[k]) * double(end[k]);
      const double total = st + fs + surface;
      const double r = ref.radiance[i].mean[k], se = ref.radiance[i].stderr_[k];
      const double left = r - fs - surface;  // what the reference leaves for the stored light
      char name[64];
      std::snprintf(name, sizeof name, "(%+.2f, %+.2f, %+.2f)", from[i].x(), from[i].y(), from[i].z());
      std::printf("%-22s %11.4g %11.4g %11.4g %11.4g %11.4g %9.2g %7.3f %9.3f\n", name, total, st, fs, surface, r, se,
                  r > 0 ? total / r : 0.0, left > 0 ? st / left : 0.0);
    }
    const double e_d = std::abs(probe.e_down[k] / ref.e_down.mean[k] - 1.0);
    const double e_u = std::abs(probe.e_up[k] / ref.e_up.mean[k] - 1.0);
    if (o.check > 0.0 && !(e_d <= o.check && e_u <= o.check)) {
      std::fprintf(stderr, "radiance_at: E_d is %.1f %% and E_u %.1f %% off; %.1f %% is allowed\n", 100.0 * e_d,
                   100.0 * e_u, 100.0 * o.check);
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "radiance_at: %s\n", e.what());
    return 2;
  }
}
