#include "murk/core/solver/iteration.h"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

namespace murk::solver {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Flat views of a state for GMRES.
std::size_t flat_size(const TransportState& x) {
  return std::size_t(x.source.size()) + x.seabed.size() + x.top_in.size() + x.x_in.size() + x.y_in.size();
}
void flatten(const TransportState& x, Eigen::VectorXd& f) {
  f.resize(static_cast<Eigen::Index>(flat_size(x)));
  Eigen::Index i = 0;
  for (Eigen::Index k = 0; k < x.source.size(); ++k) f[i++] = x.source.data()[k];
  for (double v : x.seabed) f[i++] = v;
  for (float v : x.top_in) f[i++] = v;
  for (float v : x.x_in) f[i++] = v;
  for (float v : x.y_in) f[i++] = v;
}
void unflatten(const Eigen::VectorXd& f, TransportState& x) {
  Eigen::Index i = 0;
  for (Eigen::Index k = 0; k < x.source.size(); ++k) x.source.data()[k] = static_cast<float>(f[i++]);
  for (double& v : x.seabed) v = f[i++];
  for (float& v : x.top_in) v = static_cast<float>(f[i++]);
  for (float& v : x.x_in) v = static_cast<float>(f[i++]);
  for (float& v : x.y_in) v = static_cast<float>(f[i++]);
}

// The decay ratio of the changes in the sweeps before they reached `floor`: over
// the decade from 100 to 10 times it, or the one sweep that crossed it; 0 when
// there is no earlier sweep to compare with.
double clean_decay(const std::vector<double>& changes, double floor) {
  int from = -1, to = -1;
  for (int i = 0; i < static_cast<int>(changes.size()); ++i) {
    if (from < 0 && changes[i] <= 100.0 * floor) from = i;
    if (to < 0 && changes[i] <= 10.0 * floor) to = i;
  }
  if (to < 1) return 0.0;
  if (to == from) return changes[to] / changes[to - 1];
  return std::pow(changes[to] / changes[from], 1.0 / (to - from));
}

}  // namespace

// The error left after order n is about the last change over (1 - rho), rho
// the observed decay ratio. Single precision leaves a floor under the change
// (a sweep of a converged state returns it to within a few ulps), where the
// observed ratio tends to 1 and that estimate stops falling. So when no sweep
// has set a new smallest change for kStall sweeps, far below the first ones,
// the iteration stops: the error is then the smallest change over (1 - rho),
// with the rho seen while the changes were still falling cleanly.
void source_iteration(const Transport& t, double scale, TransportState& x, IterationScratch& scratch,
                      BandReport& rep) {
  constexpr int kStall = 10;
  TransportState& next = scratch.next;
  TransportState& diff = scratch.diff;
  next.resize(t.setup);
  diff.resize(t.setup);
  double last_change = 0.0, min_change = HUGE_VAL, max_change = 0.0;
  int since_min = 0;
  std::vector<double> changes;
  const auto t0 = Clock::now();
  for (int n = 0; n < t.max_orders; ++n) {
    t.check_cancel();
    t.apply(x, next);       // T x
    next.axpy(1.0f, t.b);   // b + T x
    diff.assign_difference(next, x);
    const double change = diff.power(t.setup) / scale;
    const double rho = last_change > 0.0 ? std::clamp(change / last_change, 0.0, 0.999) : 0.5;
    double error = change / (1.0 - rho);
    last_change = change;
    changes.push_back(change);
    since_min = change < min_change ? 0 : since_min + 1;
    min_change = std::min(min_change, change);
    max_change = std::max(max_change, change);
    // Only far below where the changes started: early sweeps can rise for a
    // while (light building up around periodic sides) without being a floor.
    const bool stalled = since_min >= kStall && min_change < 1e-4 * max_change;
    if (stalled) {
      const double clean = std::min(clean_decay(changes, min_change), 0.999);
      error = clean > 0.0 ? min_change / (1.0 - clean) : HUGE_VAL;
    }
    std::swap(x, next);
    ++rep.sweeps;
    rep.residuals.push_back(error);
    const double per_sweep = seconds_since(t0) / rep.sweeps;
    const double remaining =
        error > t.tolerance && rho > 0.0 && rho < 1.0 ? std::log(t.tolerance / error) / std::log(rho) : 0.0;
    t.progress(rep.sweeps, error, remaining, per_sweep);
    if ((n >= 1 && error < t.tolerance) || change == 0.0) {
      rep.converged = true;
      return;
    }
    if (stalled) return;
  }
}

