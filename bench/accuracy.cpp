// accuracy: the seeded random-scene campaign (docs/validation.md). Each seed
// draws a scene (bench/random_scene.h) across the ranges a user's scene may
// take; murk's DOM at each preset is measured against the Monte Carlo
// reference of the same frame, seabed and mid-water probe, the errors
// corrected for the reference's own noise.
//   accuracy [--seeds FIRST-LAST] [--quality fast,default,high] [--solver "KEY: VALUE, ..."]
//            [--reference-seconds S | --reference-paths N] [--retry-seconds S2] [--probe-paths N]
//            [--out DIR] [--check FRAME,IRRADIANCE] [--print]
// --retry-seconds: a frame reference noisier than the limit at S seconds is traced again, for
// up to S2, when its noise predicts it will come under the limit within S2 (the same
// estimator, more paths; retrace_noisy_frame), so that scenes where paths rarely find the light
// are judged rather than left out.
// --print: the seeds' scene texts (to reproduce one with murk solve / reference).
// Every scene is measured; a frame, seabed or probe whose reference's relative standard error is
// above 5 % does not judge the DOM (its error is NaN in the CSV, left out of the summary).
// MURK_ACCURACY_PIXELS=1 prints each lattice pixel's DOM / reference ratio (where a frame errs),
// then the cable's pixels;
// MURK_ACCURACY_WINDOW=x0,y0,x1,y1,step takes the reference at that window's pixels instead (not
// cached), and prints each one's values: a profile across a lamp's glow, say.
// MURK_ACCURACY_PROBES=1 prints each seabed and probe value beside its reference.
// --solver: overrides beside each preset (refinement studies). References are
// cached in DIR/cache: they depend only on the scene (the frame's on its budget,
// the points' on --probe-paths).
// --check: exit 1 when a scene's frame or irradiance error is above the given
// limits (relative), for the fast subset in the test command.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "murk/bench/bench_text.h"
#include "murk/bench/frame_comparison.h"
#include "murk/bench/random_scene.h"
#include "murk/core/base/memory.h"
#include "murk/core/lightfield/error_estimate.h"
#include "murk/core/lightfield/light_field.h"
#include "murk/core/reference/path_tracer.h"
#include "murk/core/render/frame_maker.h"
#include "murk/core/render/peak_blur.h"
#include "murk/core/scene/scene_loader.h"

using namespace murk;
using murk::bench::Clock;
using murk::bench::since;
using murk::bench::split;

