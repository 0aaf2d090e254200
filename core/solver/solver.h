#pragma once
// The discrete-ordinates solve: plan what the scene needs, load the medium with
// direct light, iterate scattering orders (or GMRES on the same operator) band
// by band, and keep the result as per-voxel spherical-harmonic sources.

#include <atomic>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "murk/core/scene/scene_desc.h"
#include "murk/core/solver/grid.h"
#include "murk/core/solver/medium.h"
#include "murk/core/solver/quadrature.h"

namespace murk::solver {

enum class Acceleration { none, gmres, automatic };

// The settings after the quality preset and the scene's overrides.
struct SolverSettings {
  std::array<int, 3> grid{20, 20, 20};
  scene::QuadratureKind quadrature = scene::QuadratureKind::level_symmetric;
  int sn_order = 8, polar = 8, azimuthal = 16;
  int sh_order = 5;
  double tolerance = 1e-4;
  int max_orders = 1000;
  bool delta_m = true;
  Acceleration acceleration = Acceleration::automatic;
  int threads = 0;         // 0: all cores
  // Bytes the solve may hold; 0: 90 % of what the machine has available
  // (base::available_memory_bytes). The solve fits itself in or refuses
  // (memory_plan.h). Not stored.
  std::size_t memory_limit = 0;
  int rays_per_patch = 4;  // direct-light rays per boundary cell, per axis
  bool plan = true;        // let the planner skip what the scene does not need
  // What set the grid (resolve_settings): the largest scaled extinction K' of
  // the water (1/m, any band and voxel), the voxel optical depth asked for,
  // the one the grid reaches (K' times the longest voxel side), and whether
  // the preset's voxel budget stopped it short.
  double extinction_max = 0.0, voxel_optical_depth_target = 0.0, voxel_optical_depth = 0.0;
  bool grid_budget_bound = false;
  // What set the directions and the SH order: the water's largest
  // single-scattering albedo (unscaled, any band and voxel), and whether it
  // reached the preset's `diffuse_albedo` (resolve_settings).
  double albedo_max = 0.0;
  bool diffuse = false;
  bool laterally_uniform = false;  // a periodic slab: only depth is refined
  // Solve the vehicle lamps' light apart from the other lights, so that frames
  // can move it with the vehicle (docs/renderer.md). Costs a second solve per
  // band when the scene has both.
  bool split_vehicle_lamps = true;
  // Leave the world lamps' first scattering out of the stored source: frames
  // compute it along each ray with the exact phase function, which no SH order
  // carries in forward-peaked water (docs/solver.md).
  bool split_world_lamps = true;
  // Periodic sides: how many cells of a veiled lamp's copies around a point
  // the veil computes exactly; the farther copies' first scattering stays in
  // the solve. -1: the planner's rule (decide_splits, docs/solver.md).
  int veil_cells = -1;
  // Leave the sun's first scattering out of the stored source too: frames
  // compute it along each ray with the exact phase function, whose backward
  // lobe SH order 1 cannot carry (docs/solver.md). Uniform water only.
  bool split_sun = true;
  // Solve only this band (an index into the scene's wavelengths) and skip the
  // rest: the error estimate's second solve. -1: every band. Not stored.
  int only_band = -1;
};

// Preset values, then the scene's overrides. The SH order is capped at what the
// quadrature integrates.
SolverSettings resolve_settings(const scene::SceneDesc& scene);

Quadrature make_quadrature(const SolverSettings& s);

// One decision of the planner: what it did, why, and what it costs in accuracy.
struct Decision {
  std::string what, reason, effect;
};

struct BandReport {
  double nm = 0.0;
  bool skipped = false;
  std::string method;  // "source iteration", "gmres", "single scattering"
  int sweeps = 0;      // transport sweeps (one scattering order each in source iteration)
  std::vector<double> residuals;  // after each sweep
  bool converged = false;
  double seconds = 0.0;
  double sweep_seconds = 0.0;  // of which in transport sweeps (including the SH matrix products)
  // Energy balance, W: emitted = absorbed_water + absorbed_surfaces + escaped (+ lost).
  double emitted = 0, absorbed_water = 0, absorbed_surfaces = 0, escaped = 0, lost = 0;
  double balance_error() const {
    return emitted > 0.0 ? (emitted - absorbed_water - absorbed_surfaces - escaped - lost) / emitted
                         : 0.0;
  }
  double negative_source_fraction = 0.0;  // SH ringing, clamped at evaluation
  double max_albedo = 0.0;                // scaled single-scattering albedo
};

struct SolveReport {
  SolverSettings settings;
  std::string quadrature;
  std::size_t voxels = 0, ordinates = 0;
  std::vector<Decision> decisions;
  std::vector<BandReport> bands;
  double seconds = 0.0;
  double media_seconds = 0.0, direct_seconds = 0.0;  // where the time went before the bands
  std::size_t memory_bytes = 0;                      // peak of the big arrays, estimated
  std::string text() const;                          // the human-readable report
};

// The solved light field, as the renderer and probes use it.
struct SolvedBand {
  BandMedium medium;
  bool skipped = false;
  // ncoef x voxels (column-major): SH moments of the source G, all orders. In a
  // split volume (SolvedVolume::vehicle_split) only the lights that stay put
  // (world lamps, sun, sky); empty when there are none. With world_split, the
  // world lamps' first scattering is left out.
  std::vector<float> source;
  // Split volumes only: the vehicle lamps' source beyond their first
  // scattering (orders >= 2, with what the seabed and objects send back), same
  // layout. Their first scattering is left to the renderer, per frame.
  std::vector<float> vehicle_source;
  std::vector<double> seabed_direct;   // irradiance per column, W/m^2, every light
  std::vector<double> seabed_diffuse;  // irradiance per column, W/m^2, every light
  std::vector<double>
      seabed_diffuse_vehicle;         // split volumes: the vehicle lamps' share of seabed_diffuse
  // The share of seabed_diffuse (and of seabed_diffuse_vehicle) that the
  // veiled lamps' first scattering brings, as the grid resolves it: frames
  // compute that light per point instead of from the columns' means. Empty
  // when no lamp is veiled, and with periodic sides.
  std::vector<double> seabed_first, seabed_first_vehicle;
  std::vector<double> seabed_albedo;  // per column
};

struct SolvedVolume {
  scene::SceneDesc scene;  // as given: lights and geometry for the renderer
  Grid grid;
  std::string quadrature;
  int sh_order = 0;
  // The stored sources leave out what the objects reflect of direct light:
  // frames see it on the objects' surfaces.
  // The vehicle lamps' light is kept apart: `source` holds the other lights,
  // `vehicle_source` the lamps' orders >= 2 (solved at scene.vehicle).
  bool vehicle_split = false;
  // `source` leaves out the world lamps' first scattering (orders >= 2 of
  // theirs, every order of the sun and sky); frames compute it along rays.
  bool world_split = false;
  // `source` leaves out the sun's first scattering; frames compute it along rays.
  bool sun_split = false;
  // Periodic sides: `source` leaves out the veiled lamps' first scattering from
  // their copies within veil_cells cells of each point (the lamp itself is
  // cell 0) and keeps the farther copies'. Frames integrate the same copies.
  int veil_cells = 0;
  std::vector<SolvedBand> bands;
  SolveReport report;
};

struct Progress {
  int band = 0, bands = 0;
  int sweep = 0;
  double residual = 0.0;
  double elapsed = 0.0, remaining = 0.0;  // seconds; remaining is an estimate
};

struct SolveControl {
  std::function<void(const Progress&)> on_progress;  // called from worker threads, serialised
  const std::atomic<bool>* cancel = nullptr;
};

class SolveCancelled : public std::runtime_error {
 public:
  SolveCancelled() : std::runtime_error("solve cancelled") {}
};

// The solve would not fit in memory even one band at a time by source
// iteration; thrown before its big arrays are allocated.
class SolveTooLarge : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

SolvedVolume solve(const scene::SceneDesc& scene, const SolverSettings& settings, const SolveControl& control = {});

}  // namespace murk::solver
