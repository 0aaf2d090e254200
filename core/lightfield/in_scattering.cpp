// The light scattered into a ray from the stored SH sources, marched with the
// sweeps' transfer law: the lights that stay put, and the vehicle lamps' higher
// orders moved with the vehicle (LightField::add_stored_light). in_scattered
// adds the lamps' veil (lamp_veil.cpp) to it.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <utility>

#include "murk/core/lightfield/light_field_internal.h"
#include "murk/core/solver/march.h"
#include "murk/core/solver/spherical_harmonics.h"

namespace murk::lightfield {
namespace detail {

namespace {

// Where the ray p + s d (0 <= s <= t_max = ray.t) is inside the grid's box,
// [t0, t1] (periodic sides do not bound it); false if nowhere.
bool clip_to_box(const solver::Grid& g, const scene::Boundaries& b, const Ray& ray, double& t0,
                 double& t1) {
  const Vec3& p = ray.p;
  const Vec3& d = ray.d;
  const double t_max = ray.t;
  t0 = 0.0;
  t1 = t_max;
  const Vec3 lo = g.origin, hi = g.origin + g.extent();
  for (int a = 0; a < 3; ++a) {
    if ((a == 0 && b.periodic_x) || (a == 1 && b.periodic_y)) continue;
    if (std::abs(d[a]) < 1e-300) {
      if (p[a] < lo[a] || p[a] > hi[a]) return false;
      continue;
    }
    double ta = (lo[a] - p[a]) / d[a], tb = (hi[a] - p[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 < t1;
}

// Where march_sources adds and leaves its results (each per band, the stride's
// floats): out, the sources' light, added; trans, the transmittance, given at
// s = 0 and left at its value at t; g_end (if not null) receives the source at
// t; with Track, track records the optical depth at every segment's end.
struct MarchOutputs {
  float* out;
  float* trans;
  float* g_end;
  TauTrack* track;
};

// Adds the sources src ([voxel][coef][stride]) seen along p + s d, 0 <= s <= t,
// with y the SH basis toward their travel (-d), attenuated from trans (the
// transmittance at s = 0, per band; left at its value at t). g_end receives the
// source at t. With Track, records the optical depth (from tau0) at every
// segment's end.
template <bool Source, bool Track>
void march_sources(const LightField::Shared& sh, const float* src, const float* y, const Ray& ray,
                   MarchOutputs into) {
  const Vec3& p = ray.p;
  const Vec3& d = ray.d;
  const double t = ray.t;
  float* const out = into.out;
  float* const trans = into.trans;
  float* const g_end = into.g_end;
  TauTrack* const track = into.track;
  const int s = sh.stride, nc = sh.ncoef;
  float g[kMaxStride], tau[kMaxStride], peak[kMaxStride];
  for (int k = 0; k < s; ++k) {
    g[k] = 0.0f;
    tau[k] = 0.0f;
    peak[k] = 0.0f;
  }
  solver::march(sh.grid, sh.bounds.periodic_x, sh.bounds.periodic_y, p, d, t,
                [&](std::size_t v, double len) {
                  const float* kt = sh.kt_at(v);
                  const auto l = static_cast<float>(len);
                  if constexpr (Source) {
                    const float* sv = src + v * std::size_t(nc) * std::size_t(s);
                    for (int k = 0; k < s; ++k) g[k] = 0.0f;
                    for (int c = 0; c < nc; ++c) {
                      const float yc = y[c];
                      const float* row = sv + std::size_t(c) * s;
                      for (int k = 0; k < s; ++k) g[k] += yc * row[k];
                    }
                  }
                  for (int k = 0; k < s; ++k) {
                    const float x = kt[k] * l;
                    const float e = fast_exp(-x);
                    if constexpr (Source) {
                      // The segment's own emission, G l (1 - e^{-K l}) / (K l), attenuated by what
                      // lies before it.
                      out[k] += trans[k] * std::max(0.0f, g[k]) * l * one_minus_exp_over(x, e);
                    }
                    trans[k] *= e;
                    if constexpr (Track) tau[k] += x;
                  }
                  if constexpr (Track) {
                    const float* c = sh.c_at(v);
                    for (int k = 0; k < s; ++k) peak[k] += (c[k] - kt[k]) * l;
                  }
                  // The bands only: the padding lanes have K' = 0 and keep their
                  // transmittance, and a ray along a periodic side never leaves.
                  bool alive = false;
                  for (int k = 0; k < sh.nb && !alive; ++k) alive = trans[k] > 1e-22f;
                  if constexpr (Track) {
                    const double t_end = track->t.empty() ? len : track->t.back() + len;
                    track->t.push_back(t_end);
                    track->tau.insert(track->tau.end(), tau, tau + s);
                    track->peak.insert(track->peak.end(), peak, peak + s);
                  }
                  return alive;
                });
  if (g_end)
    for (int k = 0; k < s; ++k) g_end[k] = Source ? std::max(0.0f, g[k]) : 0.0f;
}

// SH basis toward `travel`, as floats.
void basis(int order, const Vec3& travel, float* y) {
  double yd[kMaxCoef];
  solver::eval_sh(order, travel, std::span<double>(yd, std::size_t(solver::sh_count(order))));
  for (int c = 0; c < solver::sh_count(order); ++c) y[c] = static_cast<float>(yd[c]);
}

}  // namespace

void add_stored(const LightField::Shared& sh, const LightField::Pose& pose, const Ray& ray,
                InScattered into, float* trans_end, TauTrack& track) {
  const Vec3& p = ray.p;
  const Vec3& d = ray.d;
  const double t = ray.t;
  float* const out = into.out;
  float* const rate = into.rate;
  const int s = sh.stride;
  float trans[kMaxStride], g_end[kMaxStride];
  float y[kMaxCoef];
  if (!sh.fixed.empty() || !sh.vehicle.empty()) basis(sh.order, -d, y);
  for (int k = 0; k < s; ++k) trans[k] = 1.0f;
  // Along the ray itself: the lights that stay put (and, in varying water, the
  // optical depth the veil needs).
  const bool fixed = !sh.fixed.empty();
  if (sh.uniform) {
    if (fixed)
      march_sources<true, false>(sh, sh.fixed.data(), y, {p, d, t}, {out, trans, g_end, nullptr});
    attenuate(sh, t, trans);
  } else {
    track.clear(s);
    if (fixed)
      march_sources<true, true>(sh, sh.fixed.data(), y, {p, d, t}, {out, trans, g_end, &track});
    else
      march_sources<false, true>(sh, nullptr, y, {p, d, t}, {out, trans, g_end, &track});
  }
  if (rate && fixed)
    for (int k = 0; k < s; ++k) rate[k] += trans[k] * g_end[k];
  if (trans_end)
    for (int k = 0; k < s; ++k) trans_end[k] = trans[k];
  if (sh.vehicle.empty()) return;
  // The vehicle lamps' higher orders, where the vehicle was solved.
  Vec3 q = p, dq = d;
  if (pose.moved) {
    q = pose.to_solve(sh, p);
    dq = pose.turn * d;
  }
  // Periodic sides: back into the box; open sides: the part inside it.
  const Vec3 lo = sh.grid.origin, ext = sh.grid.extent();
  if (sh.bounds.periodic_x)
    q.x() = lo.x() + std::fmod(std::fmod(q.x() - lo.x(), ext.x()) + ext.x(), ext.x());
  if (sh.bounds.periodic_y)
    q.y() = lo.y() + std::fmod(std::fmod(q.y() - lo.y(), ext.y()) + ext.y(), ext.y());
  double t0 = 0.0, t1 = t;
  if (!clip_to_box(sh.grid, sh.bounds, {q, dq, t}, t0, t1)) return;
  float tv[kMaxStride], gv[kMaxStride];
  float y_moved[kMaxCoef];
  const float* yv = y;
  if (pose.moved) {
    basis(sh.order, -dq, y_moved);
    yv = y_moved;
  }
  if (sh.uniform) {
    attenuate(sh, t0, tv);
  } else {
    std::size_t cursor = 0;
    track.at(t0, cursor, tv);
    for (int k = 0; k < s; ++k) tv[k] = fast_exp(-tv[k]);
  }
  march_sources<true, false>(sh, sh.vehicle.data(), yv, {q + t0 * dq, dq, t1 - t0},
                             {out, tv, gv, nullptr});
  if (rate && t1 >= t - 1e-9)
    for (int k = 0; k < s; ++k) rate[k] += tv[k] * gv[k];
}

void track_ray(const LightField::Shared& sh, const Vec3& p, const Vec3& d, double t,
               TauTrack& track) {
  track.clear(sh.stride);
  if (sh.uniform) return;
  float trans[kMaxStride];
  for (int k = 0; k < sh.stride; ++k) trans[k] = 1.0f;
  march_sources<false, true>(sh, nullptr, nullptr, {p, d, t}, {nullptr, trans, nullptr, &track});
}

thread_local TauTrack ray_track;

}  // namespace detail

using detail::add_stored;
using detail::add_veil;
using detail::ray_track;

void LightField::in_scattered(const Eigen::Vector3d& p, const Eigen::Vector3d& d, double t,
                              std::span<float> out, std::span<float> rate) const {
  std::fill(out.begin(), out.end(), 0.0f);
  std::fill(rate.begin(), rate.end(), 0.0f);
  float* r = rate.empty() ? nullptr : rate.data();
  add_stored(*shared_, *pose_, {p, d, t}, {out.data(), r}, nullptr, ray_track);
  add_veil(*shared_, *pose_, {p, d, t}, ray_track, {out.data(), r});
}

void LightField::add_stored_light(const Eigen::Vector3d& p, const Eigen::Vector3d& d, double t,
                                  std::span<float> out, std::span<float> rate) const {
  add_stored(*shared_, *pose_, {p, d, t}, {out.data(), rate.empty() ? nullptr : rate.data()},
             nullptr, ray_track);
}

}  // namespace murk::lightfield