namespace {



struct Options {
  std::uint64_t first = 1, last = 10;
  std::vector<std::string> qualities = {"fast", "default", "high"};
  std::string overrides;
  double reference_seconds = 8.0;
  double retry_seconds = 0.0;  // the most a frame reference too noisy at reference_seconds may take again
  int reference_paths = 0;  // > 0: this many paths per pixel, not a time budget (the same on every machine)
  long long probe_paths = 400000;
  std::string out_dir = "accuracy_out";
  double check_frame = 0.0, check_irradiance = 0.0;
  bool print_scenes = false;  // --print: write each seed's scene text and stop
  // A reference noisier than this (relative standard error of a frame, or of
  // a scene's seabed or probe values) does not judge the DOM on that quantity.
  double max_reference_stderr = 0.05;
};

constexpr int kReferenceBand = 1;  // 500 nm, the middle of the scene's three bands
constexpr int kStep = 20;          // the reference's lattice: every 20th pixel, 16 x 12

// The frame's reference and the points' (seabed and probe irradiances) are
// cached apart, so that more probe paths do not retrace the frame.
std::string cache_stem(const bench::RandomScene& rs, const Options& o) {
  return o.out_dir + "/cache/random_v2_" + std::to_string(rs.seed) + "_" +
         (o.reference_paths > 0 ? std::to_string(o.reference_paths) + "paths"
                                : std::to_string(int(o.reference_seconds)) + "s");
}

void trace_frame(const bench::RandomScene& rs, const scene::SceneDesc& s, const scene::ObjectSet& objects,
                 const Options& o, bench::Reference& ref) {
  reference::FrameOptions fo;
  fo.bands = {kReferenceBand};
  fo.pixels = bench::reference_pixels(rs.view, objects, 0, kStep, ref.lattice_pixels);
  if (const char* w = std::getenv("MURK_ACCURACY_WINDOW")) {  // x0,y0,x1,y1,step: diagnostics, not cached
    int x0, y0, x1, y1, st;
    if (std::sscanf(w, "%d,%d,%d,%d,%d", &x0, &y0, &x1, &y1, &st) == 5) {
      fo.pixels.clear();
      for (int y = y0; y <= y1; y += st)
        for (int x = x0; x <= x1; x += st) fo.pixels.push_back({x, y});
      ref.lattice_pixels = int(fo.pixels.size());
    }
  }
  fo.seed = 1;
  if (o.reference_paths > 0) {
    fo.paths_per_pixel = o.reference_paths;
    ref.frame = reference::reference_frame(s, rs.view.pose, rs.view.camera, rs.view.mount, fo);
  } else {
    ref.frame = bench::budgeted_reference_frame(s, rs.view, fo, o.reference_seconds);
  }
}

void trace_points(const scene::SceneDesc& s, const Options& o, bench::Reference& ref) {
  const auto t0 = Clock::now();
  reference::ReferenceOptions po;
  po.paths = o.probe_paths;
  for (const auto& p : ref.seabed_points) {
    const auto r = reference::reference_probe(s, p, {}, po);
    ref.seabed_e.insert(ref.seabed_e.end(), r.e_down.mean.begin(), r.e_down.mean.end());
    ref.seabed_se.insert(ref.seabed_se.end(), r.e_down.stderr_.begin(), r.e_down.stderr_.end());
  }
  for (const auto& p : ref.probe_points) {
    const auto r = reference::reference_probe(s, p, {}, po);
    for (const auto* e : {&r.e_down, &r.e_up}) {
      ref.probe_e.insert(ref.probe_e.end(), e->mean.begin(), e->mean.end());
      ref.probe_se.insert(ref.probe_se.end(), e->stderr_.begin(), e->stderr_.end());
    }
  }
  ref.probe_seconds = since(t0);
}

// A frame reference noisier than the limit is traced again, first for the
// budget its noise says brings it to 0.9 of the limit (noise falls as the
// square root of the paths; the budget in doublings of the first), then for
// twice that while still too noisy (rare bright paths make a reference's
// noise heavy-tailed), up to --retry-seconds. One whose noise predicts more
// than that is not traced again (the time would be spent on a frame that
// stays left out); a reference still too noisy leaves its frame out.
void retrace_noisy_frame(const bench::RandomScene& rs, const scene::SceneDesc& s, const scene::ObjectSet& objects,
                         const Options& o, bench::Reference& ref) {
  const double first_se = ref.frame.relative_stderr();
  if (!(first_se > o.max_reference_stderr)) return;
  const double needed = o.reference_seconds * std::pow(first_se / (0.9 * o.max_reference_stderr), 2.0);
  double budget = o.reference_seconds;
  while (budget < needed) budget *= 2.0;
  for (; budget <= o.retry_seconds && ref.frame.relative_stderr() > o.max_reference_stderr; budget *= 2.0) {
    Options longer = o;
    longer.reference_seconds = budget;
    const std::string cache = cache_stem(rs, longer) + ".bin";
    bench::Reference again;
    if (!bench::load_cache(cache, again)) {
      std::fprintf(stderr, "seed %llu: reference s.e. %.3f; tracing it again for %g s\n",
                   static_cast<unsigned long long>(rs.seed), ref.frame.relative_stderr(), budget);
      trace_frame(rs, s, objects, longer, again);
      bench::save_cache(cache, again);
    }
    ref.frame = std::move(again.frame);
    ref.lattice_pixels = again.lattice_pixels;
    ref.frame_budget_s = budget;
  }
}

bench::Reference make_reference(const bench::RandomScene& rs, const scene::SceneDesc& s, const Options& o) {
  bench::Reference ref;
  const bool window = std::getenv("MURK_ACCURACY_WINDOW") != nullptr;
  const std::string frame_cache = cache_stem(rs, o) + ".bin";
  const std::string points_cache = cache_stem(rs, o) + "_points_" + std::to_string(o.probe_paths) + ".bin";
  const bool have_frame = !window && bench::load_cache(frame_cache, ref);
  ref.seabed_points.clear();
  ref.probe_points.clear();
  for (auto* v : {&ref.seabed_e, &ref.seabed_se, &ref.probe_e, &ref.probe_se}) v->clear();
  const scene::ObjectSet objects(s);
  const Eigen::Vector3d lo = s.domain.min, size = s.domain.size();
  const double cx = rs.view.pose.position.x(), cy = rs.view.pose.position.y();
  // E_d on the seabed under the camera and 1 m to either side (within the domain).
  for (double dx : {-1.0, 0.0, 1.0})
    ref.seabed_points.push_back(bench::clear_seabed_point(
        objects, std::clamp(cx + dx, lo.x() + 0.05 * size.x(), lo.x() + 0.95 * size.x()), cy + 0.4, lo.z()));
  ref.probe_points.push_back(rs.probe_point);
  if (!have_frame) trace_frame(rs, s, objects, o, ref);
  if (!bench::load_points_cache(points_cache, ref)) {
    trace_points(s, o, ref);
    bench::save_points_cache(points_cache, ref);
  }
  if (!have_frame && !window) bench::save_cache(frame_cache, ref);
  ref.frame_budget_s = o.reference_paths > 0 ? ref.frame.seconds : o.reference_seconds;
  if (!window && o.reference_paths == 0) retrace_noisy_frame(rs, s, objects, o, ref);
  return ref;
}

struct Row {
  std::uint64_t seed = 0;
  std::string quality, summary, settings;
  double solve_s = 0.0, render_s = 0.0, reference_stderr = 0.0, reference_s = 0.0;
  bench::Errors err;
  lightfield::ErrorEstimate estimate;  // the solve's own error estimate, over the domain
  lightfield::ErrorEstimate local;     // the same at the points the reference measures
};

Row measure(const bench::RandomScene& rs, const std::string& quality, const bench::Reference& ref,
            const scene::SceneDesc& base, const Options& o) {
  std::string yaml = rs.yaml;
  yaml.replace(yaml.rfind("solver:"), std::string::npos,
               "solver: {quality: " + quality + (o.overrides.empty() ? "" : ", " + o.overrides) + "}\n");
  const scene::SceneDesc s = scene::load_scene_string(yaml, "random");
  const solver::SolverSettings st = solver::resolve_settings(s);
  Row r;
  r.seed = rs.seed;
  r.quality = quality;
  r.summary = rs.summary;
  const auto t0 = Clock::now();
  const solver::SolvedVolume v = solver::solve(s, st);
  r.solve_s = since(t0);
  r.estimate = lightfield::estimate_error(v);
  r.local = lightfield::estimate_error(v, ref.seabed_points, ref.probe_points);
  std::ostringstream set;
  set << st.grid[0] << "x" << st.grid[1] << "x" << st.grid[2] << " " << v.quadrature << " SH" << st.sh_order;
  r.settings = set.str();
  // The field's own set-up (the seabed's per-point lamp light) counts as rendering.
  const auto t_render = Clock::now();
  const lightfield::LightField field(v);
  const render::PixelRays rays(rs.view.camera);
  const render::PeakBlur blur(v, render::pixels_per_radian(rays));
  const render::RenderOptions options = bench::murk_render_options(s.solver.quality, blur);
  bench::DomValues dom;
  dom.frame = render::render_bands(field, rs.view.pose, rays, rs.view.mount, options, nullptr);
  r.render_s = since(t_render);
  for (const auto& p : ref.seabed_points) {
    const auto pr = field.probe(p, {});
    dom.seabed.insert(dom.seabed.end(), pr.e_down.begin(), pr.e_down.end());
  }
  for (const auto& p : ref.probe_points) {
    const auto pr = field.probe(p, {});
    dom.probe.insert(dom.probe.end(), pr.e_down.begin(), pr.e_down.end());
    dom.probe.insert(dom.probe.end(), pr.e_up.begin(), pr.e_up.end());
  }
  r.err = bench::compare(ref, base.wavelengths, dom, s.wavelengths, 0);
  if (std::getenv("MURK_ACCURACY_PIXELS")) {
    // Each lattice pixel: DOM / reference at the reference's band, and the reference's relative error.
    for (int i = 0; i < ref.lattice_pixels; ++i) {
      const auto [x, y] = ref.frame.pixels[std::size_t(i)];
      const double d = dom.frame.radiance[(std::size_t(y) * std::size_t(dom.frame.width) + std::size_t(x)) *
                                              std::size_t(dom.frame.bands) + kReferenceBand];
      const double rv = ref.frame.radiance[std::size_t(i)];
      std::fprintf(stderr, "%s%5.2f%s", i % 16 ? " " : "    ", rv > 0 ? d / rv : 0.0, i % 16 == 15 ? "\n" : "");
      if (std::getenv("MURK_ACCURACY_WINDOW"))
        std::fprintf(stderr, "  px %d,%d dom %.4g ref %.4g se %.3g\n", x, y, d, rv,
                     double(ref.frame.stderr_[std::size_t(i)]) / std::max(rv, 1e-30));
    }
    // Then the pixels on the cable, which the lattice mostly misses.
    for (std::size_t i = std::size_t(ref.lattice_pixels); i < ref.frame.pixels.size(); ++i) {
      const auto [x, y] = ref.frame.pixels[i];
      const double d = dom.frame.radiance[(std::size_t(y) * std::size_t(dom.frame.width) + std::size_t(x)) *
                                              std::size_t(dom.frame.bands) + kReferenceBand];
      const double rv = ref.frame.radiance[i];
      std::fprintf(stderr, "  cable px %d,%d dom %.4g ref %.4g ratio %.3f se %.3g\n", x, y, d, rv,
                   rv > 0 ? d / rv : 0.0, double(ref.frame.stderr_[i]) / std::max(rv, 1e-30));
    }
  }
  if (std::getenv("MURK_ACCURACY_PROBES")) {
    // Each probe value (E_d then E_u per probe, every band): DOM, reference and its standard error.
    for (std::size_t i = 0; i < std::min(dom.probe.size(), ref.probe_e.size()); ++i)
      std::fprintf(stderr, "  probe[%zu] dom %.4g ref %.4g se %.3g\n", i, dom.probe[i], double(ref.probe_e[i]),
                   double(ref.probe_se[i]));
    for (std::size_t i = 0; i < std::min(dom.seabed.size(), ref.seabed_e.size()); ++i) {
      const Eigen::Vector3d& at = ref.seabed_points[i / std::size_t(base.wavelengths.size())];
      std::fprintf(stderr, "  seabed[%zu] at %.3f %.3f dom %.4g ref %.4g se %.3g\n", i, at.x(), at.y(), dom.seabed[i],
                   double(ref.seabed_e[i]), double(ref.seabed_se[i]));
    }
  }
  r.reference_stderr = ref.frame.relative_stderr();
  r.reference_s = ref.frame_budget_s;
  return r;
}

double percentile(std::vector<double> v, double p) {
  std::erase_if(v, [](double x) { return !std::isfinite(x); });
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double i = p * double(v.size() - 1);
  const std::size_t lo = std::size_t(std::floor(i)), hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (i - double(lo)) * (v[hi] - v[lo]);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool v = i + 1 < argc;
    if (a == "--seeds" && v) {
      const std::string s = argv[++i];
      const auto dash = s.find('-');
      o.first = std::stoull(s.substr(0, dash));
      o.last = dash == std::string::npos ? o.first : std::stoull(s.substr(dash + 1));
    } else if (a == "--quality" && v) o.qualities = split(argv[++i]);
    else if (a == "--solver" && v) o.overrides = argv[++i];
    else if (a == "--reference-seconds" && v) o.reference_seconds = std::atof(argv[++i]);
    else if (a == "--retry-seconds" && v) o.retry_seconds = std::atof(argv[++i]);
    else if (a == "--probe-paths" && v) o.probe_paths = std::atoll(argv[++i]);
    else if (a == "--reference-paths" && v) o.reference_paths = std::atoi(argv[++i]);
    else if (a == "--out" && v) o.out_dir = argv[++i];
    else if (a == "--print") o.print_scenes = true;
    else if (a == "--check" && v) {
      const auto l = split(argv[++i]);
      o.check_frame = std::stod(l.at(0));
      o.check_irradiance = std::stod(l.at(l.size() > 1 ? 1 : 0));
    } else {
      std::cerr << "usage: accuracy [--seeds FIRST-LAST] [--quality fast,default,high] [--solver \"K: V\"]\n"
                   "                [--reference-seconds S | --reference-paths N] [--retry-seconds S2]\n"
                   "                [--probe-paths N] [--out DIR] [--check FRAME,IRR] [--print]\n";
      std::exit(2);
    }
  }
  if (!(o.reference_seconds > 0.0)) {
    std::cerr << "accuracy: --reference-seconds must be positive\n";
    std::exit(2);
  }
  return o;
}

