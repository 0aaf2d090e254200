#include "murk/core/solver/sweep.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <thread>

#include "murk/core/optics/interface.h"
#include "murk/core/solver/spherical_harmonics.h"

namespace murk::solver {

namespace {
constexpr double kSqrt4Pi = 3.5449077018110318;  // sqrt(4 pi)

int l_of(int c) { return static_cast<int>(std::sqrt(static_cast<double>(c))); }
}  // namespace

SweepSetup make_sweep_setup(const Grid& g, const scene::Boundaries& b, const Quadrature& q,
                            const BandMedium& m, const std::vector<double>& seabed_albedo) {
  SweepSetup s;
  s.grid = &g;
  s.bounds = &b;
  s.quad = &q;
  s.medium = &m;
  s.ncoef = sh_count(m.sh_order);
  const int nd = static_cast<int>(q.size());
  s.eval.resize(nd, s.ncoef);
  s.project.resize(s.ncoef, nd);
  std::vector<double> y(static_cast<std::size_t>(s.ncoef));
  std::vector<double> qsum(static_cast<std::size_t>(s.ncoef), 0.0);
  Eigen::MatrixXd e(nd, s.ncoef);
  for (int d = 0; d < nd; ++d) {
    eval_sh(m.sh_order, q.ordinates[d].omega, y);
    for (int c = 0; c < s.ncoef; ++c) {
      e(d, c) = y[c];
      s.project(c, d) = static_cast<float>(q.ordinates[d].weight * y[c]);
      qsum[c] += q.ordinates[d].weight * y[c];
    }
  }
  // Shift each coefficient's column by a constant so that the quadrature
  // integrates it exactly (sum_m w_m Y_c = sqrt(4 pi) for c = 0, else 0): then
  // the discrete scattering conserves energy exactly, as a renormalised phase
  // matrix would.
  for (int c = 0; c < s.ncoef; ++c) {
    const double shift = (qsum[c] - (c == 0 ? kSqrt4Pi : 0.0)) / (4.0 * std::numbers::pi);
    for (int d = 0; d < nd; ++d) s.eval(d, c) = static_cast<float>(e(d, c) - shift);
  }
  s.mirror.assign(static_cast<std::size_t>(nd), -1);
  for (int d = 0; d < nd; ++d) {
    Eigen::Vector3d r = q.ordinates[d].omega;
    r.z() = -r.z();
    for (int o = 0; o < nd; ++o)
      if ((q.ordinates[o].omega - r).norm() < 1e-9) s.mirror[d] = o;
  }
  s.surface_reflectance.assign(static_cast<std::size_t>(nd), 0.0);
  if (b.water_surface)
    for (int d = 0; d < nd; ++d)
      if (q.ordinates[d].omega.z() > 0.0)
        s.surface_reflectance[d] =
            optics::fresnel_reflectance(q.ordinates[d].omega.z(), b.water_index, 1.0);
  s.seabed_albedo = seabed_albedo;
  const auto [lo, hi] = std::minmax_element(m.sigma_t.begin(), m.sigma_t.end());
  s.closure.reserve(static_cast<std::size_t>(nd));
  for (const auto& o : q.ordinates)
    s.closure.emplace_back(std::array<double, 3>{std::abs(o.omega.x()) / g.voxel.x(), std::abs(o.omega.y()) / g.voxel.y(),
                                                 std::abs(o.omega.z()) / g.voxel.z()},
                           *lo, *hi);
  s.hemisphere = 0.0;
  for (const auto& o : q.ordinates)
    if (o.omega.z() > 0.0) s.hemisphere += o.weight * o.omega.z();
  return s;
}

void TransportState::resize(const SweepSetup& s) {
  const Grid& g = *s.grid;
  const std::size_t nd = s.quad->size();
  source.resize(s.ncoef, static_cast<Eigen::Index>(g.count()));
  seabed.assign(s.bounds->seabed ? g.columns() : 0, 0.0);
  top_in.assign(nd * g.columns(), 0.0f);
  x_in.assign(s.bounds->periodic_x ? nd * g.ny * g.nz : 0, 0.0f);
  y_in.assign(s.bounds->periodic_y ? nd * g.nx * g.nz : 0, 0.0f);
}

void TransportState::set_zero() {
  source.setZero();
  std::fill(seabed.begin(), seabed.end(), 0.0);
  std::fill(top_in.begin(), top_in.end(), 0.0f);
  std::fill(x_in.begin(), x_in.end(), 0.0f);
  std::fill(y_in.begin(), y_in.end(), 0.0f);
}

void TransportState::axpy(float a, const TransportState& x) {
  source += a * x.source;
  for (std::size_t i = 0; i < seabed.size(); ++i) seabed[i] += double(a) * x.seabed[i];
  for (std::size_t i = 0; i < top_in.size(); ++i) top_in[i] += a * x.top_in[i];
  for (std::size_t i = 0; i < x_in.size(); ++i) x_in[i] += a * x.x_in[i];
  for (std::size_t i = 0; i < y_in.size(); ++i) y_in[i] += a * x.y_in[i];
}

void TransportState::assign_difference(const TransportState& a, const TransportState& b) {
  source.noalias() = a.source - b.source;
  seabed.resize(a.seabed.size());
  for (std::size_t i = 0; i < seabed.size(); ++i) seabed[i] = a.seabed[i] - b.seabed[i];
  auto diff = [](std::vector<float>& out, const std::vector<float>& x, const std::vector<float>& y) {
    out.resize(x.size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = x[i] - y[i];
  };
  diff(top_in, a.top_in, b.top_in);
  diff(x_in, a.x_in, b.x_in);
  diff(y_in, a.y_in, b.y_in);
}

double TransportState::power(const SweepSetup& s) const {
  const Grid& g = *s.grid;
  const auto& q = *s.quad;
  double p = 0.0;
  for (Eigen::Index v = 0; v < source.cols(); ++v) p += double(std::abs(source(0, v)));
  p *= kSqrt4Pi * g.volume();
  const double a_col = g.voxel.x() * g.voxel.y();
  for (double l : seabed) p += std::abs(l) * s.hemisphere * a_col;
  const std::size_t cols = g.columns();
  for (std::size_t d = 0; d < q.size(); ++d) {
    const auto& o = q.ordinates[d];
    double t = 0.0;
    for (std::size_t c = 0; c < cols; ++c) t += double(std::abs(top_in[d * cols + c]));
    p += t * std::abs(o.omega.z()) * o.weight * a_col;
    if (!x_in.empty()) {
      double sx = 0.0;
      const std::size_t n = std::size_t(g.ny) * g.nz;
      for (std::size_t c = 0; c < n; ++c) sx += double(std::abs(x_in[d * n + c]));
      p += sx * std::abs(o.omega.x()) * o.weight * g.voxel.y() * g.voxel.z();
    }
    if (!y_in.empty()) {
      double sy = 0.0;
      const std::size_t n = std::size_t(g.nx) * g.nz;
      for (std::size_t c = 0; c < n; ++c) sy += double(std::abs(y_in[d * n + c]));
      p += sy * std::abs(o.omega.y()) * o.weight * g.voxel.x() * g.voxel.z();
    }
  }
  return p;
}

namespace {

// What one thread's ordinates add up to; the rest of SweepResult is written per
// ordinate, in disjoint places.
struct Tally {
  double absorbed = 0.0, escaped = 0.0;
  std::vector<double> seabed_in;
};

// One thread's face buffers: the radiance crossing the x, y and z faces of a voxel row, plane and column.
struct Faces {
  std::vector<float> x, y, z;
};

// One ordinate through the grid. A homogeneous water takes its closure once.
template <bool Uniform>
void sweep_ordinate(const SweepSetup& s, const TransportState& x, int d, SweepResult& out, Faces& faces,
                    Tally& tally) {
  std::vector<float>& fx = faces.x;
  std::vector<float>& fy = faces.y;
  std::vector<float>& fz = faces.z;
  double& absorbed = tally.absorbed;
  const Grid& g = *s.grid;
  const BandMedium& m = *s.medium;
  const auto& o = s.quad->ordinates[d];
  const bool up = o.omega.z() > 0.0;
  const int nx = g.nx, ny = g.ny, nz = g.nz;
  const std::size_t cols = g.columns();

  // Inflows on the three upwind faces.
  if (x.x_in.empty()) std::fill(fx.begin(), fx.end(), 0.0f);
  else std::copy_n(x.x_in.begin() + std::ptrdiff_t(d) * ny * nz, std::size_t(ny) * nz, fx.begin());
  if (x.y_in.empty()) std::fill(fy.begin(), fy.end(), 0.0f);
  else std::copy_n(x.y_in.begin() + std::ptrdiff_t(d) * nx * nz, std::size_t(nx) * nz, fy.begin());
  if (up) {
    for (std::size_t c = 0; c < cols; ++c) fz[c] = x.seabed.empty() ? 0.0f : static_cast<float>(x.seabed[c]);
  } else {
    std::copy_n(x.top_in.begin() + std::ptrdiff_t(d) * cols, cols, fz.begin());
  }

  const ClosureTable& closure = s.closure[static_cast<std::size_t>(d)];
  // Locals, so that the compiler need not reload them after each face write.
  const ClosureEntry cw = closure.single();
  const float inv_u = Uniform ? 1.0f / (static_cast<float>(m.sigma_t[0]) + cw.k_sum) : 0.0f;
  // Along a row the x face is the loop-carried value, so its update is kept to
  // one multiply-add: with a = (S + k_y f_y + k_z f_z) / D, the mean is
  // a + (k_x / D) f_x and the outflow (1/theta_x) a + self_x f_x.
  const float kx_u = cw.k[0] * inv_u, self_u = cw.inv_theta[0] * kx_u - cw.carry[0];
  // Both matrices are voxels x ordinates: one ordinate's column is contiguous.
  const float* src = out.source_at.data() + std::ptrdiff_t(d) * out.source_at.rows();
  float* mean = out.mean_radiance.data() + std::ptrdiff_t(d) * out.mean_radiance.rows();
  double abs_sum = 0.0;
  for (int kk = 0; kk < nz; ++kk) {
    const int k = up ? kk : nz - 1 - kk;
    for (int jj = 0; jj < ny; ++jj) {
      const int j = o.omega.y() > 0.0 ? jj : ny - 1 - jj;
      float& fx_row = fx[std::size_t(j) + std::size_t(ny) * k];
      float fxr = fx_row;  // in a register along the row
      for (int ii = 0; ii < nx; ++ii) {
        const int i = o.omega.x() > 0.0 ? ii : nx - 1 - ii;
        const std::size_t v = g.index(i, j, k);
        float& fyr = fy[std::size_t(i) + std::size_t(nx) * k];
        float& fzr = fz[std::size_t(i) + std::size_t(nx) * j];
        const float gsrc = src[v];
        float l;
        if constexpr (Uniform) {
          const float a = (gsrc + cw.k[1] * fyr + cw.k[2] * fzr) * inv_u;
          l = a + kx_u * fxr;
          fxr = self_u * fxr + cw.inv_theta[0] * a;
          fyr += (l - fyr) * cw.inv_theta[1];
          fzr += (l - fzr) * cw.inv_theta[2];
        } else {
          const float sig = static_cast<float>(m.sigma_t[v]);
          const ClosureEntry& w = closure.at(sig);
          const float inv = 1.0f / (sig + w.k_sum);
          const float a = (gsrc + w.k[1] * fyr + w.k[2] * fzr) * inv;
          const float kx = w.k[0] * inv;
          l = a + kx * fxr;
          fxr = (w.inv_theta[0] * kx - w.carry[0]) * fxr + w.inv_theta[0] * a;
          fyr += (l - fyr) * w.inv_theta[1];
          fzr += (l - fzr) * w.inv_theta[2];
        }
        mean[v] = l;
        if constexpr (Uniform) abs_sum += double(l);
        else abs_sum += m.sigma_a[v] * double(l);
      }
      fx_row = fxr;
    }
  }
  absorbed += (Uniform ? m.sigma_a[0] : 1.0) * abs_sum * g.volume() * o.weight;

  // Outflows.
  const double w = o.weight;
  if (!out.x_out.empty()) std::copy_n(fx.begin(), std::size_t(ny) * nz, out.x_out.begin() + std::ptrdiff_t(d) * ny * nz);
  else {
    double sum = 0.0;
    for (float f : fx) sum += double(f);
    tally.escaped += sum * std::abs(o.omega.x()) * w * g.voxel.y() * g.voxel.z();
  }
  if (!out.y_out.empty()) std::copy_n(fy.begin(), std::size_t(nx) * nz, out.y_out.begin() + std::ptrdiff_t(d) * nx * nz);
  else {
    double sum = 0.0;
    for (float f : fy) sum += double(f);
    tally.escaped += sum * std::abs(o.omega.y()) * w * g.voxel.x() * g.voxel.z();
  }
  const double a_col = g.voxel.x() * g.voxel.y();
  const double flux = std::abs(o.omega.z()) * w;
  if (up) {
    std::copy_n(fz.begin(), cols, out.top_out.begin() + std::ptrdiff_t(d) * cols);
    double sum = 0.0;
    for (float f : fz) sum += double(f);
    tally.escaped += (1.0 - s.surface_reflectance[d]) * sum * flux * a_col;
  } else if (!tally.seabed_in.empty()) {
    for (std::size_t c = 0; c < cols; ++c) tally.seabed_in[c] += double(fz[c]) * flux;
  } else {
    double sum = 0.0;
    for (float f : fz) sum += double(f);
    tally.escaped += sum * flux * a_col;
  }
}

}  // namespace

namespace {
// Runs f(t) for t = 0..n-1, on n - 1 extra threads and this one.
template <class F>
void parallel(int n, F&& f) {
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(f, t);
  f(0);
  for (auto& th : pool) th.join();
}
}  // namespace

void sweep(const SweepSetup& s, const TransportState& x, SweepResult& out) {
  const Grid& g = *s.grid;
  const int nd = static_cast<int>(s.quad->size());
  const auto nv = static_cast<Eigen::Index>(g.count());
  out.source_at.resize(nv, nd);
  out.mean_radiance.resize(nv, nd);
  out.moments.resize(s.ncoef, nv);
  out.seabed_in.assign(s.bounds->seabed ? g.columns() : 0, 0.0);
  out.top_out.assign(std::size_t(nd) * g.columns(), 0.0f);
  out.x_out.assign(s.bounds->periodic_x ? std::size_t(nd) * g.ny * g.nz : 0, 0.0f);
  out.y_out.assign(s.bounds->periodic_y ? std::size_t(nd) * g.nx * g.nz : 0, 0.0f);
  out.absorbed = out.escaped = out.seabed_absorbed = 0.0;
  const int nt = std::clamp(s.threads, 1, nd);
  // Voxel blocks for the matrix products, one per thread.
  auto block = [&](int t) {
    const Eigen::Index v0 = nv * t / nt, v1 = nv * (t + 1) / nt;
    return std::pair{v0, v1 - v0};
  };
  // The source at every ordinate: (voxels x ncoef) (ncoef x nd).
  parallel(nt, [&](int t) {
    const auto [v0, n] = block(t);
    out.source_at.middleRows(v0, n).noalias() = x.source.middleCols(v0, n).transpose() * s.eval.transpose();
  });
  // Ordinates are independent within a sweep: threads take every nt-th one.
  // Each ordinate keeps its own tally, summed in ordinate order afterwards, so
  // the result is the same to the last bit whatever the thread count.
  const bool uniform = s.medium->stride == 0;
  std::vector<Tally> tallies(static_cast<std::size_t>(nd));
  parallel(nt, [&](int t) {
    Faces faces{std::vector<float>(std::size_t(g.ny) * g.nz), std::vector<float>(std::size_t(g.nx) * g.nz),
                std::vector<float>(g.columns())};
    for (int d = t; d < nd; d += nt) {
      Tally& tally = tallies[static_cast<std::size_t>(d)];
      if (!out.seabed_in.empty() && s.quad->ordinates[d].omega.z() < 0.0) tally.seabed_in.assign(out.seabed_in.size(), 0.0);
      if (uniform) sweep_ordinate<true>(s, x, d, out, faces, tally);
      else sweep_ordinate<false>(s, x, d, out, faces, tally);
    }
  });
  for (const Tally& t : tallies) {
    out.absorbed += t.absorbed;
    out.escaped += t.escaped;
    for (std::size_t c = 0; c < t.seabed_in.size(); ++c) out.seabed_in[c] += t.seabed_in[c];
  }
  // SH moments of the mean radiance: (ncoef x nd) (nd x voxels).
  parallel(nt, [&](int t) {
    const auto [v0, n] = block(t);
    out.moments.middleCols(v0, n).noalias() = s.project * out.mean_radiance.middleRows(v0, n).transpose();
  });
  const double a_col = g.voxel.x() * g.voxel.y();
  for (std::size_t c = 0; c < out.seabed_in.size(); ++c)
    out.seabed_absorbed += (1.0 - s.seabed_albedo[c]) * out.seabed_in[c] * a_col;
}

void scatter(const SweepSetup& s, const SweepResult& r, TransportState& next) {
  const BandMedium& m = *s.medium;
  const Eigen::Index nv = r.moments.cols();
  next.source.resize(r.moments.rows(), nv);
  for (Eigen::Index v = 0; v < nv; ++v) {
    const std::size_t mv = m.at(static_cast<std::size_t>(v));
    const double sig = m.sigma_s[mv];
    for (int c = 0; c < s.ncoef; ++c)
      next.source(c, v) = static_cast<float>(sig * m.chi(l_of(c), static_cast<Eigen::Index>(mv)) * double(r.moments(c, v)));
  }
  next.seabed.assign(r.seabed_in.size(), 0.0);
  for (std::size_t c = 0; c < r.seabed_in.size(); ++c)
    next.seabed[c] = s.seabed_albedo[c] * r.seabed_in[c] / s.hemisphere;
  hand_over(s, r, next);
}

void hand_over(const SweepSetup& s, const SweepResult& r, TransportState& next) {
  const std::size_t cols = s.grid->columns();
  next.top_in.assign(r.top_out.size(), 0.0f);
  for (std::size_t d = 0; d < s.quad->size(); ++d) {
    if (s.surface_reflectance[d] <= 0.0) continue;
    const std::size_t to = static_cast<std::size_t>(s.mirror[d]);
    const float rr = static_cast<float>(s.surface_reflectance[d]);
    for (std::size_t c = 0; c < cols; ++c) next.top_in[to * cols + c] = rr * r.top_out[d * cols + c];
  }
  next.x_in = r.x_out;
  next.y_in = r.y_out;
}

}  // namespace murk::solver
