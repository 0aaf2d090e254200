#include "murk/core/lightfield/error_estimate.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "murk/core/lightfield/light_field.h"
#include "murk/core/scene/geometry.h"
#include "murk/core/scene/quality.h"

namespace murk::lightfield {
namespace {

using Vec3 = Eigen::Vector3d;

// The irradiance probes: enough directions that both volumes are integrated
// alike; their quadrature error cancels in the difference.
constexpr int kProbePolar = 12;
constexpr double kCompareNm = 500.0;

struct Points {
  std::vector<Vec3> seabed, water;
};

// Inside a convex object when straight up and straight down meet the same one.
bool inside_object(const scene::ObjectSet& objects, const Vec3& p) {
  if (objects.empty()) return false;
  const double far = std::numeric_limits<double>::infinity();
  const auto up = objects.intersect(p, Vec3::UnitZ(), 0.0, far);
  const auto down = objects.intersect(p, -Vec3::UnitZ(), 0.0, far);
  return up && down && up->object == down->object;
}

// A 3 x 3 lattice over the solved grid: mid-water points a third and two thirds
// up, and a point 2 cm above the seabed under each (where the way down meets
// the seabed rather than an object).
Points lattice(const LightField& field, const solver::Grid& grid) {
  const scene::ObjectSet objects(field.scene());
  const Vec3 lo = grid.origin, size = grid.extent();
  Points pts;
  for (double fx : {1.0 / 6.0, 0.5, 5.0 / 6.0})
    for (double fy : {1.0 / 6.0, 0.5, 5.0 / 6.0}) {
      for (double fz : {1.0 / 3.0, 2.0 / 3.0}) {
        const Vec3 p = lo + Vec3(fx, fy, fz).cwiseProduct(size);
        if (!inside_object(objects, p)) pts.water.push_back(p);
      }
      const Vec3 mid = lo + Vec3(fx, fy, 0.5).cwiseProduct(size);
      if (inside_object(objects, mid)) continue;
      const RayStop stop = field.trace(mid, -Vec3::UnitZ());
      if (stop.end == RayEnd::seabed) pts.seabed.push_back(stop.point + Vec3(0.0, 0.0, 0.02));
    }
  return pts;
}

// The non-skipped band nearest 500 nm, or -1.
int compared_band(const solver::SolvedVolume& v) {
  int best = -1;
  for (int b = 0; b < int(v.bands.size()); ++b) {
    if (v.bands[std::size_t(b)].skipped) continue;
    const double nm = v.scene.wavelengths[b];
    if (best < 0 || std::abs(nm - kCompareNm) < std::abs(v.scene.wavelengths[best] - kCompareNm)) best = b;
  }
  return best;
}

// Half the voxels along each axis that has 4 or more (depth only for a
// laterally uniform slab, whose sides are not refined either). Counts over the
// whole domain, before the solve clips it to the lamps' reach.
std::array<int, 3> coarser(const solver::SolverSettings& s, const solver::SolvedVolume& v) {
  std::array<int, 3> n{};
  for (int a = 0; a < 3; ++a) {
    n[std::size_t(a)] = std::max(1, int(std::lround(v.scene.domain.size()[a] / v.grid.voxel[a])));
    if (s.laterally_uniform && a < 2) continue;
    if (n[std::size_t(a)] >= 4) n[std::size_t(a)] = (n[std::size_t(a)] + 1) / 2;
  }
  return n;
}

// About half the directions: S_N to the even order nearest N/2 (at least S2);
// a product set to half its polar and azimuthal counts.
solver::SolverSettings fewer_directions(solver::SolverSettings s) {
  if (s.quadrature == scene::QuadratureKind::level_symmetric) {
    s.sn_order = std::max(2, s.sn_order / 4 * 2);
  } else {
    s.polar = std::max(2, s.polar / 4 * 2);
    s.azimuthal = std::max(4, s.azimuthal / 8 * 4);
  }
  return s;
}

// sum |fine - coarse| / sum |fine| of one quantity over the points.
struct L1 {
  double diff = 0.0, norm = 0.0;
  void add(double fine, double coarse) {
    diff += std::abs(fine - coarse);
    norm += std::abs(fine);
  }
  double relative() const { return norm > 0.0 ? diff / norm : 0.0; }
};

// Both entry points: the solve's own field is built once, by the caller.
ErrorEstimate estimate_at(const solver::SolvedVolume& volume, const LightField& fine_field,
                          const std::vector<Vec3>& seabed_points, const std::vector<Vec3>& water_points,
                          const solver::SolveControl& control) {
  const auto t0 = std::chrono::steady_clock::now();
  ErrorEstimate e;
  const solver::SolverSettings& settings = volume.report.settings;
  e.target = scene::quality_preset(volume.scene.solver.quality).error_target;
  const int band = compared_band(volume);
  if (band < 0) {
    e.why_not = "no band was solved";
    return e;
  }
  e.nm = volume.scene.wavelengths[band];
  solver::SolverSettings coarse_settings = settings;
  coarse_settings.grid = e.coarse_grid = coarser(settings, volume);
  coarse_settings.only_band = band;
  for (int a = 0; a < 3; ++a)
    e.grid[std::size_t(a)] = int(std::lround(volume.scene.domain.size()[a] / volume.grid.voxel[a]));
  if (e.coarse_grid == e.grid) {
    e.why_not = "the grid is too coarse to halve (every axis under 4 voxels)";
    return e;
  }
  solver::SolverSettings sparse_settings = fewer_directions(settings);
  sparse_settings.grid = settings.grid;
  sparse_settings.only_band = band;
  const solver::SolveControl quiet{nullptr, control.cancel};
  const solver::SolvedVolume coarse = solver::solve(volume.scene, coarse_settings, quiet);
  const solver::SolvedVolume sparse = solver::solve(volume.scene, sparse_settings, quiet);
  e.quadrature = volume.quadrature;
  e.sparse_quadrature = sparse.quadrature;
  // The smallest refinement of an axis that was halved, from the voxels solved.
  double ratio = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a)
    if (e.coarse_grid[std::size_t(a)] != e.grid[std::size_t(a)])
      ratio = std::min(ratio, coarse.grid.voxel[a] / volume.grid.voxel[a]);
  const LightField coarse_field(coarse), sparse_field(sparse);
  const std::size_t b = std::size_t(band);
  L1 seabed_grid, seabed_dirs;
  std::array<L1, 3> water_grid, water_dirs;  // E_d, E_u, E_0
  for (const Vec3& p : seabed_points) {
    if (control.cancel && control.cancel->load()) throw solver::SolveCancelled();
    const double f = fine_field.probe(p, {}, kProbePolar).e_down[b];
    seabed_grid.add(f, coarse_field.probe(p, {}, kProbePolar).e_down[b]);
    seabed_dirs.add(f, sparse_field.probe(p, {}, kProbePolar).e_down[b]);
  }
  for (const Vec3& p : water_points) {
    if (control.cancel && control.cancel->load()) throw solver::SolveCancelled();
    const ProbeResult f = fine_field.probe(p, {}, kProbePolar), c = coarse_field.probe(p, {}, kProbePolar),
                      d = sparse_field.probe(p, {}, kProbePolar);
    water_grid[0].add(f.e_down[b], c.e_down[b]);
    water_grid[1].add(f.e_up[b], c.e_up[b]);
    water_grid[2].add(f.e_scalar[b], c.e_scalar[b]);
    water_dirs[0].add(f.e_down[b], d.e_down[b]);
    water_dirs[1].add(f.e_up[b], d.e_up[b]);
    water_dirs[2].add(f.e_scalar[b], d.e_scalar[b]);
  }
  auto largest = [](const std::array<L1, 3>& q) {
    return std::max({q[0].relative(), q[1].relative(), q[2].relative()});
  };
  // Grid: first order, fine = exact + C h and coarse = exact + C r h. Directions:
  // the change from about half of them, taken as the error whole (no order assumed).
  e.grid_seabed = seabed_grid.relative() / (ratio - 1.0);
  e.grid_water = largest(water_grid) / (ratio - 1.0);
  e.directions_seabed = seabed_dirs.relative();
  e.directions_water = largest(water_dirs);
  e.done = true;
  e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return e;
}

}  // namespace