void write_summary(const std::vector<Row>& rows, const Options& o, std::ostream& md) {
  md << "| preset | scenes | quantity | median | 95th percentile | worst | worst seed |\n|---|---|---|---|---|---|---|\n";
  for (const auto& q : o.qualities) {
    for (const char* what : {"frame", "seabed E_d", "probe E_d, E_u"}) {
      std::vector<double> v;
      double worst = -1.0;
      std::uint64_t worst_seed = 0;
      for (const auto& r : rows) {
        if (r.quality != q) continue;
        const double e = what[0] == 'f' ? r.err.frame : what[0] == 's' ? r.err.seabed : r.err.probe;
        if (!std::isfinite(e)) continue;  // a noisy reference: not judged
        v.push_back(e);
        if (e > worst) worst = e, worst_seed = r.seed;
      }
      char line[256];
      if (v.empty()) {
        std::snprintf(line, sizeof line, "| %s | 0 | %s | | | | |\n", q.c_str(), what);
        md << line;
        continue;
      }
      std::snprintf(line, sizeof line, "| %s | %zu | %s | %.1f %% | %.1f %% | %.1f %% | %llu |\n", q.c_str(), v.size(),
                    what, 100 * percentile(v, 0.5), 100 * percentile(v, 0.95), 100 * worst,
                    static_cast<unsigned long long>(worst_seed));
      md << line;
    }
  }
}

