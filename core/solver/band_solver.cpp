#include "murk/core/solver/band_solver.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "murk/core/solver/spherical_harmonics.h"

namespace murk::solver {

namespace {

constexpr double kSqrt4Pi = 3.5449077018110318;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Adds one light's first scattering (its direct beam's collisions, scattered
// by the truncated phase function) to source (ncoef x voxels): each moment of
// the directions the light travelled times chi'_l. Light that arrived along
// one direction gives Y_lm(direction); from every side, l = 0 only.
void add_first_scattering(const Context& ctx, const std::vector<double>& collided,
                          const std::vector<float>& directions, int moments, int nb, int band,
                          Eigen::MatrixXf& source) {
  const Grid& g = ctx.grid;
  const BandMedium& m = ctx.media[band];
  const int order = m.sh_order;
  if ((order + 1) * (order + 1) > moments)
    throw std::logic_error("solve: the direct load's moments stop below the solve's SH order");
  const double inv_v = 1.0 / g.volume();
  for (std::size_t v = 0; v < g.count(); ++v) {
    const double c = collided[v * nb + band];
    if (c <= 0.0) continue;
    double all = 0.0;
    for (int k = 0; k < nb; ++k) all += collided[v * nb + k];
    const std::size_t mv = m.at(v);
    const double k_t = m.sigma_t[mv];
    const double scattered = k_t > 0.0 ? m.sigma_s[mv] / k_t * c * inv_v : 0.0;
    // The moments sum every band's power; this band's light is taken to have
    // travelled the same directions.
    const double per_power = scattered / all;
    const float* y = directions.data() + v * static_cast<std::size_t>(moments);
    for (int l = 0; l <= order; ++l)
      for (int mm = -l; mm <= l; ++mm) {
        const int ci = sh_index(l, mm);
        source(ci, static_cast<Eigen::Index>(v)) +=
            static_cast<float>(per_power * m.chi(l, static_cast<Eigen::Index>(mv)) * double(y[ci]));
      }
  }
}

// The first-order state b of one light set: direct light's first scattering,
// the seabed's reflection of direct light, object reflections and the sky at the top.
// `drawn` receives the share of b's source that frames compute or draw
// themselves: the veiled lamps' first scattering (LightSet::veiled) and what
// the objects reflect of direct light, which a frame sees on their surfaces
// and would otherwise see again as a glow in the voxels before them.
// `per_point` receives the share of the lamps of LightSet::per_point.
void first_order(const Context& ctx, const LightSet& set, int band, const SweepSetup& s,
                 TransportState& b, Eigen::MatrixXf& drawn, Eigen::MatrixXf& per_point) {
  const Grid& g = ctx.grid;
  const DirectLoad& direct = set.direct;
  const int nb = direct.bands;
  b.resize(s);
  b.set_zero();
  drawn.setZero(b.source.rows(), b.source.cols());
  per_point.resize(0, 0);
  const double inv_v = 1.0 / g.volume();
  // A veiled lamp's far copies (periodic sides) stay in the solve.
  for (std::size_t i = 0; i < direct.lights.size(); ++i) {
    const LightLoad& light = direct.lights[i];
    add_first_scattering(ctx, light.collided, light.direction, light.moments, nb, band,
                         i < set.veiled.size() && set.veiled[i] ? drawn : b.source);
    if (i < set.per_point.size() && set.per_point[i]) {
      if (per_point.size() == 0) per_point.setZero(b.source.rows(), b.source.cols());
      add_first_scattering(ctx, light.collided, light.direction, light.moments, nb, band, per_point);
    }
    if (!light.far_collided.empty())
      add_first_scattering(ctx, light.far_collided, light.far_direction, light.moments, nb, band, b.source);
  }
  for (std::size_t v = 0; v < g.count(); ++v) {
    const double q = direct.object_reflected[v * nb + band];
    if (q > 0.0) drawn(0, static_cast<Eigen::Index>(v)) += static_cast<float>(q * inv_v / kSqrt4Pi);
  }
  b.source += drawn;
  const double a_col = g.voxel.x() * g.voxel.y();
  for (std::size_t c = 0; c < b.seabed.size(); ++c)
    b.seabed[c] = s.seabed_albedo[c] * direct.seabed[c * nb + band] / a_col / s.hemisphere;
  if (!set.sky) return;
  const std::size_t cols = g.columns();
  for (std::size_t d = 0; d < ctx.quad.size(); ++d) {
    const double l =
        scene::sky_radiance_in_water(*ctx.scene, ctx.bounds, band, ctx.quad.ordinates[d].omega);
    if (l > 0.0)
      for (std::size_t c = 0; c < cols; ++c) b.top_in[d * cols + c] = static_cast<float>(l);
  }
}

// A band's results must be numbers: a source, an irradiance or a tally that
// is NaN or infinite fails the solve, so that it is never written, served or
// printed as a result.
void check_finite(const SolvedBand& band, const BandReport& rep) {
  auto finite = [](const auto& values) {
    return std::all_of(values.begin(), values.end(), [](auto v) { return std::isfinite(v); });
  };
  const char* bad = !finite(band.source)                   ? "the scattered light's source"
                    : !finite(band.vehicle_source)         ? "the vehicle lamps' source"
                    : !finite(band.seabed_direct)          ? "the seabed's direct irradiance"
                    : !finite(band.seabed_diffuse)         ? "the seabed's diffuse irradiance"
                    : !finite(band.seabed_diffuse_vehicle) ? "the seabed's irradiance from the vehicle lamps"
                    : !std::isfinite(rep.emitted + rep.absorbed_water + rep.absorbed_surfaces + rep.escaped + rep.lost)
                        ? "the energy tallies"
                        : nullptr;
  if (bad)
    throw std::runtime_error("solve: " + std::string(bad) + " of band " + std::to_string(band.medium.nm) +
                             " nm is not finite (NaN or infinite): the scene's magnitudes are out of range");
}

}  // namespace

void BandSolver::run(int band, SolvedBand& out, BandReport& rep) {
  band_ = band;
  const auto t0 = Clock::now();
  const Grid& g = ctx_.grid;
  const int nb = static_cast<int>(ctx_.media.size());
  std::vector<double> albedo(ctx_.bounds.seabed ? g.columns() : 0);
  for (std::size_t c = 0; c < albedo.size(); ++c) albedo[c] = ctx_.seabed_albedo[c * nb + band_];
  setup_ = make_sweep_setup(g, ctx_.bounds, ctx_.quad, ctx_.media[band_], albedo);
  // Spare cores (fewer bands than threads) share this band's ordinates, when a
  // sweep is big enough to pay for starting threads.
  const int active = std::max(1, std::min(ctx_.active_bands, ctx_.bands_in_flight));
  if (g.count() * ctx_.quad.size() > 200000)
    setup_.threads = std::max(1, ctx_.settings.threads / active);
  const BandMedium& m = ctx_.media[band_];
  rep.max_albedo = m.max_albedo();
  const bool gmres = uses_gmres(ctx_.settings.acceleration, rep.max_albedo);
  rep.method = ctx_.single_scattering ? "single scattering"
               : gmres                ? "gmres"
                                      : "source iteration";
  out.medium = m;
  out.seabed_albedo = albedo;
  out.seabed_direct.assign(albedo.size(), 0.0);
  out.seabed_diffuse.assign(albedo.size(), 0.0);
  Eigen::MatrixXf all_orders =
      Eigen::MatrixXf::Zero(setup_.ncoef, static_cast<Eigen::Index>(g.count()));
  bool converged = !ctx_.single_scattering;
  for (const LightSet& set : ctx_.sets) {
    rep.converged = false;
    solve_set(set, gmres, rep);
    converged = converged && rep.converged;
    for (std::size_t c = 0; c < albedo.size(); ++c) {
      out.seabed_direct[c] += set.direct.seabed[c * nb + band_] / (g.voxel.x() * g.voxel.y());
      out.seabed_diffuse[c] += result_.seabed_in[c];
    }
    all_orders += tx_.source;
    // What frames compute or draw themselves is left out (first_order's
    // `drawn`). The vehicle lamps' set leaves out its whole first order.
    Eigen::MatrixXf& stored = tx_.source;
    stored -= set.vehicle ? b_.source : drawn_;
    if (set.vehicle) {
      out.vehicle_source.assign(stored.data(), stored.data() + stored.size());
      out.seabed_diffuse_vehicle = result_.seabed_in;
    } else {
      out.source.assign(stored.data(), stored.data() + stored.size());
    }
    if (per_point_.size() > 0) {
      auto& first = set.vehicle ? out.seabed_first_vehicle : out.seabed_first;
      first = seabed_from(per_point_, rep);
    }
  }
  // Both or neither: the renderer subtracts each from its columns.
  if (!out.seabed_first.empty() || !out.seabed_first_vehicle.empty()) {
    out.seabed_first.resize(albedo.size(), 0.0);
    if (!out.seabed_diffuse_vehicle.empty()) out.seabed_first_vehicle.resize(albedo.size(), 0.0);
  }
  rep.converged = converged;
  // SH ringing (a strongly back- or forward-peaked phase function at a low
  // order) can leave a column's diffuse irradiance slightly below zero; light
  // cannot be, and the renderer would light the seabed with it.
  for (auto* e : {&out.seabed_diffuse, &out.seabed_diffuse_vehicle})
    for (double& v : *e) v = std::max(v, 0.0);
  // Ringing: the share of the whole source (every light, every order) that is
  // negative at the ordinates.
  result_.source_at.noalias() = all_orders.transpose() * setup_.eval.transpose();
  const Eigen::MatrixXf& at = result_.source_at;
  double neg = 0.0, total = 0.0;
  for (Eigen::Index d = 0; d < at.cols(); ++d) {
    const double w = ctx_.quad.ordinates[static_cast<std::size_t>(d)].weight;
    for (Eigen::Index v = 0; v < at.rows(); ++v) {
      const double val = at(v, d);
      total += w * std::abs(val);
      if (val < 0.0) neg -= w * val;
    }
  }
  rep.negative_source_fraction = total > 0.0 ? neg / total : 0.0;
  rep.seconds = seconds_since(t0);
  check_finite(out, rep);
}

// Solves one light set: leaves b + T x (all orders) in tx_, its first order
// in b_ and the last sweep in result_, and adds the set's energy tallies.
void BandSolver::solve_set(const LightSet& set, bool gmres, BandReport& rep) {
  first_order(ctx_, set, band_, setup_, b_, drawn_, per_point_);
  const double scale = std::max(b_.power(setup_), 1e-300);
  x_ = b_;
  tx_.resize(setup_);
  if (!ctx_.single_scattering) {
    const Transport t{setup_,
                      b_,
                      [&](const TransportState& in, TransportState& out) {
                        timed_sweep(in, rep);
                        scatter(setup_, result_, out);
                      },
                      [&] { check_cancel(); },
                      [&](int sweeps, double residual, double remaining, double per_sweep) {
                        report_progress(sweeps, residual, remaining, per_sweep);
                      },
                      ctx_.settings.tolerance,
                      ctx_.settings.max_orders,
                      ctx_.gmres_restart};
    if (gmres)
      solver::gmres(t, x_, scratch_, rep);
    else
      source_iteration(t, scale, x_, scratch_, rep);
  }
  // A last sweep with the converged sources gives the tallies; b + T x is the
  // stored source (the sum of all orders).
  timed_sweep(x_, rep);
  ++rep.sweeps;
  scatter(setup_, result_, tx_);
  tx_.axpy(1.0f, b_);
  tally(set, rep);
}

// The set's energy: emitted (lights and sky), absorbed in the water and by
// the surfaces, escaped, and lost to the planner's cuts.
void BandSolver::tally(const LightSet& set, BandReport& rep) const {
  const Grid& g = ctx_.grid;
  const int nb = set.direct.bands;
  const DirectTallies& dt = set.direct.tallies[band_];
  const BandMedium& m = ctx_.media[band_];
  double direct_absorbed = 0.0;
  for (const auto& light : set.direct.lights)
    for (std::size_t v = 0; v < g.count(); ++v) {
      const std::size_t mv = m.at(v);
      const double collided =
          light.collided[v * nb + band_] + (light.far_collided.empty() ? 0.0 : light.far_collided[v * nb + band_]);
      if (m.sigma_t[mv] > 0.0) direct_absorbed += collided * m.sigma_a[mv] / m.sigma_t[mv];
    }
  double seabed_direct_absorbed = 0.0;
  for (std::size_t c = 0; c < setup_.seabed_albedo.size(); ++c)
    seabed_direct_absorbed += (1.0 - setup_.seabed_albedo[c]) * set.direct.seabed[c * nb + band_];
  const double a_col = g.voxel.x() * g.voxel.y();
  double sky = 0.0;
  for (std::size_t d = 0; d < ctx_.quad.size(); ++d) {
    const auto& o = ctx_.quad.ordinates[d];
    double s = 0.0;
    for (std::size_t c = 0; c < g.columns(); ++c) s += double(b_.top_in[d * g.columns() + c]);
    sky += s * std::abs(o.omega.z()) * o.weight * a_col;
  }
  rep.emitted += dt.emitted + sky;
  rep.absorbed_water += direct_absorbed + result_.absorbed;
  rep.absorbed_surfaces += seabed_direct_absorbed + result_.seabed_absorbed + dt.objects_absorbed;
  rep.escaped += dt.escaped + result_.escaped;
  rep.lost += dt.lost;
}

void BandSolver::check_cancel() const {
  if (ctx_.control && ctx_.control->cancel && ctx_.control->cancel->load())
    throw SolveCancelled();
}

void BandSolver::report_progress(int sweeps, double residual, double remaining_sweeps, double per_sweep) {
  if (!ctx_.control || !ctx_.control->on_progress) return;
  std::lock_guard lock(ctx_.progress_mutex);
  Progress p;
  p.band = band_;
  p.bands = static_cast<int>(ctx_.media.size());
  p.sweep = sweeps;
  p.residual = residual;
  p.elapsed = seconds_since(ctx_.t0);
  const int left_bands = p.bands - ctx_.bands_done.load() - 1;
  p.remaining =
      std::max(0.0, remaining_sweeps) * per_sweep +
      left_bands * per_sweep * (sweeps + remaining_sweeps) / std::max(1, ctx_.settings.threads);
  ctx_.control->on_progress(p);
}

// The seabed irradiance that `source` brings without scattering: swept, then
// handed over at the periodic sides and the water surface until what is left
// is negligible (frames' per-point veil follows the same paths).
std::vector<double> BandSolver::seabed_from(const Eigen::MatrixXf& source, BandReport& rep) {
  const std::size_t cols = ctx_.grid.columns();
  std::vector<double> seabed(ctx_.bounds.seabed ? cols : 0, 0.0);
  alone_.resize(setup_);
  alone_.set_zero();
  alone_.source = source;
  const double start = std::max(alone_.power(setup_), 1e-300);
  constexpr int kMaxHandOvers = 64;
  for (int pass = 0; pass < kMaxHandOvers; ++pass) {
    timed_sweep(alone_, rep);
    for (std::size_t c = 0; c < seabed.size(); ++c) seabed[c] += result_.seabed_in[c];
    alone_.set_zero();
    hand_over(setup_, result_, alone_);
    if (alone_.power(setup_) < 1e-6 * start) break;
  }
  return seabed;
}

void BandSolver::timed_sweep(const TransportState& x, BandReport& rep) {
  const auto t = Clock::now();
  sweep(setup_, x, result_);
  rep.sweep_seconds += seconds_since(t);
}

}  // namespace murk::solver
