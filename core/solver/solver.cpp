#include "murk/core/solver/solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "murk/core/scene/geometry.h"
#include "murk/core/solver/band_solver.h"
#include "murk/core/solver/direct_light.h"
#include "murk/core/solver/memory_plan.h"
#include "murk/core/solver/planner.h"
#include "murk/core/solver/spherical_harmonics.h"
#include "murk/core/solver/sweep.h"
#include "murk/core/spectral/sensor.h"

namespace murk::solver {

namespace {
constexpr double kPi = std::numbers::pi;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
std::string fmt(double v, int precision = 3) {
  std::ostringstream os;
  os.precision(precision);
  os << v;
  return os.str();
}
}  // namespace

Quadrature make_quadrature(const SolverSettings& s) {
  return s.quadrature == scene::QuadratureKind::level_symmetric ? level_symmetric(s.sn_order)
                                                                : product_set(s.polar, s.azimuthal);
}

std::string SolveReport::text() const {
  std::ostringstream os;
  os << "grid " << settings.grid[0] << "x" << settings.grid[1] << "x" << settings.grid[2] << " ("
     << voxels << " voxels), " << quadrature << " (" << ordinates << " ordinates), SH order "
     << settings.sh_order << ", tolerance " << settings.tolerance << ", delta-M "
     << (settings.delta_m ? "on" : "off") << '\n';
  os << "decisions:\n";
  for (const auto& d : decisions)
    os << "  - " << d.what << ": " << d.reason << " (" << d.effect << ")\n";
  os << "  band     method               sweeps  residual   emitted W   absorbed   surfaces    "
        "escaped    balance\n";
  for (const auto& b : bands) {
    char line[256];
    if (b.skipped) {
      std::snprintf(line, sizeof line, "  %5.1f  skipped\n", b.nm);
    } else {
      std::snprintf(line, sizeof line,
                    "  %5.1f  %-19s %6d  %9.2e  %10.4g %10.4g %10.4g %10.4g  %9.1e\n", b.nm,
                    b.method.c_str(), b.sweeps, b.residuals.empty() ? 0.0 : b.residuals.back(),
                    b.emitted, b.absorbed_water, b.absorbed_surfaces, b.escaped, b.balance_error());
    }
    os << line;
  }
  os << "residual per sweep:\n";
  for (const auto& b : bands) {
    if (b.skipped || b.residuals.empty()) continue;
    os << "  " << fmt(b.nm, 4) << ":";
    for (double r : b.residuals) os << ' ' << fmt(r, 2);
    os << '\n';
  }
  double sweeps = 0.0, sweep_time = 0.0, band_time = 0.0;
  for (const auto& b : bands) {
    sweeps += b.sweeps;
    sweep_time += b.sweep_seconds;
    band_time += b.seconds;
  }
  os << "time " << fmt(seconds) << " s: media " << fmt(media_seconds) << " s, direct light "
     << fmt(direct_seconds) << " s, bands " << fmt(band_time) << " s of thread time (sweeps "
     << fmt(sweep_time) << " s, " << fmt(sweeps > 0 ? 1e3 * sweep_time / sweeps : 0.0)
     << " ms per sweep of one band)\n";
  os << "memory about " << fmt(double(memory_bytes) / (1 << 20)) << " MiB\n";
  return os.str();
}

namespace {

// The planner: what this scene needs.
void plan(Context& ctx, SolveReport& report) {
  const scene::SceneDesc& sc = *ctx.scene;
  const auto& wl = sc.wavelengths;
  const int nb = wl.size();
  ctx.skip.assign(nb, false);
  if (!ctx.settings.plan) {
    report.decisions.push_back(
        {"planner", "off (settings.plan = false)", "every band, light and order solved"});
    return;
  }
  // Storage of the medium.
  if (ctx.media.front().stride == 0)
    report.decisions.push_back(
        {"medium", "homogeneous water", "one value per band, no voxel grid stored"});
  else
    report.decisions.push_back(
        {"medium", sc.plume ? "a plume makes the water vary" : "depth layers make the water vary",
         "per-voxel coefficients and phase moments"});
  // Bands the default sensor cannot see.
  const auto seen = spectral::cie_srgb_sensor(wl).sees_band();
  int skipped = 0;
  for (int b = 0; b < nb; ++b)
    if (!seen[b]) {
      ctx.skip[b] = true;
      ++skipped;
    }
  report.decisions.push_back({"bands",
                              skipped
                                  ? std::to_string(skipped) + " band(s) outside the CIE observer"
                                  : "the CIE sRGB sensor sees all " + std::to_string(nb) + " bands",
                              skipped ? "skipped, no effect on colour frames" : "all solved"});
  // Single scattering when the scattering optical thickness is small: across
  // the domain's diagonal, the longest path in an open box. With periodic
  // sides light travels on sideways, unbounded (a grazing beam in a thin slab
  // scatters again over many domains: DISORT 1a's reflection lost 1.3 %), so
  // it is always iterated.
  double tau_s = 0.0;
  const double diag = ctx.grid.extent().norm();
  for (const auto& m : ctx.media)
    for (double s : m.sigma_s) tau_s = std::max(tau_s, s * diag);
  const bool periodic = ctx.bounds.periodic_x || ctx.bounds.periodic_y;
  if (tau_s < 0.01 && !periodic) {
    ctx.single_scattering = true;
    report.decisions.push_back(
        {"orders", "scattering optical thickness across the domain " + fmt(tau_s) + " < 0.01",
         "first order only; higher orders add < " + fmt(100 * tau_s) + " %"});
  } else {
    report.decisions.push_back({"orders",
                                (periodic ? "periodic sides: light travels on sideways; scattering optical "
                                            "thickness across the domain "
                                          : "scattering optical thickness across the domain ") +
                                    fmt(tau_s),
                                "multiple scattering iterated to tolerance"});
  }
}

// The sun is skipped when, at the seabed, it is negligible beside the lamps.
void plan_sun(const scene::SceneDesc& in, scene::SceneDesc& out, const SolverSettings& settings,
              std::vector<Decision>& decisions) {
  out = in;
  const scene::SunDesc* sun = nullptr;
  bool lamps = false;
  for (const auto& l : in.lights) {
    if (const auto* s = std::get_if<scene::SunDesc>(&l.light)) sun = s;
    if (std::holds_alternative<scene::LampDesc>(l.light)) lamps = true;
  }
  if (!sun || !lamps || !settings.plan) return;
  const optics::WaterIop w = optics::make_water_iop(in.water, in.wavelengths);
  const scene::Boundaries b = scene::boundaries_of(in.domain);
  const scene::SunInWater sw = scene::sun_in_water(*sun, b);
  const double depth = in.domain.size().z();
  double sun_e = 0.0, lamp_e = 0.0;
  for (int k = 0; k < in.wavelengths.size(); ++k) {
    const double c = w.sigma_a[k] + w.sigma_s[k];
    sun_e += sun->irradiance_w_m2[k] * sw.cos_air * sw.transmitted *
             std::exp(-c * depth / -sw.direction.z());
    for (const auto& l : in.lights)
      if (const auto* lamp = std::get_if<scene::LampDesc>(&l.light)) {
        const double h =
            std::max(0.1, scene::world_position(*lamp, in.vehicle).z() - in.domain.min.z());
        lamp_e += lamp->intensity_w_sr[k] * std::exp(-c * h) / (h * h);
      }
  }
  if (sun_e < 1e-3 * lamp_e) {
    out.lights.erase(std::remove_if(out.lights.begin(), out.lights.end(),
                                    [](const scene::LightDesc& l) {
                                      return std::holds_alternative<scene::SunDesc>(l.light);
                                    }),
                     out.lights.end());
    decisions.push_back({"sun",
                         "its seabed irradiance is " + fmt(sun_e / lamp_e, 2) + " of the lamps'",
                         "skipped; changes seabed irradiance by < 0.1 %"});
  }
}

// Clips an open domain laterally to where the lamps' light can matter: less
// than 1e-5 of a lamp's power gets further than R = ln(1e5) / a, with a the
// smallest absorption over the bands (scattering only redirects light, so
// absorption bounds every attenuation). The vehicle keeps a metre around it.
void plan_clip(scene::SceneDesc& sc, SolverSettings& st, std::vector<Decision>& decisions) {
  if (!st.plan) return;
  if (sc.domain.lateral != scene::LateralBoundary::open) {
    decisions.push_back({"grid", "periodic sides: the slab is laterally infinite", "not clipped"});
    return;
  }
  bool lamps = false;
  for (const auto& l : sc.lights) {
    if (!std::holds_alternative<scene::LampDesc>(l.light)) {
      decisions.push_back({"grid", "sun or sky light every column", "not clipped"});
      return;
    }
    if (std::get<scene::LampDesc>(l.light).mount == scene::Mount::vehicle) {
      decisions.push_back({"grid", "vehicle lamps move with the vehicle in frames", "not clipped"});
      return;
    }
    lamps = true;
  }
  if (!lamps) return;
  const optics::WaterIop w = optics::make_water_iop(sc.water, sc.wavelengths);
  double a = w.sigma_a.min_value();
  for (const auto& layer : sc.layers)
    a = std::min(a, optics::make_water_iop(layer.water, sc.wavelengths).sigma_a.min_value());
  const double r = a > 0.0 ? std::log(1e5) / a : 1e30;
  Eigen::Vector2d lo = sc.vehicle.position.head<2>().array() - 1.0,
                  hi = sc.vehicle.position.head<2>().array() + 1.0;
  for (const auto& l : sc.lights) {
    const Eigen::Vector2d p =
        scene::world_position(std::get<scene::LampDesc>(l.light), sc.vehicle).head<2>();
    lo = lo.cwiseMin(Eigen::Vector2d(p.array() - r));
    hi = hi.cwiseMax(Eigen::Vector2d(p.array() + r));
  }
  const Eigen::Vector3d size = sc.domain.size();
  std::array<int, 3> grid = st.grid;
  bool clipped = false;
  for (int ax = 0; ax < 2; ++ax) {
    // On the original voxel boundaries, so the voxels that stay are the same voxels.
    const double voxel = size[ax] / grid[ax];
    const double new_lo =
        sc.domain.min[ax] + std::max(0.0, std::floor((lo[ax] - sc.domain.min[ax]) / voxel)) * voxel;
    const double new_hi = std::min(sc.domain.max[ax], hi[ax]);
    if (sc.domain.max[ax] - sc.domain.min[ax] - (new_hi - new_lo) < voxel) continue;
    grid[ax] = std::max(1, static_cast<int>(std::ceil((new_hi - new_lo) / voxel)));
    sc.domain.min[ax] = new_lo;
    sc.domain.max[ax] = new_lo + grid[ax] * voxel;
    clipped = true;
  }
  if (!clipped) {
    decisions.push_back(
        {"grid",
         "the lamps' light reaches every side (1e-5 of their power travels " + fmt(r, 3) + " m)",
         "not clipped"});
    return;
  }
  const double kept = double(grid[0]) * grid[1] / (double(st.grid[0]) * st.grid[1]);
  st.grid = grid;
  decisions.push_back(
      {"grid", "less than 1e-5 of the lamps' power travels beyond " + fmt(r, 3) + " m",
       "clipped laterally to " + std::to_string(grid[0]) + " x " + std::to_string(grid[1]) +
           " columns, " + fmt(100 * (1 - kept), 3) + " % fewer voxels"});
}

}  // namespace

namespace {

// The bands' shared context: settings (the SH order capped by what the
// quadrature integrates), grid, boundaries and media.
void set_up(Context& ctx, const scene::SceneDesc& scene, const SolverSettings& settings, SolveReport& report) {
  if (ctx.settings.threads <= 0) ctx.settings.threads = std::max(1u, std::thread::hardware_concurrency());
  ctx.quad = make_quadrature(settings);
  // The SH order the quadrature can carry.
  const int max_order = settings.quadrature == scene::QuadratureKind::level_symmetric
                            ? std::max(1, settings.sn_order - 1)
                            : std::max(1, product_set_sh_order(settings.polar, settings.azimuthal));
  if (ctx.settings.sh_order > max_order) {
    report.decisions.push_back({"sh_order",
                                "order " + std::to_string(settings.sh_order) + " needs more than " +
                                    ctx.quad.name + " integrates",
                                "lowered to " + std::to_string(max_order)});
    ctx.settings.sh_order = max_order;
  }
  report.settings = ctx.settings;
  Grid& g = ctx.grid;
  g.nx = ctx.settings.grid[0];
  g.ny = ctx.settings.grid[1];
  g.nz = ctx.settings.grid[2];
  g.origin = scene.domain.min;
  g.voxel = scene.domain.size().cwiseQuotient(Eigen::Vector3d(g.nx, g.ny, g.nz));
  ctx.bounds = scene::boundaries_of(scene.domain);
  const auto t_phase = Clock::now();
  ctx.media = build_media(scene, g, {ctx.settings.sh_order, ctx.settings.delta_m});
  report.media_seconds = seconds_since(t_phase);
}

bool is_vehicle_lamp(const scene::LightDesc& l) {
  const auto* lamp = std::get_if<scene::LampDesc>(&l.light);
  return lamp && lamp->mount == scene::Mount::vehicle;
}
bool is_world_lamp(const scene::LightDesc& l) {
  const auto* lamp = std::get_if<scene::LampDesc>(&l.light);
  return lamp && lamp->mount == scene::Mount::world;
}
bool is_sun(const scene::LightDesc& l) { return std::holds_alternative<scene::SunDesc>(l.light); }

// Periodic sides: how many cells of a veiled lamp's copies the veil computes
// around each point. The copies beyond N cells are at least N L away (L the
// shortest periodic side), so their share of a point's first scattering goes
// as E1(K' N L) (an inverse square summed over a plane of copies): N is the
// smallest with K' N L >= kVeilCopyDepth in the clearest band, at most
// kMaxVeilCells (the veil's cost grows as (2N + 1)^2). In water that varies
// the veil has the optical depth to the lamp itself only, so N = 0.
constexpr double kVeilCopyDepth = 3.0;  // E1(3) = 0.013
constexpr int kMaxVeilCells = 2;

int plan_veil_cells(const Context& ctx, SolveReport& report) {
  const scene::Boundaries& b = ctx.bounds;
  const Eigen::Vector3d size = ctx.grid.extent();
  const double side = std::min(b.periodic_x ? size.x() : 1e300, b.periodic_y ? size.y() : 1e300);
  double k_min = 1e300;
  for (const auto& m : ctx.media)
    for (double k : m.sigma_t) k_min = std::min(k_min, k);
  const bool uniform = ctx.media.front().stride == 0;
  int n = 0;
  std::ostringstream why;
  if (!uniform) {
    why << "the water varies: the veil has the optical depth to each lamp, not to its copies";
  } else if (ctx.settings.veil_cells >= 0) {
    n = ctx.settings.veil_cells;
    why << "solver.veil_cells";
  } else {
    n = std::clamp(static_cast<int>(std::ceil(kVeilCopyDepth / std::max(k_min * side, 1e-9))), 1, kMaxVeilCells);
    why << "copies beyond " << n << " cells are at least " << n * side << " m away, " << n * side * k_min
        << " optical depths (the rule asks " << kVeilCopyDepth << ", at most " << kMaxVeilCells << " cells)";
  }
  report.decisions.push_back({"lamp copies", why.str(),
                              "the veil computes the copies within " + std::to_string(n) +
                                  " cells of each point; the farther copies' first scattering stays in the solve"});
  return n;
}

// Which lights frames take apart: the vehicle lamps (solved apart, moved
// with the vehicle) and the world lamps' first scattering (the veil).
void decide_splits(const Context& ctx, const scene::SceneDesc& scene, SolvedVolume& vol, SolveReport& report) {
  vol.vehicle_split = ctx.settings.split_vehicle_lamps &&
                      std::any_of(scene.lights.begin(), scene.lights.end(), is_vehicle_lamp);
  const bool world_lamps = std::any_of(scene.lights.begin(), scene.lights.end(), is_world_lamp);
  const bool periodic = ctx.bounds.periodic_x || ctx.bounds.periodic_y;
  vol.world_split = ctx.settings.split_world_lamps && world_lamps;
  vol.veil_cells = periodic && (vol.world_split || vol.vehicle_split) ? plan_veil_cells(ctx, report) : 0;
  // The sun's first scattering along a ray has a closed form in uniform water;
  // in water that varies it stays in the solve.
  const bool sun = std::any_of(scene.lights.begin(), scene.lights.end(), is_sun);
  const bool uniform = ctx.media.front().stride == 0;
  vol.sun_split = ctx.settings.split_sun && sun && uniform;
  if (sun && ctx.settings.split_sun)
    report.decisions.push_back(
        vol.sun_split
            ? Decision{"sun", "a camera sees its first scattering at every angle of the phase function, which SH order " +
                                  std::to_string(ctx.settings.sh_order) + " truncates",
                       "frames compute it along each ray with the exact phase function; the volume stores orders >= 2"}
            : Decision{"sun", "the water varies", "its first scattering stays in the solve (SH order " +
                                                        std::to_string(ctx.settings.sh_order) + ")"});
  if (vol.world_split)
    report.decisions.push_back({"world lamps",
                                "a camera sees their first scattering at every angle of the phase function, "
                                "which SH order " +
                                    std::to_string(ctx.settings.sh_order) + " truncates",
                                "frames compute it along each ray with the exact phase function; the volume "
                                "stores orders >= 2"});
}

// The direct light of every light, loaded into the sets solved one after another.
void load_light_sets(Context& ctx, const scene::SceneDesc& scene, const SolvedVolume& vol, SolveReport& report) {
  const auto t_phase = Clock::now();
  const scene::ObjectSet objects(scene);
  // load_direct splits the lamps' collisions only with periodic sides.
  const bool veiled_lamps = vol.world_split || vol.vehicle_split;
  const LoadOptions load_options{ctx.settings.rays_per_patch, veiled_lamps ? vol.veil_cells : -1,
                                 ctx.settings.sh_order};
  auto make_set = [&](const scene::SceneDesc& sc, bool vehicle, bool sky) {
    LightSet set{load_direct(sc, ctx.grid, ctx.bounds, ctx.media, objects, load_options), vehicle, sky, {}, {}};
    // One entry per direct load: lamps and suns have one, the sky none. The
    // lamps whose veil frames compute also light the seabed per point there,
    // but with periodic sides (where each point would integrate the copies:
    // 25 or more times the cost of a frame).
    const bool periodic = ctx.bounds.periodic_x || ctx.bounds.periodic_y;
    for (const auto& l : sc.lights)
      if (!std::holds_alternative<scene::SkyDesc>(l.light)) {
        set.veiled.push_back((vol.world_split && is_world_lamp(l)) || (vol.sun_split && is_sun(l)));
        set.per_point.push_back(!periodic &&
                                ((vol.world_split && is_world_lamp(l)) || (vehicle && is_vehicle_lamp(l))));
      }
    if (set.veiled.size() != set.direct.lights.size()) throw std::logic_error("solve: light loads out of step");
    return set;
  };
  if (vol.vehicle_split) {
    scene::SceneDesc fixed = scene, vehicle = scene;
    std::erase_if(fixed.lights, is_vehicle_lamp);
    std::erase_if(vehicle.lights, [&](const scene::LightDesc& l) { return !is_vehicle_lamp(l); });
    if (!fixed.lights.empty()) ctx.sets.push_back(make_set(fixed, false, true));
    ctx.sets.push_back(make_set(vehicle, true, false));
    report.decisions.push_back({"vehicle lamps", "they move with the vehicle in frames",
                                "solved apart from the other lights; frames add their first "
                                "scattering and move the rest"});
  } else {
    ctx.sets.push_back(make_set(scene, false, true));
  }
  const bool per_point = std::any_of(ctx.sets.begin(), ctx.sets.end(), [](const LightSet& set) {
    return std::find(set.per_point.begin(), set.per_point.end(), true) != set.per_point.end();
  });
  if (per_point)
    report.decisions.push_back({"seabed light", "a lamp's scattered light is sharper on the seabed than a voxel column",
                                "its first scattering's share of the columns is kept apart; frames compute it per point"});
  report.direct_seconds = seconds_since(t_phase);
  const int nb = scene.wavelengths.size();
  ctx.seabed_albedo.assign(ctx.bounds.seabed ? ctx.grid.columns() * nb : 0, 0.0);
  if (ctx.bounds.seabed && scene.seabed)
    for (std::size_t c = 0; c < ctx.grid.columns(); ++c)
      for (int k = 0; k < nb; ++k) ctx.seabed_albedo[c * nb + k] = scene.seabed->albedo[k];
}

// Every band on the worker threads, each keeping one BandSolver; the first
// failure stops the others and is rethrown.
void solve_bands(Context& ctx, const scene::SceneDesc& scene, SolvedVolume& vol) {
  const int nb = scene.wavelengths.size();
  SolveReport& report = vol.report;
  vol.bands.resize(nb);
  report.bands.resize(nb);
  std::atomic<int> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&] {
    BandSolver band_solver(ctx);
    for (;;) {
      const int b = next.fetch_add(1);
      if (b >= nb) return;
      BandReport& rep = report.bands[b];
      rep.nm = scene.wavelengths[b];
      try {
        if (ctx.skip[b]) {
          rep.skipped = vol.bands[b].skipped = true;
          vol.bands[b].medium = ctx.media[b];
        } else {
          band_solver.run(b, vol.bands[b], rep);
        }
      } catch (...) {
        std::lock_guard lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next.store(nb);
      }
      ctx.bands_done.fetch_add(1);
    }
  };
  const int nthreads = std::min({ctx.settings.threads, nb, ctx.bands_in_flight});
  std::vector<std::thread> pool;
  for (int t = 1; t < nthreads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace

SolvedVolume solve(const scene::SceneDesc& scene_in, const SolverSettings& settings, const SolveControl& control) {
  const auto t0 = Clock::now();
  SolvedVolume vol;
  vol.scene = scene_in;
  SolveReport& report = vol.report;
  report.settings = settings;
  scene::SceneDesc scene;
  plan_sun(scene_in, scene, settings, report.decisions);
  SolverSettings planned = settings;
  plan_clip(scene, planned, report.decisions);

  Context ctx;
  ctx.scene = &scene;
  ctx.settings = planned;
  ctx.control = &control;
  ctx.t0 = t0;
  set_up(ctx, scene, settings, report);
  report_plan(ctx.settings, scene.solver, ctx.quad.name, report);
  decide_splits(ctx, scene, vol, report);
  load_light_sets(ctx, scene, vol, report);
  plan(ctx, report);
  if (settings.only_band >= 0)
    for (std::size_t b = 0; b < ctx.skip.size(); ++b) ctx.skip[b] = ctx.skip[b] || int(b) != settings.only_band;
  ctx.active_bands = static_cast<int>(std::count(ctx.skip.begin(), ctx.skip.end(), false));

  report.quadrature = ctx.quad.name;
  report.voxels = ctx.grid.count();
  report.ordinates = ctx.quad.size();
  const MemoryPlan memory = plan_memory(ctx, report);
  report.memory_bytes = memory.bytes;
  ctx.bands_in_flight = memory.bands_in_flight;
  ctx.gmres_restart = memory.gmres_restart;
  if (memory.gmres_restart == 0) ctx.settings.acceleration = Acceleration::none;
  vol.grid = ctx.grid;
  vol.quadrature = ctx.quad.name;
  vol.sh_order = ctx.settings.sh_order;
  solve_bands(ctx, scene, vol);
  report.seconds = seconds_since(t0);
  return vol;
}

}  // namespace murk::solver