// A quantity whose reference is noisier than the limit does not judge the
// DOM: its error becomes NaN (the raw error stays), and the scene is listed.
bool leave_out_noisy(double reference_se, double limit, double& error) {
  if (reference_se <= limit) return false;
  error = std::numeric_limits<double>::quiet_NaN();
  return true;
}

int run(const Options& o) {
  std::filesystem::create_directories(o.out_dir + "/cache");
  std::vector<Row> rows;
  std::vector<std::uint64_t> left_out[3];  // frame, seabed, probe
  bool failed = false;
  for (std::uint64_t seed = o.first; seed <= o.last; ++seed) {
    const bench::RandomScene rs = bench::random_scene(seed, "default");
    if (o.print_scenes) {
      std::cout << "# seed " << seed << ": " << rs.summary << "\n" << rs.yaml << "---\n";
      continue;
    }
    const scene::SceneDesc base = scene::load_scene_string(rs.yaml, "random");
    const bench::Reference ref = make_reference(rs, base, o);
    std::fprintf(stderr, "seed %llu: %s; reference s.e. %.3f\n", static_cast<unsigned long long>(seed),
                 rs.summary.c_str(), ref.frame.relative_stderr());
    bool noisy[3] = {false, false, false};
    for (const auto& q : o.qualities) {
      Row r = measure(rs, q, ref, base, o);
      noisy[0] = leave_out_noisy(ref.frame.relative_stderr(), o.max_reference_stderr, r.err.frame);
      noisy[1] = leave_out_noisy(r.err.seabed_se, o.max_reference_stderr, r.err.seabed);
      noisy[2] = leave_out_noisy(r.err.probe_se, o.max_reference_stderr, r.err.probe);
      std::fprintf(stderr, "  %-8s %-28s solve %7.2f s  render %6.2f s  frame %6.3f (raw %6.3f)  seabed %6.3f  probe %6.3f\n",
                   q.c_str(), r.settings.c_str(), r.solve_s, r.render_s, r.err.frame, r.err.frame_raw, r.err.seabed, r.err.probe);
      // NaN (a noisy reference) never exceeds a limit.
      if (o.check_frame > 0 && (r.err.frame > o.check_frame || r.err.seabed > o.check_irradiance ||
                                r.err.probe > o.check_irradiance)) {
        std::fprintf(stderr, "  FAIL: seed %llu at %s above the limits (frame %.3f, irradiance %.3f)\n",
                     static_cast<unsigned long long>(seed), q.c_str(), o.check_frame, o.check_irradiance);
        failed = true;
      }
      rows.push_back(r);
    }
    const char* what[3] = {"frame", "seabed", "probe"};
    for (int k = 0; k < 3; ++k)
      if (noisy[k]) {
        left_out[k].push_back(seed);
        std::fprintf(stderr, "  %s left out: its reference's relative standard error is above %.2f\n", what[k],
                     o.max_reference_stderr);
      }
  }
  // A check that judged nothing would pass whatever murk did.
  const std::size_t scenes = o.print_scenes ? 0 : std::size_t(o.last - o.first + 1);
  for (int k = 0; k < 3 && o.check_frame > 0; ++k)
    if (scenes > 0 && left_out[k].size() == scenes) {
      std::fprintf(stderr, "  FAIL: no scene's %s was judged (every reference too noisy)\n",
                   k == 0 ? "frame" : k == 1 ? "seabed" : "probe");
      failed = true;
    }
  std::ofstream csv(o.out_dir + "/accuracy.csv");
  csv << "seed,quality,settings,solve_s,render_s,frame_error,frame_error_raw,frame_bias,seabed_error,probe_error,probe_error_raw,"
         "reference_stderr,estimate_grid_seabed,estimate_grid_water,estimate_directions_seabed,estimate_directions_water,"
         "local_grid_seabed,local_grid_water,local_directions_seabed,local_directions_water,seabed_stderr,probe_stderr,reference_seconds,scene\n";
  for (const auto& r : rows)
    csv << r.seed << ',' << r.quality << ',' << r.settings << ',' << r.solve_s << ',' << r.render_s << ','
        << r.err.frame << ',' << r.err.frame_raw << ',' << r.err.frame_bias << ',' << r.err.seabed << ','
        << r.err.probe << ',' << r.err.probe_raw << ',' << r.reference_stderr << ',' << r.estimate.grid_seabed << ','
        << r.estimate.grid_water << ',' << r.estimate.directions_seabed << ',' << r.estimate.directions_water << ','
        << r.local.grid_seabed << ',' << r.local.grid_water << ',' << r.local.directions_seabed << ','
        << r.local.directions_water << ',' << r.err.seabed_se << ',' << r.err.probe_se << ',' << r.reference_s << ",\"" << r.summary
        << "\"\n";
  if (o.print_scenes) return 0;
  std::ofstream md(o.out_dir + "/accuracy.md");
  for (std::ostream* out : {static_cast<std::ostream*>(&md), static_cast<std::ostream*>(&std::cout)}) {
    write_summary(rows, o, *out);
    const char* what[3] = {"frames", "seabed E_d", "probe E_d, E_u"};
    for (int k = 0; k < 3; ++k) {
      *out << "\nLeft out of the " << what[k] << " (reference too noisy): " << left_out[k].size() << " scene(s)";
      for (auto s : left_out[k]) *out << ' ' << s;
    }
    *out << "\n";
  }
  return failed ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  murk::base::keep_freed_memory();
  const Options o = parse(argc, argv);
  try {
    return run(o);
  } catch (const scene::SceneError& e) {  // a --solver override the scene reader refused
    std::fprintf(stderr, "%s\n", e.report().c_str());
    return 2;
  }
}
