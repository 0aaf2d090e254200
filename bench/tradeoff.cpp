// The speed-accuracy trade (docs/tradeoff.md): DOM settings swept one at a
// time around `default` on the example scenes, each measured against a
// Monte Carlo reference of the same frame; plus the presets, and the
// reference's time to reach default's frame error.
//   build/NAME/bench/tradeoff [--out DIR] [--quick] [--scenes A,B] [--reference-seconds S]
//                             [--probe-paths N] [--bands I,J,K]
// Writes DIR/tradeoff.csv and DIR/tradeoff.md (bench/tradeoff_plot.py draws
// the PNG). References are cached in DIR/cache (they do not depend on the
// DOM or the renderer).
//
// The frame is the renderer's 320 x 240 frame; the reference traces a subset
// of its pixels (a 16 x 12 lattice, plus every 8th pixel on the cable for the
// contrast) in a subset of its bands, so that its noise is small enough to
// measure errors of a few per cent in the time a sweep allows (docs/tradeoff.md).
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "murk/bench/bench_text.h"
#include "murk/bench/frame_comparison.h"
#include "murk/core/base/memory.h"
#include "murk/core/lightfield/light_field.h"
#include "murk/core/reference/light_tracer.h"
#include "murk/core/reference/path_tracer.h"
#include "murk/core/reference/reference_frame.h"
#include "murk/core/render/frame_maker.h"
#include "murk/core/render/peak_blur.h"
#include "murk/core/render/renderer.h"
#include "murk/core/scene/geometry.h"
#include "murk/core/scene/scene_loader.h"
#include "murk/core/scene/yaml_document.h"
#include "murk/core/solver/solver.h"

using namespace murk;
using murk::bench::Clock;
using murk::bench::since;
using murk::bench::split;

namespace {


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
  // Its seabed from photons traced forward (as --forward-seabed), and its
  // frame reference given this many times the budget: a scene whose light
  // reaches the seabed through a thick layer (turbid_plume, docs/tradeoff.md).
  bool forward_seabed = false;
  double reference_scale = 1.0;
};

// The scene text with its solver overrides removed (so presets apply) and,
// if bands > 0, that many bands over 400-600 nm.
std::string variant(const std::string& yaml, int bands) {
  scene::Node n = scene::parse_yaml(yaml, "scene");
  scene::Node solver = scene::Node::map();
  solver.set("quality", scene::Node::scalar("default"));
  n.set("solver", std::move(solver));
  if (bands > 0) {
    scene::Node spectrum = scene::Node::map();
    spectrum.set("start", scene::Node::scalar("400"));
    spectrum.set("stop", scene::Node::scalar("600"));
    spectrum.set("step", scene::Node::scalar(scene::number_text(200.0 / (bands - 1))));
    n.set("spectrum", std::move(spectrum));
  }
  return scene::emit_yaml(n);
}

struct Row {
  std::string scene, sweep, setting;
  double solve_s = 0, render_s = 0, memory_mib = 0;
  bench::Errors err;
};

}  // namespace

