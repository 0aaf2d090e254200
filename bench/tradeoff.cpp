// The speed-accuracy trade (docs/tradeoff.md): DOM settings swept one at a
// time around `default` on the example scenes, each measured against a
// converged Monte Carlo reference of the same frame; plus the presets, and
// the reference's time to reach default's frame error.
//   build/NAME/bench/tradeoff [--paths-per-pixel N] [--out DIR] [--quick]
// Writes DIR/tradeoff.csv and DIR/tradeoff.md (bench/tradeoff_plot.py draws
// the PNG). References are cached in DIR/cache (they do not depend on the
// DOM or the renderer).
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "murk/core/reference/path_tracer.h"
#include "murk/core/reference/reference_frame.h"
#include "murk/core/render/renderer.h"
#include "murk/core/scene/scene_loader.h"
#include "murk/core/solver/light_field.h"
#include "murk/core/solver/solver.h"

using namespace murk;
using Clock = std::chrono::steady_clock;

namespace {

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// One example scene and where its camera looks from (down, over the cable).
struct SceneCase {
  std::string name;
  Eigen::Vector3d position;
  double yaw_deg = 0.0;
};

// The scene text with its solver overrides removed (so presets apply) and,
// if bands > 0, that many bands over 400-600 nm.
std::string variant(const std::string& yaml, int bands) {
  YAML::Node n = YAML::Load(yaml);
  YAML::Node solver;
  solver["quality"] = "default";
  n["solver"] = solver;
  if (bands > 0) {
    YAML::Node spectrum;
    spectrum["start"] = 400;
    spectrum["stop"] = 600;
    spectrum["step"] = 200.0 / (bands - 1);
    n["spectrum"] = spectrum;
  }
  return YAML::Dump(n);
}

struct Reference {
  reference::ReferenceFrame frame;
  std::vector<Eigen::Vector3d> seabed_points;
  std::vector<double> seabed_e;  // E_d per point and band
};

// Cached as raw floats/doubles: the reference depends only on the scene, pose and paths.
bool load_cache(const std::string& path, Reference& r) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  auto& f = r.frame;
  std::size_t nv = 0, ne = 0;
  in.read(reinterpret_cast<char*>(&f.width), sizeof f.width);
  in.read(reinterpret_cast<char*>(&f.height), sizeof f.height);
  in.read(reinterpret_cast<char*>(&f.bands), sizeof f.bands);
  in.read(reinterpret_cast<char*>(&f.paths_per_pixel), sizeof f.paths_per_pixel);
  in.read(reinterpret_cast<char*>(&f.seconds), sizeof f.seconds);
  in.read(reinterpret_cast<char*>(&nv), sizeof nv);
  f.radiance.resize(nv);
  f.stderr_.resize(nv);
  f.object.resize(nv / std::size_t(std::max(1, f.bands)));
  in.read(reinterpret_cast<char*>(f.radiance.data()), std::streamsize(nv * sizeof(float)));
  in.read(reinterpret_cast<char*>(f.stderr_.data()), std::streamsize(nv * sizeof(float)));
  in.read(reinterpret_cast<char*>(f.object.data()), std::streamsize(f.object.size() * sizeof(int)));
  in.read(reinterpret_cast<char*>(&ne), sizeof ne);
  r.seabed_e.resize(ne);
  in.read(reinterpret_cast<char*>(r.seabed_e.data()), std::streamsize(ne * sizeof(double)));
  return bool(in);
}