void gmres(const Transport& t, TransportState& x, IterationScratch& scratch, BandReport& rep) {
  const int restart = std::max(1, t.restart);
  TransportState& tmp = scratch.next;
  TransportState& tx = scratch.diff;
  tmp.resize(t.setup);
  tx.resize(t.setup);
  Eigen::VectorXd bvec, xvec;
  flatten(t.b, bvec);
  flatten(x, xvec);
  const double bnorm = std::max(bvec.norm(), 1e-300);
  auto apply = [&](const Eigen::VectorXd& in, Eigen::VectorXd& out) {
    t.check_cancel();
    unflatten(in, tmp);
    t.apply(tmp, tx);
    flatten(tx, out);
    out = in - out;
    ++rep.sweeps;
  };
  const auto t0 = Clock::now();
  Eigen::VectorXd ax;
  while (rep.sweeps < t.max_orders) {
    apply(xvec, ax);
    Eigen::VectorXd r = bvec - ax;
    double beta = r.norm();
    rep.residuals.push_back(beta / bnorm);
    if (beta / bnorm < t.tolerance) {
      rep.converged = true;
      break;
    }
    std::vector<Eigen::VectorXd> v;
    v.push_back(r / beta);
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(restart + 1, restart);
    Eigen::VectorXd cs = Eigen::VectorXd::Zero(restart), sn = Eigen::VectorXd::Zero(restart);
    Eigen::VectorXd e = Eigen::VectorXd::Zero(restart + 1);
    e[0] = beta;
    int k = 0;
    for (; k < restart && rep.sweeps < t.max_orders; ++k) {
      Eigen::VectorXd w;
      apply(v[k], w);
      for (int i = 0; i <= k; ++i) {  // modified Gram-Schmidt
        h(i, k) = w.dot(v[i]);
        w -= h(i, k) * v[i];
      }
      h(k + 1, k) = w.norm();
      for (int i = 0; i < k; ++i) {  // earlier Givens rotations
        const double g = cs[i] * h(i, k) + sn[i] * h(i + 1, k);
        h(i + 1, k) = -sn[i] * h(i, k) + cs[i] * h(i + 1, k);
        h(i, k) = g;
      }
      const double den = std::hypot(h(k, k), h(k + 1, k));
      cs[k] = den > 0.0 ? h(k, k) / den : 1.0;
      sn[k] = den > 0.0 ? h(k + 1, k) / den : 0.0;
      h(k, k) = den;
      h(k + 1, k) = 0.0;
      e[k + 1] = -sn[k] * e[k];
      e[k] = cs[k] * e[k];
      const double res = std::abs(e[k + 1]) / bnorm;
      rep.residuals.push_back(res);
      const double per_sweep = seconds_since(t0) / rep.sweeps;
      t.progress(rep.sweeps, res, res > t.tolerance ? 5.0 : 0.0, per_sweep);
      if (res < t.tolerance || h(k, k) == 0.0) {
        ++k;
        break;
      }
      const double wn = w.norm();
      v.push_back(wn > 0.0 ? Eigen::VectorXd(w / wn) : w);
    }
    // Solve the small triangular system and update x.
    Eigen::VectorXd yk = h.topLeftCorner(k, k).triangularView<Eigen::Upper>().solve(e.head(k));
    for (int i = 0; i < k; ++i) xvec += yk[i] * v[i];
    if (!rep.residuals.empty() && rep.residuals.back() < t.tolerance) {
      rep.converged = true;
      break;
    }
  }
  unflatten(xvec, x);
}

}  // namespace murk::solver