ErrorEstimate estimate_error(const solver::SolvedVolume& volume, const solver::SolveControl& control) {
  const LightField field(volume);
  const Points pts = lattice(field, volume.grid);
  return estimate_at(volume, field, pts.seabed, pts.water, control);
}

ErrorEstimate estimate_error(const solver::SolvedVolume& volume, const std::vector<Eigen::Vector3d>& seabed_points,
                             const std::vector<Eigen::Vector3d>& water_points, const solver::SolveControl& control) {
  return estimate_at(volume, LightField(volume), seabed_points, water_points, control);
}

solver::Decision describe(const ErrorEstimate& e) {
  if (!e.done) return {"error estimate", e.why_not, "none made"};
  char reason[240], effect[300];
  std::snprintf(reason, sizeof reason,
                "%.0f nm solved again on %dx%dx%d against %dx%dx%d (first order in voxel size) and with %s against %s "
                "(%.2g s)",
                e.nm, e.coarse_grid[0], e.coarse_grid[1], e.coarse_grid[2], e.grid[0], e.grid[1], e.grid[2],
                e.sparse_quadrature.c_str(), e.quadrature.c_str(), e.seconds);
  std::snprintf(effect, sizeof effect,
                "seabed E_d about %.1f %% (grid %.1f, directions %.1f), mid-water %.1f %% (grid %.1f, directions %.1f): "
                "%s the preset's %.0f %%%s",
                100.0 * e.seabed(), 100.0 * e.grid_seabed, 100.0 * e.directions_seabed, 100.0 * e.water(),
                100.0 * e.grid_water, 100.0 * e.directions_water, e.exceeds_target() ? "OVER" : "within",
                100.0 * e.target,
                e.exceeds_target() ? "; refine (solver.voxel_optical_depth, grid, directions) or use a higher quality"
                                   : "");
  return {"error estimate", reason, effect};
}

ErrorEstimate add_error_estimate(solver::SolvedVolume& volume, const solver::SolveControl& control) {
  ErrorEstimate e = estimate_error(volume, control);
  volume.report.decisions.push_back(describe(e));
  return e;
}

}  // namespace murk::lightfield