void save_cache(const std::string& path, const Reference& r) {
  std::ofstream out(path, std::ios::binary);
  const auto& f = r.frame;
  const std::size_t nv = f.radiance.size(), ne = r.seabed_e.size();
  out.write(reinterpret_cast<const char*>(&f.width), sizeof f.width);
  out.write(reinterpret_cast<const char*>(&f.height), sizeof f.height);
  out.write(reinterpret_cast<const char*>(&f.bands), sizeof f.bands);
  out.write(reinterpret_cast<const char*>(&f.paths_per_pixel), sizeof f.paths_per_pixel);
  out.write(reinterpret_cast<const char*>(&f.seconds), sizeof f.seconds);
  out.write(reinterpret_cast<const char*>(&nv), sizeof nv);
  out.write(reinterpret_cast<const char*>(f.radiance.data()), std::streamsize(nv * sizeof(float)));
  out.write(reinterpret_cast<const char*>(f.stderr_.data()), std::streamsize(nv * sizeof(float)));
  out.write(reinterpret_cast<const char*>(f.object.data()), std::streamsize(f.object.size() * sizeof(int)));
  out.write(reinterpret_cast<const char*>(&ne), sizeof ne);
  out.write(reinterpret_cast<const char*>(r.seabed_e.data()), std::streamsize(ne * sizeof(double)));
}

// A band quantity (band-integrated, like radiance per band) moved onto other
// bands: per nm at the centres, linear in wavelength, times the new widths.
std::vector<double> rebin(const spectral::Wavelengths& from, const std::vector<double>& v,
                          const spectral::Wavelengths& to) {
  std::vector<double> out(static_cast<std::size_t>(to.size()));
  for (int k = 0; k < to.size(); ++k) {
    const double x = to[k];
    int i = 0;
    while (i + 2 < from.size() && from[i + 1] < x) ++i;
    const double d0 = v[std::size_t(i)] / from.width(i);
    double d = d0;
    if (from.size() > 1) {
      const double d1 = v[std::size_t(i + 1)] / from.width(i + 1);
      const double f = std::clamp((x - from[i]) / (from[i + 1] - from[i]), 0.0, 1.0);
      d = d0 + f * (d1 - d0);
    }
    out[std::size_t(k)] = d * to.width(k);
  }
  return out;
}

struct Errors {
  double frame = 0.0, frame_raw = 0.0, seabed = 0.0, contrast = 0.0, contrast_ref = 0.0;
};

// Frame RMSE: RMS over pixels and bands of (DOM - reference), over the RMS
// reference radiance, less the reference's own variance (an unbiased estimate
// of the squared error against the exact frame).
Errors compare(const Reference& ref, const spectral::Wavelengths& ref_wl, const render::BandFrame& dom,
               const spectral::Wavelengths& dom_wl, const std::vector<double>& dom_seabed, int cable) {
  Errors e;
  const auto& f = ref.frame;
  const std::size_t px = std::size_t(f.width) * f.height, nb = std::size_t(f.bands);
  double d2 = 0, s2 = 0, l2 = 0;
  double cable_sum[2] = {0, 0}, bed_sum[2] = {0, 0};
  int cable_n = 0, bed_n = 0;
  std::vector<double> l(static_cast<std::size_t>(dom.bands));
  for (std::size_t i = 0; i < px; ++i) {
    for (std::size_t k = 0; k < l.size(); ++k) l[k] = dom.radiance[i * l.size() + k];
    const auto lr = rebin(dom_wl, l, ref_wl);
    double sd = 0, sr = 0;
    for (std::size_t k = 0; k < nb; ++k) {
      const double r = f.radiance[i * nb + k];
      d2 += (lr[k] - r) * (lr[k] - r);
      s2 += double(f.stderr_[i * nb + k]) * double(f.stderr_[i * nb + k]);
      l2 += r * r;
      sd += lr[k];
      sr += r;
    }
    if (f.object[i] == cable) {
      cable_sum[0] += sd, cable_sum[1] += sr, ++cable_n;
    } else if (f.object[i] < 0) {
      bed_sum[0] += sd, bed_sum[1] += sr, ++bed_n;
    }
  }
  e.frame_raw = std::sqrt(d2 / l2);
  e.frame = std::sqrt(std::max(0.0, d2 - s2) / l2);
  // Cable-to-seabed contrast (band sums): 1 - L_cable / L_seabed, what a tracker sees.
  if (cable_n > 0 && bed_n > 0) {
    const double c_dom = 1.0 - (cable_sum[0] / cable_n) / (bed_sum[0] / bed_n);
    const double c_ref = 1.0 - (cable_sum[1] / cable_n) / (bed_sum[1] / bed_n);
    e.contrast_ref = c_ref;
    e.contrast = std::abs(c_dom - c_ref) / std::abs(c_ref);
  }
  // Seabed irradiance RMSE over the points and bands, relative to the RMS reference.
  double q2 = 0, r2 = 0;
  const std::size_t points = ref.seabed_e.size() / nb;
  const std::size_t dnb = std::size_t(dom.bands);
  for (std::size_t p = 0; p < points; ++p) {
    const std::vector<double> v(dom_seabed.begin() + std::ptrdiff_t(p * dnb),
                                dom_seabed.begin() + std::ptrdiff_t((p + 1) * dnb));
    const auto vr = rebin(dom_wl, v, ref_wl);
    for (std::size_t k = 0; k < nb; ++k) {
      const double r = ref.seabed_e[p * nb + k];
      q2 += (vr[k] - r) * (vr[k] - r);
      r2 += r * r;
    }
  }
  e.seabed = r2 > 0 ? std::sqrt(q2 / r2) : 0.0;
  return e;
}