int main(int argc, char** argv) {
  murk::base::keep_freed_memory();
  // Render as murk render and the server do: freed frame buffers stay in the
  // heap, so the timings leave out page faults on fresh pages (docs/renderer.md).
  std::string out_dir = "tradeoff_out";
  bool quick = false;
  double reference_seconds = 60.0;
  long long probe_paths = 40000;
  // The seabed reference from photons traced forward from the lamps
  // (reference::forward_downwelling) instead of paths traced back from the
  // points, for every scene (turbid_plume always has it); and the seabed
  // alone, without the frame.
  bool forward_seabed = false, seabed_only = false;
  long long photons = 8000000;
  std::vector<int> ref_bands = {2, 5, 8};  // 440, 500, 560 nm of the example scenes' 11 bands
  std::vector<std::string> only;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool v = i + 1 < argc;
    if (a == "--out" && v) out_dir = argv[++i];
    else if (a == "--quick") quick = true;
    else if (a == "--scenes" && v) only = split(argv[++i]);
    else if (a == "--reference-seconds" && v) reference_seconds = std::atof(argv[++i]);
    else if (a == "--probe-paths" && v) probe_paths = std::atoll(argv[++i]);
    else if (a == "--forward-seabed") forward_seabed = true;
    else if (a == "--photons" && v) photons = std::atoll(argv[++i]);
    else if (a == "--seabed-only") seabed_only = true;
    else if (a == "--bands" && v) {
      ref_bands.clear();
      for (const auto& b : split(argv[++i])) ref_bands.push_back(std::stoi(b));
    } else {
      std::cerr << "usage: tradeoff [--out DIR] [--quick] [--scenes A,B] [--reference-seconds S] "
                   "[--probe-paths N] [--bands I,J,K]\n"
                   "                [--forward-seabed [--photons N]] [--seabed-only]\n";
      return 2;
    }
  }
  std::filesystem::create_directories(out_dir + "/cache");
  std::vector<SceneCase> cases = {
      {"paper_coastal", {0.5, 0.0, 1.5}},
      {"paper_clear_ocean", {0.5, 0.0, 1.5}},
      {"auv_survey", {0.0, 0.0, 2.0}},
      {"shallow_sun", {5.0, 5.0, 1.5}},
      {"turbid_plume", {0.5, 0.0, 1.5}, 0.0, true, 10.0},
  };
  if (!only.empty())
    std::erase_if(cases, [&](const SceneCase& c) { return std::find(only.begin(), only.end(), c.name) == only.end(); });
  // The frame: 320 x 240 pixels, 70 degrees, flat port, looking straight down.
  const render::Camera camera(render::Intrinsics::from_fov(320, 240, 70.0), true);
  const render::CameraMount mount;
  const render::PixelRays rays(camera);
  constexpr int kStep = 20;  // the reference's lattice: every 20th pixel, 16 x 12
  std::vector<Row> rows;
  struct EqualError {
    std::string scene;
    double err_default, ref_s_per_value, dom_solve_s, dom_render_s, s1;
    int values;
  };
  std::vector<EqualError> equal;
  std::vector<std::string> ref_lines;
  for (const auto& sc : cases) {
    const std::string text = read_text(std::string(MURK_SOURCE_DIR) + "/scenes/" + sc.name + ".yaml");
    const std::string base_yaml = variant(text, 0);
    const scene::SceneDesc base = scene::load_scene_string(base_yaml, sc.name);
    render::Pose pose;
    pose.position = sc.position;
    pose.world_from_vehicle = render::attitude_from_ypr(sc.yaw_deg, 0, 0);
    const scene::ObjectSet objects(base);
    int cable = -1;
    for (std::size_t o = 0; o < base.objects.size(); ++o)
      if (cable < 0 && std::holds_alternative<scene::CableDesc>(base.objects[o].shape)) cable = int(o);
    // The pixels: the lattice, then every 8th pixel (both ways) whose central ray ends on the cable.
    const bench::View view{pose, camera, mount};
    bench::Reference ref;
    const std::vector<std::array<int, 2>> pixels =
        bench::reference_pixels(view, objects, cable, kStep, ref.lattice_pixels);
    // E_d on a 3 x 3 grid of seabed points clear of objects.
    const Eigen::Vector3d lo = base.domain.min, size = base.domain.size();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        ref.seabed_points.push_back(bench::clear_seabed_point(objects, lo.x() + size.x() * (0.25 + 0.25 * i),
                                                       lo.y() + size.y() * (0.25 + 0.25 * j), lo.z()));
    const bool forward = forward_seabed || sc.forward_seabed;
    const double budget = reference_seconds * sc.reference_scale;
    std::string key = sc.name + "_" + std::to_string(int(budget)) + "s_" + std::to_string(probe_paths);
    for (int b : ref_bands) key += "_" + std::to_string(b);
    if (forward) key += "_forward" + std::to_string(photons) + "_r10";
    if (seabed_only) key += "_seabed";
    const std::string cache = out_dir + "/cache/" + key + ".bin";
    if (!bench::load_cache(cache, ref)) {
      if (!seabed_only) {
        reference::FrameOptions fo;
        fo.bands = ref_bands;
        fo.pixels = pixels;
        fo.seed = 1;
        ref.frame = bench::budgeted_reference_frame(base, view, fo, budget);
      }
      const auto t0 = Clock::now();
      if (forward) {
        reference::ForwardOptions fw;
        fw.photons = photons;
        // Disks of 10 cm: clear of the objects (clear_seabed_point keeps 15 cm),
        // small against the seabed field's scale of metres (bias ~0.1 %).
        fw.radius_m = 0.1;
        for (const auto& e : reference::forward_downwelling(base, ref.seabed_points, fw)) {
          ref.seabed_e.insert(ref.seabed_e.end(), e.mean.begin(), e.mean.end());
          ref.seabed_se.insert(ref.seabed_se.end(), e.stderr_.begin(), e.stderr_.end());
        }
      } else {
        for (const auto& p : ref.seabed_points) {
          reference::ReferenceOptions po;
          po.paths = probe_paths;
          const auto r = reference::reference_probe(base, p, {}, po);
          ref.seabed_e.insert(ref.seabed_e.end(), r.e_down.mean.begin(), r.e_down.mean.end());
          ref.seabed_se.insert(ref.seabed_se.end(), r.e_down.stderr_.begin(), r.e_down.stderr_.end());
        }
      }
      ref.probe_seconds = since(t0);
      bench::save_cache(cache, ref);
    }
    const double values = double(ref.frame.radiance.size());
    std::fprintf(stderr,
                 "%s: reference %lld paths/pixel x %d pixels x %d bands, relative stderr %.4f (s1 %.2f), %.1f s; "
                 "probes %.1f s; %zu cable pixels\n",
                 sc.name.c_str(), ref.frame.paths_per_pixel, ref.frame.width, ref.frame.bands,
                 ref.frame.relative_stderr(), ref.frame.relative_stderr() * std::sqrt(double(ref.frame.paths_per_pixel)),
                 ref.frame.seconds, ref.probe_seconds,
                 ref.frame.pixels.empty() ? std::size_t(0) : ref.frame.pixels.size() - std::size_t(ref.lattice_pixels));

    {
      char l[256];
      std::snprintf(l, sizeof l, "| %s | %lld | %d x %d | %.2f %% | %.2f | %.0f | %.0f |\n", sc.name.c_str(),
                    ref.frame.paths_per_pixel, ref.frame.width, ref.frame.bands, 100 * ref.frame.relative_stderr(),
                    ref.frame.relative_stderr() * std::sqrt(double(ref.frame.paths_per_pixel)), ref.frame.seconds,
                    ref.probe_seconds);
      ref_lines.push_back(l);
    }
    auto run = [&](const std::string& sweep, const std::string& setting, const std::string& yaml,
                   const std::function<void(solver::SolverSettings&)>& change) {
      const scene::SceneDesc s = scene::load_scene_string(yaml, sc.name);
      solver::SolverSettings st = solver::resolve_settings(s);
      change(st);
      const auto t0 = Clock::now();
      const solver::SolvedVolume v = solver::solve(s, st);
      Row r;
      r.scene = sc.name;
      r.sweep = sweep;
      r.setting = setting;
      r.solve_s = since(t0);
      r.memory_mib = double(v.report.memory_bytes) / (1 << 20);
      const lightfield::LightField field(v);
      // As murk render draws frames: the quality's lattice and the peak blur
      // (its set-up is per volume, so it is not timed).
      const render::PeakBlur blur(v, render::pixels_per_radian(rays));
      const render::RenderOptions options = bench::murk_render_options(s.solver.quality, blur);
      // Timed 15 times, the fastest kept: the first also pays for first
      // touches, and this machine is shared (docs/tradeoff.md).
      render::BandFrame frame;
      r.render_s = 1e30;
      render::RenderTimes split;
      for (int rep = 0; rep < 15; ++rep) {
        render::RenderTimes t;
        const auto t1 = Clock::now();
        frame = render::render_bands(field, pose, rays, mount, options, &t);
        const double took = since(t1);
        if (took < r.render_s) r.render_s = took, split = t;
      }
      if (std::getenv("MURK_TRADEOFF_SPLIT"))
        std::fprintf(stderr, "    render thread ms: surfaces %.1f blur %.1f march %.1f veil %.1f interpolation %.1f\n",
                     1e3 * split.surfaces, 1e3 * split.blur, 1e3 * split.march, 1e3 * split.veil,
                     1e3 * split.interpolation);
      bench::DomValues dom;
      dom.frame = std::move(frame);
      for (const auto& p : ref.seabed_points) {
        const auto pr = field.probe(p, {}, 16);
        dom.seabed.insert(dom.seabed.end(), pr.e_down.begin(), pr.e_down.end());
      }
      r.err = bench::compare(ref, base.wavelengths, dom, s.wavelengths, cable);
      std::fprintf(stderr,
                   "  %-10s %-22s solve %7.2f s  render %6.3f s  frame %6.3f (raw %6.3f, bias %+6.3f)  seabed %6.3f "
                   "(raw %6.3f)  contrast %6.3f (ref %5.3f +- %.3f)\n",
                   sweep.c_str(), setting.c_str(), r.solve_s, r.render_s, r.err.frame, r.err.frame_raw, r.err.frame_bias,
                   r.err.seabed,
                   r.err.seabed_raw, r.err.contrast, r.err.contrast_ref, r.err.contrast_se);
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
      scene::Node n = scene::parse_yaml(base_yaml, "scene");
      scene::Node* sv = n.find("solver");
      if (!sv) sv = &n.set("solver", scene::Node::map());
      sv->set("quality", scene::Node::scalar(q));
      const Row r = run("preset", q, scene::emit_yaml(n), [](solver::SolverSettings&) {});
      if (std::string(q) == "default" && !seabed_only) {
        // Equal error: the reference's own error falls as s1 / sqrt(N).
        const double s1 = ref.frame.relative_stderr() * std::sqrt(double(ref.frame.paths_per_pixel));
        equal.push_back({sc.name, r.err.frame, ref.frame.seconds / (double(ref.frame.paths_per_pixel) * values),
                         r.solve_s, r.render_s, s1, 320 * 240 * base.wavelengths.size()});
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
  csv << "scene,sweep,setting,solve_s,render_320x240_s,memory_MiB,frame_rmse,frame_rmse_raw,frame_bias,seabed_rmse,"
         "seabed_rmse_raw,contrast_error,contrast_ref,contrast_ref_se\n";
  for (const auto& r : rows)
    csv << r.scene << ',' << r.sweep << ',' << r.setting << ',' << r.solve_s << ',' << r.render_s << ','
        << r.memory_mib << ',' << r.err.frame << ',' << r.err.frame_raw << ',' << r.err.frame_bias << ',' << r.err.seabed << ','
        << r.err.seabed_raw << ',' << r.err.contrast << ',' << r.err.contrast_ref << ',' << r.err.contrast_se << '\n';
  std::ofstream md(out_dir + "/tradeoff.md");
  md << "| scene | sweep | setting | solve s | render s (320x240) | memory MiB | frame RMSE | seabed E_d RMSE | "
        "contrast error |\n|---|---|---|---|---|---|---|---|---|\n";
  char line[512];
  auto percent = [](double v) {
    if (!std::isfinite(v)) return std::string("–");
    char b[32];
    std::snprintf(b, sizeof b, "%.1f %%", 100 * v);
    return std::string(b);
  };
  for (const auto& r : rows) {
    std::snprintf(line, sizeof line, "| %s | %s | %s | %.2f | %.3f | %.0f | %s | %s | %s |\n", r.scene.c_str(),
                  r.sweep.c_str(), r.setting.c_str(), r.solve_s, r.render_s, r.memory_mib, percent(r.err.frame).c_str(),
                  percent(r.err.seabed).c_str(), percent(r.err.contrast).c_str());
    md << line;
  }
  md << "\n| scene | reference paths/pixel | pixels x bands | frame relative s.e. | per path | frame s | probes s "
        "|\n|---|---|---|---|---|---|---|\n";
  for (const auto& l : ref_lines) md << l;
  md << "\n| scene | default frame error | reference paths/pixel for it | reference s (320x240, all bands) | DOM solve + "
        "render s | ratio, one frame | ratio per frame, 300 frames |\n|---|---|---|---|---|---|---|\n";
  for (const auto& e : equal) {
    const double n = e.err_default > 0 ? std::pow(e.s1 / e.err_default, 2) : 0.0;
    const double t_ref = n * e.ref_s_per_value * e.values;
    const double one = t_ref / (e.dom_solve_s + e.dom_render_s);
    const double many = t_ref / (e.dom_solve_s / 300.0 + e.dom_render_s);
    std::snprintf(line, sizeof line, "| %s | %.1f %% | %.0f | %.3g | %.2f + %.3f | %.3g | %.3g |\n", e.scene.c_str(),
                  100 * e.err_default, n, t_ref, e.dom_solve_s, e.dom_render_s, one, many);
    md << line;
  }
  std::cout << read_text(out_dir + "/tradeoff.md");
  return 0;
}
