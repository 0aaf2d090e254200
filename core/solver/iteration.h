#pragma once
// The two iterations that solve one band's transport, (I - T) x = b, T being
// one sweep and the scattering after it: source iteration (one scattering
// order per sweep) and restarted GMRES (Krylov, for high albedo). They see the
// band only through Transport.

#include <functional>

#include "murk/core/solver/solver.h"
#include "murk/core/solver/sweep.h"

namespace murk::solver {

struct Transport {
  const SweepSetup& setup;
  const TransportState& b;  // the first order
  std::function<void(const TransportState& in, TransportState& out)> apply;  // out = T in
  std::function<void()> check_cancel;  // throws SolveCancelled
  std::function<void(int sweeps, double residual, double remaining_sweeps, double per_sweep)> progress;
  double tolerance = 1e-4;
  int max_orders = 1000;
  int restart = 20;  // GMRES: sweeps between restarts (its basis holds restart + 1 states)
};

// Whether a band of this scaled single-scattering albedo runs GMRES: always
// with `acceleration: gmres`, from albedo 0.8 with `auto`, where source
// iteration needs hundreds of sweeps.
inline bool uses_gmres(Acceleration acceleration, double scaled_albedo) {
  return acceleration == Acceleration::gmres || (acceleration == Acceleration::automatic && scaled_albedo >= 0.8);
}

// States the iterations work in, kept by the caller from one solve to the next.
struct IterationScratch {
  TransportState next, diff;
};

// x <- b + T x until the estimated error, relative to `scale` (the first
// order's power), is below the tolerance. Counts sweeps and residuals in rep.
void source_iteration(const Transport& t, double scale, TransportState& x, IterationScratch& scratch,
                      BandReport& rep);
// Restarted GMRES on (I - T) x = b from x.
void gmres(const Transport& t, TransportState& x, IterationScratch& scratch, BandReport& rep);

}  // namespace murk::solver