struct Row {
  std::string scene, sweep, setting;
  double solve_s = 0, render_s = 0, memory_mib = 0;
  Errors err;
};

}  // namespace

int main(int argc, char** argv) {
  int paths = 512;
  std::string out_dir = "tradeoff_out";
  bool quick = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--paths-per-pixel" && i + 1 < argc) paths = std::atoi(argv[++i]);
    else if (a == "--out" && i + 1 < argc) out_dir = argv[++i];
    else if (a == "--quick") quick = true;
    else {
      std::cerr << "usage: tradeoff [--paths-per-pixel N] [--out DIR] [--quick]\n";
      return 2;
    }
  }
  std::filesystem::create_directories(out_dir + "/cache");
  const std::vector<SceneCase> cases = {
      {"paper_coastal", {0.5, 0.0, 1.5}},
      {"paper_clear_ocean", {0.5, 0.0, 1.5}},
      {"auv_survey", {0.0, 0.0, 2.0}},
      {"shallow_sun", {5.0, 5.0, 1.5}},
      {"turbid_plume", {0.5, 0.0, 1.5}},
  };
  // The frame: 32 x 24 pixels, 70 degrees, flat port, looking straight down.
  const render::Camera camera(render::Intrinsics::from_fov(32, 24, 70.0), true);
  const render::Camera big(render::Intrinsics::from_fov(320, 240, 70.0), true);
  const render::CameraMount mount;
  std::vector<Row> rows;
  struct EqualError {
    std::string scene;
    double err_default, ref_s, dom_solve_s, dom_render_s, s1;
  };
  std::vector<EqualError> equal;
  for (const auto& sc : cases) {
    const std::string text = read_text(std::string(MURK_SOURCE_DIR) + "/scenes/" + sc.name + ".yaml");
    const std::string base_yaml = variant(text, 0);
    const scene::SceneDesc base = scene::load_scene_string(base_yaml, sc.name);
    render::Pose pose;
    pose.position = sc.position;
    pose.world_from_vehicle = render::attitude_from_ypr(sc.yaw_deg, 0, 0);
    int cable = -1;
    for (std::size_t o = 0; o < base.objects.size(); ++o)
      if (cable < 0 && std::holds_alternative<scene::CableDesc>(base.objects[o].shape)) cable = int(o);
    // The reference: the frame, and E_d on a 3 x 3 grid of seabed points.
    Reference ref;
    const Eigen::Vector3d lo = base.domain.min, size = base.domain.size();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        ref.seabed_points.emplace_back(lo.x() + size.x() * (0.25 + 0.25 * i), lo.y() + size.y() * (0.25 + 0.25 * j),
                                       lo.z() + 0.02);
    const std::string cache = out_dir + "/cache/" + sc.name + "_" + std::to_string(paths) + ".bin";
    if (!load_cache(cache, ref)) {
      reference::FrameOptions fo;
      fo.paths_per_pixel = paths;
      ref.frame = reference::reference_frame(base, pose, camera, mount, fo);
      for (const auto& p : ref.seabed_points) {
        reference::ReferenceOptions po;
        po.paths = 20000;
        const auto r = reference::reference_probe(base, p, {}, po);
        ref.seabed_e.insert(ref.seabed_e.end(), r.e_down.mean.begin(), r.e_down.mean.end());
      }
      save_cache(cache, ref);
    }
    std::fprintf(stderr, "%s: reference %lld paths/pixel, relative stderr %.3f, %.1f s\n", sc.name.c_str(),
                 ref.frame.paths_per_pixel, ref.frame.relative_stderr(), ref.frame.seconds);

    auto run = [&](const std::string& sweep, const std::string& setting, const std::string& yaml,
                   const std::function<void(solver::SolverSettings&)>& change) {
      const scene::SceneDesc s = scene::load_scene_string(yaml, sc.name);
      solver::SolverSettings st = solver::resolve_settings(s);
      change(st);
      const auto t0 = Clock::now();
      const solver::SolvedVolume v = solver::solve(s, yaml, st);
      Row r;
      r.scene = sc.name;
      r.sweep = sweep;
      r.setting = setting;
      r.solve_s = since(t0);
      r.memory_mib = double(v.report.memory_bytes) / (1 << 20);
      solver::LightField field(v);
      const auto frame = render::render_bands(field, pose, camera, mount);
      const auto t1 = Clock::now();
      render::render_bands(field, pose, big, mount);
      r.render_s = since(t1);
      std::vector<double> seabed;
      for (const auto& p : ref.seabed_points) {
        const auto pr = field.probe(p, {}, 16);
        seabed.insert(seabed.end(), pr.e_down.begin(), pr.e_down.end());
      }
      r.err = compare(ref, base.wavelengths, frame, s.wavelengths, seabed, cable);
      std::fprintf(stderr, "  %-10s %-22s solve %7.2f s  render %6.3f s  frame %6.3f  seabed %6.3f  contrast %6.3f\n",
                   sweep.c_str(), setting.c_str(), r.solve_s, r.render_s, r.err.frame, r.err.seabed, r.err.contrast);
      rows.push_back(r);
      return r;
    };
    auto longest = [&](int n) {
      return [n, size](solver::SolverSettings& st) {
        for (int a = 0; a < 3; ++a) st.grid[a] = std::max(1, int(std::lround(n * size[a] / size.maxCoeff())));
      };
    };
    // The presets, then one setting at a time around default.
    for (const char* q : {"fast", "default", "high"}) {
      YAML::Node n = YAML::Load(base_yaml);
      n["solver"]["quality"] = q;
      const Row r = run("preset", q, YAML::Dump(n), [](solver::SolverSettings&) {});
      if (std::string(q) == "default") {
        // Equal error: the reference's own error falls as s1 / sqrt(N).
        const double s1 = ref.frame.relative_stderr() * std::sqrt(double(ref.frame.paths_per_pixel));
        equal.push_back({sc.name, r.err.frame, ref.frame.seconds / double(ref.frame.paths_per_pixel), r.solve_s,
                         0.0, s1});
        // DOM render time of the same small frame.
        const scene::SceneDesc s = scene::load_scene_string(YAML::Dump(n), sc.name);
        const solver::SolvedVolume v = solver::solve(s, YAML::Dump(n), solver::resolve_settings(s));
        solver::LightField field(v);
        const auto t1 = Clock::now();
        render::render_bands(field, pose, camera, mount);
        equal.back().dom_render_s = since(t1);
      }
    }
    if (quick) continue;
    for (int n : {10, 16, 32, 48, 64}) run("grid", std::to_string(n) + " (longest axis)", base_yaml, longest(n));
    for (int sn : {4, 6, 12, 16})
      run("quadrature", "S" + std::to_string(sn), base_yaml, [sn](solver::SolverSettings& st) { st.sn_order = sn; });
    for (auto [p, a] : {std::pair{4, 8}, std::pair{8, 16}, std::pair{12, 24}})
      run("quadrature", "product " + std::to_string(p) + "x" + std::to_string(a), base_yaml,
          [p, a](solver::SolverSettings& st) {
            st.quadrature = scene::QuadratureKind::product;
            st.polar = p;
            st.azimuthal = a;
          });
    for (int l : {1, 3, 7})
      run("sh_order", "SH " + std::to_string(l), base_yaml, [l](solver::SolverSettings& st) { st.sh_order = l; });
    for (double t : {1e-2, 1e-3, 1e-5})
      run("tolerance", [t] { char b[16]; std::snprintf(b, sizeof b, "%.0e", t); return std::string(b); }(), base_yaml,
          [t](solver::SolverSettings& st) { st.tolerance = t; });
    run("delta_m", "off", base_yaml, [](solver::SolverSettings& st) { st.delta_m = false; });
    for (int b : {3, 6, 21}) run("bands", std::to_string(b) + " bands", variant(text, b), [](solver::SolverSettings&) {});
  }

  // CSV, Markdown.
  std::ofstream csv(out_dir + "/tradeoff.csv");
  csv << "scene,sweep,setting,solve_s,render_320x240_s,memory_MiB,frame_rmse,frame_rmse_raw,seabed_rmse,contrast_error,"
         "contrast_ref\n";
  for (const auto& r : rows)
    csv << r.scene << ',' << r.sweep << ',' << r.setting << ',' << r.solve_s << ',' << r.render_s << ','
        << r.memory_mib << ',' << r.err.frame << ',' << r.err.frame_raw << ',' << r.err.seabed << ',' << r.err.contrast
        << ',' << r.err.contrast_ref << '\n';
  std::ofstream md(out_dir + "/tradeoff.md");
  md << "| scene | sweep | setting | solve s | render s (320x240) | memory MiB | frame RMSE | seabed E_d RMSE | "
        "contrast error |\n|---|---|---|---|---|---|---|---|---|\n";
  char line[512];
  for (const auto& r : rows) {
    std::snprintf(line, sizeof line, "| %s | %s | %s | %.2f | %.3f | %.0f | %.1f %% | %.1f %% | %.1f %% |\n",
                  r.scene.c_str(), r.sweep.c_str(), r.setting.c_str(), r.solve_s, r.render_s, r.memory_mib,
                  100 * r.err.frame, 100 * r.err.seabed, 100 * r.err.contrast);
    md << line;
  }
  md << "\n| scene | default frame error | reference paths/pixel for it | reference s | DOM solve + render s | "
        "ratio, one frame | ratio per frame, 300 frames |\n|---|---|---|---|---|---|---|\n";
  for (const auto& e : equal) {
    const double n = e.err_default > 0 ? std::pow(e.s1 / e.err_default, 2) : 0.0;
    const double t_ref = n * e.ref_s;
    const double one = t_ref / (e.dom_solve_s + e.dom_render_s);
    const double many = t_ref / (e.dom_solve_s / 300.0 + e.dom_render_s);
    std::snprintf(line, sizeof line, "| %s | %.1f %% | %.0f | %.2f | %.2f + %.4f | %.1f | %.0f |\n", e.scene.c_str(),
                  100 * e.err_default, n, t_ref, e.dom_solve_s, e.dom_render_s, one, many);
    md << line;
  }
  std::cout << read_text(out_dir + "/tradeoff.md");
  return 0;
}
