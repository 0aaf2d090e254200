#pragma once
// What a solve holds in memory, and how it is made to fit: each band in
// flight keeps its sweep's arrays and, where GMRES runs, a Krylov basis of
// restart + 1 whole states in double precision, which at SH order 7 on two
// million voxels is 20 GiB a band. The plan shortens the restart, then solves
// the bands one at a time, then falls back to source iteration, and refuses a
// solve that fits none of these with a clear error (SolveTooLarge), before
// anything is allocated. Internal to core/solver.

#include <cstddef>

#include "murk/core/solver/band_solver.h"

namespace murk::solver {

struct MemoryPlan {
  int bands_in_flight = 1;
  int gmres_restart = 20;  // 0: source iteration for every band
  std::size_t bytes = 0;   // the estimate of what the solve holds at its peak
  std::size_t limit = 0;   // what it may hold
};

// The estimate for this many bands in flight and this restart (0: no GMRES).
std::size_t solve_memory(const Context& ctx, int bands_in_flight, int gmres_restart);

// The first of GMRES(20), (10), (5) with every band in flight, then with one,
// then source iteration, that fits in settings.memory_limit (0: 90 % of
// base::available_memory_bytes). A fallback is a decision in the report.
// Throws SolveTooLarge when none fits.
MemoryPlan plan_memory(const Context& ctx, SolveReport& report);

}  // namespace murk::solver
