#include "murk/core/solver/memory_plan.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "murk/core/base/memory.h"
#include "murk/core/solver/spherical_harmonics.h"

namespace murk::solver {

namespace {

constexpr int kRestarts[] = {20, 10, 5};

double gib(std::size_t bytes) { return double(bytes) / double(1ull << 30); }

std::string fmt_gib(std::size_t bytes) {
  std::ostringstream os;
  os.precision(3);
  os << gib(bytes) << " GiB";
  return os.str();
}

// Whether any band the solve runs would use GMRES (BandSolver::run's choice).
bool any_gmres(const Context& ctx) {
  if (ctx.single_scattering) return false;
  for (std::size_t b = 0; b < ctx.media.size(); ++b)
    if (!ctx.skip[b] && uses_gmres(ctx.settings.acceleration, ctx.media[b].max_albedo())) return true;
  return false;
}

// Values in one flat state (iteration.cpp's flatten): the source's moments,
// the seabed, and the inflows at the top and, with periodic sides, the sides.
std::size_t flat_state_values(const Context& ctx) {
  const Grid& g = ctx.grid;
  const std::size_t ncoef = std::size_t(sh_count(ctx.settings.sh_order));
  std::size_t faces = g.columns();
  if (ctx.bounds.periodic_x) faces += std::size_t(g.ny) * g.nz;
  if (ctx.bounds.periodic_y) faces += std::size_t(g.nx) * g.nz;
  return g.count() * ncoef + g.columns() + ctx.quad.size() * faces;
}

}  // namespace

std::size_t solve_memory(const Context& ctx, int bands_in_flight, int gmres_restart) {
  const Grid& g = ctx.grid;
  const std::size_t voxels = g.count(), ncoef = std::size_t(sh_count(ctx.settings.sh_order));
  const std::size_t bands = ctx.media.size();
  // Per band in flight (BandSolver): the source and mean radiance at every
  // ordinate, and ten sources' moments (b, x, T x, the scratch, the last
  // sweep's moments, every order's sum, what frames draw, the per-point share).
  std::size_t per_band = voxels * (2 * ctx.quad.size() + 10 * ncoef) * sizeof(float);
  // GMRES: restart + 1 basis vectors, and b, x, A x, the residual and the next
  // vector, each a flat state in double.
  if (gmres_restart > 0) per_band += std::size_t(gmres_restart + 6) * flat_state_values(ctx) * sizeof(double);
  // Shared: every band's result (its sources), per-voxel water, direct loads.
  std::size_t shared = bands * voxels * ncoef * sizeof(float);
  for (const auto& m : ctx.media)
    if (m.stride > 0) shared += voxels * (5 + std::size_t(m.sh_order) + 1) * sizeof(double);
  for (const auto& set : ctx.sets)
    for (const auto& l : set.direct.lights)
      shared += (l.collided.size() + l.far_collided.size()) * sizeof(double) +
                (l.direction.size() + l.far_direction.size()) * sizeof(float);
  return per_band * std::size_t(std::max(1, bands_in_flight)) + shared;
}

MemoryPlan plan_memory(const Context& ctx, SolveReport& report) {
  MemoryPlan p;
  p.limit = ctx.settings.memory_limit > 0 ? ctx.settings.memory_limit
                                          : std::size_t(0.9 * double(base::available_memory_bytes()));
  const int active = static_cast<int>(std::count(ctx.skip.begin(), ctx.skip.end(), false));
  const int all = std::max(1, std::min(active, std::max(1, ctx.settings.threads)));
  const bool gmres = any_gmres(ctx);
  auto fits = [&](int in_flight, int restart) {
    p.bands_in_flight = in_flight;
    p.gmres_restart = restart;
    p.bytes = solve_memory(ctx, in_flight, restart);
    return p.bytes <= p.limit;
  };
  const std::size_t wanted = solve_memory(ctx, all, gmres ? kRestarts[0] : 0);
  bool ok = false;
  if (gmres) {
    for (int in_flight : {all, 1}) {
      for (int restart : kRestarts)
        if ((ok = fits(in_flight, restart))) break;
      if (ok || all == 1) break;
    }
  }
  if (!ok)
    for (int in_flight : {all, 1})
      if ((ok = fits(in_flight, 0))) break;
  if (!ok) {
    std::ostringstream os;
    os << "the solve needs about " << fmt_gib(p.bytes) << " (" << ctx.grid.count() << " voxels, "
       << ctx.quad.size() << " ordinates, SH order " << ctx.settings.sh_order << ", one band at a time, no GMRES); "
       << fmt_gib(p.limit) << " is available: lower the quality, the grid or the SH order";
    throw SolveTooLarge(os.str());
  }
  if (p.bytes < wanted || (gmres && p.gmres_restart == 0)) {
    std::ostringstream why, effect;
    why << "it would hold about " << fmt_gib(wanted) << " at its fastest, and " << fmt_gib(p.limit)
        << " is available";
    if (p.gmres_restart > 0) effect << "GMRES restarted every " << p.gmres_restart << " sweeps";
    else if (gmres) effect << "source iteration instead of GMRES (slower to converge at high albedo)";
    else effect << "source iteration";
    effect << ", " << (p.bands_in_flight == 1 ? "one band at a time" : "every band at once") << ": about "
           << fmt_gib(p.bytes);
    report.decisions.push_back({"memory", why.str(), effect.str()});
  }
  if (!gmres) p.gmres_restart = 0;
  return p;
}

}  // namespace murk::solver
