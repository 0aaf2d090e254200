#pragma once
// An a-posteriori estimate of a solve's discretisation error (issue 16). The
// band nearest 500 nm is solved twice more, everything else as the solve was
// set: on a grid with half the voxels along each refined axis, and with about
// half the directions. Irradiances at fixed points are compared. The step
// scheme is first order in voxel size, so the grid's share is about the first
// difference over (ratio - 1) (Richardson extrapolation); the directions'
// share is taken as the second difference whole (docs/solver.md). Neither the
// SH order's share nor what frames add is estimated.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "murk/core/solver/solver.h"

namespace murk::lightfield {

struct ErrorEstimate {
  bool done = false;
  std::string why_not;  // when not done
  double nm = 0.0;      // the band compared
  // The whole domain's voxel counts: the solve's, and the coarse solve's.
  std::array<int, 3> grid{}, coarse_grid{};
  std::string quadrature, sparse_quadrature;  // the solve's directions, and the fewer ones
  // Relative errors (L1 over the points, each quantity apart, the largest kept)
  // of E_d 2 cm above the seabed under a 3 x 3 lattice of the solved grid, and
  // of E_d, E_u and E_0 at that lattice a third and two thirds up; the grid's
  // share and the directions' share.
  double grid_seabed = 0.0, grid_water = 0.0;
  double directions_seabed = 0.0, directions_water = 0.0;
  double target = 0.0;  // the quality preset's promise
  double seconds = 0.0;
  double seabed() const { return grid_seabed + directions_seabed; }
  double water() const { return grid_water + directions_water; }
  double worst() const { return seabed() > water() ? seabed() : water(); }
  bool exceeds_target() const { return done && worst() > target; }
};

// The estimate for a solved volume (as solve() returned it: its report holds
// the settings). Cancellable through `control`, as a solve is.
ErrorEstimate estimate_error(const solver::SolvedVolume& volume, const solver::SolveControl& control = {});
// The same at given points: E_d at `seabed_points`, E_d, E_u and E_0 at
// `water_points` (where a user's frames or probes look).
ErrorEstimate estimate_error(const solver::SolvedVolume& volume, const std::vector<Eigen::Vector3d>& seabed_points,
                             const std::vector<Eigen::Vector3d>& water_points, const solver::SolveControl& control = {});

// The estimate as a decision of the solve report.
solver::Decision describe(const ErrorEstimate& estimate);

// estimate_error, with its decision appended to volume.report.
ErrorEstimate add_error_estimate(solver::SolvedVolume& volume, const solver::SolveControl& control = {});

}  // namespace murk::lightfield
