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
std::array<int, 3> coarser(const solver::SolverSettings& s) {
  std::array<int, 3> n = s.grid;
  for (int a = 0; a < 3; ++a) {
    if (s.laterally_uniform && a < 2) continue;
    if (n[std::size_t(a)] >= 4) n[std::size_t(a)] = (n[std::size_t(a)] + 1) / 2;
  }
  return n;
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

}  // namespace

ErrorEstimate estimate_error(const solver::SolvedVolume& volume, const solver::SolveControl& control) {
  const auto t0 = std::chrono::steady_clock::now();
  ErrorEstimate e;
  const solver::SolverSettings& settings = volume.report.settings;
  e.target = scene::quality_preset(volume.scene.solver.quality).error_target;
  e.grid = settings.grid;
  const int band = compared_band(volume);
  if (band < 0) {
    e.why_not = "no band was solved";
    return e;
  }
  e.nm = volume.scene.wavelengths[band];
  e.coarse_grid = coarser(settings);
  double ratio = std::numeric_limits<double>::infinity();  // the smallest refinement of an axis halved
  for (int a = 0; a < 3; ++a)
    if (e.coarse_grid[std::size_t(a)] != e.grid[std::size_t(a)])
      ratio = std::min(ratio, double(e.grid[std::size_t(a)]) / e.coarse_grid[std::size_t(a)]);
  if (!std::isfinite(ratio)) {
    e.why_not = "the grid is too coarse to halve (every axis under 4 voxels)";
    return e;
  }
  solver::SolverSettings coarse_settings = settings;
  coarse_settings.grid = e.coarse_grid;
  coarse_settings.only_band = band;
  const solver::SolvedVolume coarse = solver::solve(volume.scene, coarse_settings, {nullptr, control.cancel});
  const LightField fine_field(volume), coarse_field(coarse);
  const Points pts = lattice(fine_field, volume.grid);
  const std::size_t b = std::size_t(band);
  L1 seabed, down, up, scalar;
  for (const Vec3& p : pts.seabed) {
    if (control.cancel && control.cancel->load()) throw solver::SolveCancelled();
    seabed.add(fine_field.probe(p, {}, kProbePolar).e_down[b], coarse_field.probe(p, {}, kProbePolar).e_down[b]);
  }
  for (const Vec3& p : pts.water) {
    if (control.cancel && control.cancel->load()) throw solver::SolveCancelled();
    const ProbeResult f = fine_field.probe(p, {}, kProbePolar), c = coarse_field.probe(p, {}, kProbePolar);
    down.add(f.e_down[b], c.e_down[b]);
    up.add(f.e_up[b], c.e_up[b]);
    scalar.add(f.e_scalar[b], c.e_scalar[b]);
  }
  // First order: fine = exact + C h, coarse = exact + C r h.
  e.seabed = seabed.relative() / (ratio - 1.0);
  e.water = std::max({down.relative(), up.relative(), scalar.relative()}) / (ratio - 1.0);
  e.done = true;
  e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return e;
}

solver::Decision describe(const ErrorEstimate& e) {
  if (!e.done) return {"error estimate", e.why_not, "none made"};
  char reason[200], effect[240];
  std::snprintf(reason, sizeof reason, "%.0f nm solved again on %dx%dx%d against %dx%dx%d, first order in voxel size (%.2g s)",
                e.nm, e.coarse_grid[0], e.coarse_grid[1], e.coarse_grid[2], e.grid[0], e.grid[1], e.grid[2],
                e.seconds);
  std::snprintf(effect, sizeof effect,
                "grid error about %.1f %% on seabed E_d, %.1f %% mid-water: %s the preset's %.0f %%%s", 100.0 * e.seabed,
                100.0 * e.water, e.exceeds_target() ? "OVER" : "within", 100.0 * e.target,
                e.exceeds_target() ? "; refine (solver.voxel_optical_depth, grid) or use a higher quality" : "");
  return {"error estimate", reason, effect};
}

ErrorEstimate add_error_estimate(solver::SolvedVolume& volume, const solver::SolveControl& control) {
  ErrorEstimate e = estimate_error(volume, control);
  volume.report.decisions.push_back(describe(e));
  return e;
}

}  // namespace murk::lightfield
