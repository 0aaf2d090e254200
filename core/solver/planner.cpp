#include "murk/core/solver/planner.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "murk/core/scene/quality.h"
#include "murk/core/solver/medium.h"
#include "murk/core/solver/quadrature.h"

namespace murk::solver {

namespace {

constexpr int kMaxAxisVoxels = 1024;  // the scene loader's limit on solver.grid

std::string fmt(double v, int precision = 3) {
  std::ostringstream os;
  os.precision(precision);
  os << v;
  return os.str();
}

// The largest delta-M scaled extinction K' of the scene's water and its
// largest unscaled single-scattering albedo, over its bands, on a grid (depth
// layers and plumes vary by voxel).
struct WaterExtremes {
  double extinction = 0.0, albedo = 0.0;
};

WaterExtremes water_extremes(const scene::SceneDesc& scene, const Grid& g, int sh_order, bool delta_m) {
  WaterExtremes w;
  for (const auto& m : build_media(scene, g, {sh_order, delta_m}))
    for (std::size_t v = 0; v < m.sigma_t.size(); ++v) {
      w.extinction = std::max(w.extinction, m.sigma_t[v]);
      const double c = m.sigma_a[v] + m.sigma_s_unscaled[v];
      if (c > 0.0) w.albedo = std::max(w.albedo, m.sigma_s_unscaled[v] / c);
    }
  return w;
}

// The grid: the preset's count along the longest axis (the others in
// proportion), refined on each axis until no voxel is optically deeper than
// the target, within the preset's voxel budget. The sweep's error grows
// with a voxel's optical depth (docs/validation.md), whatever the domain's size.
void plan_grid(const scene::SceneDesc& scene, const scene::QualityPreset& preset, SolverSettings& s) {
  const Eigen::Vector3d size = scene.domain.size();
  std::array<int, 3> base{};
  for (int a = 0; a < 3; ++a)
    base[a] = std::max(1, static_cast<int>(std::lround(preset.grid_long_axis * size[a] / size.maxCoeff())));
  Grid g;
  g.nx = base[0], g.ny = base[1], g.nz = base[2];
  g.origin = scene.domain.min;
  g.voxel = size.cwiseQuotient(Eigen::Vector3d(g.nx, g.ny, g.nz));
  const WaterExtremes w = water_extremes(scene, g, s.sh_order, s.delta_m);
  s.extinction_max = w.extinction;
  s.albedo_max = w.albedo;
  s.voxel_optical_depth_target = scene.solver.voxel_optical_depth.value_or(preset.voxel_optical_depth);
  // A periodic slab with nothing in it that varies sideways (no lamp, object,
  // plume or ripples) has light that varies only with depth: its sides need no
  // refinement.
  s.laterally_uniform = scene.domain.lateral == scene::LateralBoundary::periodic && scene.objects.empty() &&
                    !scene.plume && !(scene.seabed && scene.seabed->heightfield) &&
                    std::none_of(scene.lights.begin(), scene.lights.end(), [](const scene::LightDesc& l) {
                      return std::holds_alternative<scene::LampDesc>(l.light);
                    });
  std::array<double, 3> want{};
  double product = 1.0;
  for (int a = 0; a < 3; ++a) {
    const bool refine = a == 2 || !s.laterally_uniform;
    want[a] = refine ? std::max<double>(base[a], std::ceil(size[a] * s.extinction_max / s.voxel_optical_depth_target))
                     : base[a];
    product *= want[a];
  }
  const double shrink = product > preset.max_voxels ? std::cbrt(preset.max_voxels / product) : 1.0;
  s.grid_budget_bound = shrink < 1.0;
  for (int a = 0; a < 3; ++a)
    s.grid[a] = std::clamp(static_cast<int>(std::max<double>(base[a], std::floor(want[a] * shrink))), 1, kMaxAxisVoxels);
}

// Level-symmetric S_N has N (N + 2) ordinates.
double ordinates(int sn_order) { return double(sn_order) * (sn_order + 2); }

// Mostly multiply scattered light (docs/validation.md, the multiple scattering
// rule): more directions and a higher SH order, in steps of S4 and two orders
// down from the preset's `diffuse_` pair, the first whose work per sweep
// (voxels x ordinates x SH coefficients: the source's two matrix products)
// stays within what the preset's own settings spend on its largest grid. Each
// candidate's grid is planned at its own order: a higher order cuts less of
// the peak, so K' and the voxels it needs grow. A scene's own sh_order stays.
void plan_directions(const scene::SceneDesc& scene, const scene::QualityPreset& preset, SolverSettings& s) {
  s.diffuse = s.albedo_max >= preset.diffuse_albedo;
  if (!s.diffuse) return;
  const double budget = preset.max_voxels * ordinates(preset.sn_order) * (preset.sh_order + 1) * (preset.sh_order + 1);
  for (int sn = preset.diffuse_sn_order, l = preset.diffuse_sh_order; sn > preset.sn_order && l > preset.sh_order;
       sn -= 4, l -= 2) {
    SolverSettings t = s;
    t.sh_order = scene.solver.sh_order.value_or(l);
    if (!scene.solver.grid && !scene.solver.sh_order) plan_grid(scene, preset, t);  // else the scene set it, or s has it at t's order
    const double voxels = double(t.grid[0]) * t.grid[1] * t.grid[2];
    if (voxels * ordinates(sn) * (t.sh_order + 1) * (t.sh_order + 1) <= budget) {
      s = t;
      s.sn_order = sn;
      return;
    }
  }
}

// A laterally uniform slab (plan_grid): its light varies with depth alone, and
// each ordinate's light leaving a side comes back in at the other, so one
// column holds all of it. The voxels a 3-D grid would have spent on its sides
// go to layers instead (up to the grid's limit), and the directions to polar
// angles: a product set with twice the level-symmetric set's polar levels,
// because a slab's light changes fastest near the horizon (a grazing beam's
// first scattering, a thin slab's glow) and it has no lateral ray effects to
// spend azimuths on; and the fewest azimuths that carry the SH order (2L + 2,
// a multiple of 4). docs/validation.md, the slab rule, has the measurements.
void plan_slab(const scene::SceneDesc& scene, SolverSettings& s) {
  if (!s.laterally_uniform) return;
  if (!scene.solver.grid) {
    const double voxels = double(s.grid[0]) * s.grid[1] * s.grid[2];
    s.grid = {1, 1, std::clamp(static_cast<int>(voxels), s.grid[2], kMaxAxisVoxels)};
  }
  if (!scene.solver.quadrature && !scene.solver.sn_order) {
    s.quadrature = scene::QuadratureKind::product;
    s.polar = std::min(64, 2 * s.sn_order);
    s.azimuthal = std::min(128, product_set_azimuths(s.sh_order));
  }
}

}  // namespace

SolverSettings resolve_settings(const scene::SceneDesc& scene) {
  SolverSettings s;
  const auto& sv = scene.solver;
  const scene::QualityPreset& preset = scene::quality_preset(sv.quality);
  s.sn_order = preset.sn_order;
  s.sh_order = preset.sh_order;
  s.tolerance = preset.tolerance;
  s.max_orders = preset.max_orders;
  if (sv.delta_m) s.delta_m = *sv.delta_m;
  if (sv.sh_order) s.sh_order = *sv.sh_order;  // the grid's K' is the scene's order's
  plan_grid(scene, preset, s);
  if (sv.grid) s.grid = *sv.grid;
  plan_directions(scene, preset, s);
  plan_slab(scene, s);
  const Eigen::Vector3d size = scene.domain.size();
  for (int a = 0; a < 3; ++a)
    if (a == 2 || !s.laterally_uniform)
      s.voxel_optical_depth = std::max(s.voxel_optical_depth, s.extinction_max * size[a] / s.grid[a]);
  if (sv.quadrature) s.quadrature = *sv.quadrature;
  if (sv.sn_order) s.sn_order = *sv.sn_order;
  if (sv.polar) s.polar = *sv.polar;
  if (sv.azimuthal) s.azimuthal = *sv.azimuthal;
  if (sv.tolerance) s.tolerance = *sv.tolerance;
  if (sv.max_orders) s.max_orders = *sv.max_orders;
  if (sv.veil_cells) s.veil_cells = *sv.veil_cells;
  return s;
}

namespace {

// Why the grid is what it is (plan_grid).
void report_grid(const SolverSettings& s, SolveReport& report) {
  std::ostringstream why;
  why.precision(3);
  why << "the water's largest K' is " << s.extinction_max << " 1/m; voxels at most " << s.voxel_optical_depth_target
      << " optical depths deep";
  std::ostringstream effect;
  effect.precision(3);
  effect << "the deepest voxel is " << s.voxel_optical_depth << " optical depths";
  if (s.grid_budget_bound)
    effect << ": the preset's voxel budget stopped the grid short of the target, so the error may exceed the "
              "preset's (set solver.grid or a higher quality)";
  report.decisions.push_back({"grid", why.str(), effect.str()});
}

// Why the directions and the SH order are what they are (resolve_settings).
void report_directions(const SolverSettings& s, const scene::SolverDesc& sv, const std::string& quadrature,
                       SolveReport& report) {
  const scene::QualityPreset& preset = scene::quality_preset(sv.quality);
  if (preset.diffuse_albedo > 1.0) return;
  std::string why = "the water's largest single-scattering albedo is " + fmt(s.albedo_max) +
                    (s.diffuse ? ", at least " : ", below ") + fmt(preset.diffuse_albedo) +
                    " (mostly multiply scattered light: up to S" + std::to_string(preset.diffuse_sn_order) +
                    " and SH order " + std::to_string(preset.diffuse_sh_order) + ")";
  std::string effect = quadrature + ", SH order " + std::to_string(s.sh_order);
  if (sv.quadrature || sv.sn_order || sv.sh_order) effect += " (set by the scene's solver keys)";
  else if (s.diffuse && s.sn_order < preset.diffuse_sn_order)
    effect += " (the most that keeps the preset's work per sweep on this grid)";
  report.decisions.push_back({"directions", why, effect});
}

// Why a slab solves one column (plan_slab).
void report_slab(const SolverSettings& s, const scene::SolverDesc& sv, SolveReport& report) {
  if (!s.laterally_uniform) return;
  std::string effect = "one column of " + std::to_string(s.grid[2]) + " layers";
  if (sv.grid) effect = "the scene's grid";
  effect += sv.quadrature || sv.sn_order ? ", the scene's directions"
                                         : ", directions spent on polar angles (" + std::to_string(s.polar) +
                                               " polar x " + std::to_string(s.azimuthal) + " azimuthal)";
  report.decisions.push_back(
      {"slab", "periodic sides with nothing in the water that varies sideways: the light varies with depth alone",
       effect});
}

}  // namespace

void report_plan(const SolverSettings& settings, const scene::SolverDesc& solver, const std::string& quadrature,
                 SolveReport& report) {
  report_grid(settings, report);
  report_directions(settings, solver, quadrature, report);
  report_slab(settings, solver, report);
}

}  // namespace murk::solver
