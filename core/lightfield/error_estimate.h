#pragma once
// An a-posteriori estimate of a solve's grid error (issue 16). The band nearest
// 500 nm is solved again on a grid with half the voxels along each refined
// axis, everything else as the solve was set, and irradiances at fixed points
// of both volumes are compared. The step scheme is first order in voxel size,
// so the solve's own error is about the difference over (ratio - 1)
// (Richardson extrapolation; docs/solver.md). It estimates the grid's share of
// the error only: not the SH order's or the directions', nor what frames add.

#include <array>
#include <string>

#include "murk/core/solver/solver.h"

namespace murk::lightfield {

struct ErrorEstimate {
  bool done = false;
  std::string why_not;  // when not done
  double nm = 0.0;      // the band compared
  // The whole domain's voxel counts: the solve's, and the second solve's.
  std::array<int, 3> grid{}, coarse_grid{};
  // Relative errors (L1 over the points, each quantity apart, the largest kept):
  double seabed = 0.0;  // E_d 2 cm above the seabed under a 3 x 3 lattice of the solved grid
  double water = 0.0;   // E_d, E_u and E_0 at that lattice, a third and two thirds up
  double target = 0.0;  // the quality preset's promise
  double seconds = 0.0;
  double worst() const { return seabed > water ? seabed : water; }
  bool exceeds_target() const { return done && worst() > target; }
};

// The estimate for a solved volume (as solve() returned it: its report holds
// the settings). Cancellable through `control`, as a solve is.
ErrorEstimate estimate_error(const solver::SolvedVolume& volume, const solver::SolveControl& control = {});

// The estimate as a decision of the solve report.
solver::Decision describe(const ErrorEstimate& estimate);

// estimate_error, with its decision appended to volume.report.
ErrorEstimate add_error_estimate(solver::SolvedVolume& volume, const solver::SolveControl& control = {});

}  // namespace murk::lightfield
