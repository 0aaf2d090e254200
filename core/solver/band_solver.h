#pragma once
// One band's transport solved for every light set (solver.cpp's worker
// threads each keep one BandSolver), and what the bands share. Internal to
// core/solver.

#include <Eigen/Core>
#include <atomic>
#include <chrono>
#include <mutex>
#include <vector>

#include "murk/core/scene/boundaries.h"
#include "murk/core/solver/direct_light.h"
#include "murk/core/solver/iteration.h"
#include "murk/core/solver/medium.h"
#include "murk/core/solver/quadrature.h"
#include "murk/core/solver/solver.h"
#include "murk/core/solver/sweep.h"

namespace murk::solver {

using Clock = std::chrono::steady_clock;

// Lights solved together. A split volume solves the vehicle lamps apart from
// the rest (the transport is linear, so the two fields add up to the whole).
struct LightSet {
  DirectLoad direct;
  bool vehicle = false;  // the vehicle lamps
  bool sky = false;      // the sky enters at the top with this set
  // Per light of `direct`: frames compute its first scattering along each ray
  // (the veil), so the stored source leaves it out. Empty: none is.
  std::vector<bool> veiled;
  // Per light of `direct`: a lamp whose veil frames compute, and so also the
  // seabed irradiance of its first scattering, per point
  // (SolvedBand::seabed_first; open sides only).
  std::vector<bool> per_point;
};

// Everything the bands share.
struct Context {
  const scene::SceneDesc* scene = nullptr;
  SolverSettings settings;
  Grid grid;
  scene::Boundaries bounds;
  Quadrature quad;
  std::vector<BandMedium> media;
  std::vector<LightSet> sets;         // solved one after another, each to its own source
  std::vector<double> seabed_albedo;  // [column * bands + band]
  std::vector<bool> skip;
  bool single_scattering = false;
  int active_bands = 1;
  int bands_in_flight = 1;  // solved at once (plan_memory)
  int gmres_restart = 20;
  const SolveControl* control = nullptr;
  Clock::time_point t0;
  std::mutex progress_mutex;
  std::atomic<int> bands_done{0};
};

// Solves bands one after another; its big arrays stay allocated between bands
// (fresh pages for every band cost more system time than the sweeps save).
class BandSolver {
 public:
  explicit BandSolver(Context& ctx) : ctx_(ctx) {}
  // Band `band` for every light set into `out`, with its report.
  void run(int band, SolvedBand& out, BandReport& rep);

 private:
  void solve_set(const LightSet& set, bool gmres, BandReport& rep);
  void tally(const LightSet& set, BandReport& rep) const;
  void check_cancel() const;
  void report_progress(int sweeps, double residual, double remaining_sweeps, double per_sweep);
  void timed_sweep(const TransportState& x, BandReport& rep);
  std::vector<double> seabed_from(const Eigen::MatrixXf& source, BandReport& rep);

  Context& ctx_;
  int band_ = 0;
  SweepSetup setup_;
  TransportState b_, x_, tx_;
  IterationScratch scratch_;
  Eigen::MatrixXf drawn_;  // the share of b_'s source that frames compute or draw themselves
  Eigen::MatrixXf per_point_;  // the per-point lamps' share of b_'s source (LightSet::per_point)
  TransportState alone_;       // a source swept without scattering (seabed_from)
  SweepResult result_;
};

}  // namespace murk::solver
