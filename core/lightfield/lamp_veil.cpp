// The veiled lamps' first scattering along a ray, for the field's pose: the
// vehicle lamps in a split volume (the backscatter veil), the world lamps with
// world_split. LightField::add_lamp_veil gives what a camera sees (exact phase
// functions); veil_into, for probe(), integrates it with the exact ones less
// their delta-M peak.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "murk/core/lightfield/light_field_internal.h"
#include "murk/core/optics/interface.h"
#include "murk/core/optics/phase_function.h"

namespace murk::lightfield {
namespace detail {

namespace {

constexpr int kVeilNodes = 8;  // Gauss-Legendre nodes per smooth piece of a veil integral
constexpr double kMaxPhi = 0.5, kMaxTau = 1.0;  // the veil's pieces: radians, optical depth

const std::array<double, kVeilNodes * 2>& gauss_nodes() {
  static const std::array<double, kVeilNodes* 2> nodes = [] {
    std::vector<double> x, w;
    optics::gauss_legendre(kVeilNodes, x, w);
    std::array<double, kVeilNodes * 2> r{};
    for (int i = 0; i < kVeilNodes; ++i) {
      r[2 * i] = x[i];
      r[2 * i + 1] = w[i];
    }
    return r;
  }();
  return nodes;
}

// Real roots of A t^2 + B t + C in (t_min, t_max), appended.
void roots_in(double a, double b, double c, double t_min, double t_max, std::vector<double>& out) {
  auto keep = [&](double t) {
    if (t > t_min && t < t_max) out.push_back(t);
  };
  if (std::abs(a) < 1e-12) {
    if (std::abs(b) > 1e-300) keep(-c / b);
    return;
  }
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0) return;
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  keep(q / a);
  if (q != 0.0) keep(c / q);
}

// One point of the ray where the veil's integrand is evaluated: x = p + ts d,
// at r from the lamp, mu the scattering cosine, w the quadrature weight.
struct VeilSample {
  Vec3 x;
  double ts, r, mu;
  float w;
};

// A piece of a ray inside one lateral cell of a periodic domain, and that
// cell's offset from the box (0 with open sides).
struct CellSpan {
  double ta, tb;
  Eigen::Vector2i cell;
};

// Beyond this optical depth along a camera ray in uniform water the veil adds
// less than e^-20 of its light, so the ray is not split into cells past it.
constexpr double kVeilRayDepth = 20.0;

// The lateral cell that holds x: boxes from the domain's own along each
// periodic side (0 along open ones).
Eigen::Vector2i lateral_cell(const LightField::Shared& sh, const Vec3& x) {
  Eigen::Vector2i cell = Eigen::Vector2i::Zero();
  const Vec3 lo = sh.grid.origin, ext = sh.grid.extent();
  for (int a = 0; a < 2; ++a)
    if (a == 0 ? sh.bounds.periodic_x : sh.bounds.periodic_y)
      cell[a] = static_cast<int>(std::floor((x[a] - lo[a]) / ext[a]));
  return cell;
}

// Splits [0, t] of p + s d (p in the box) where it crosses the periodic sides.
void cell_spans(const LightField::Shared& sh, const Vec3& p, const Vec3& d, double t,
                std::vector<CellSpan>& out) {
  out.clear();
  thread_local std::vector<double> cuts;
  cuts.assign(1, 0.0);
  const Vec3 lo = sh.grid.origin, ext = sh.grid.extent();
  const bool periodic[2] = {sh.bounds.periodic_x, sh.bounds.periodic_y};
  for (int a = 0; a < 2; ++a) {
    if (!periodic[a] || d[a] == 0.0) continue;
    const double u0 = (p[a] - lo[a]) / ext[a], du = d[a] / ext[a];  // cells, cells per metre
    const double step = du > 0.0 ? 1.0 : -1.0;
    for (double m = du > 0.0 ? std::floor(u0) + 1.0 : std::ceil(u0) - 1.0;; m += step) {
      const double tc = (m - u0) / du;
      if (!(tc < t)) break;
      if (tc > 0.0) cuts.push_back(tc);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.push_back(t);
  for (std::size_t c = 0; c + 1 < cuts.size(); ++c)
    if (cuts[c + 1] > cuts[c])
      out.push_back({cuts[c], cuts[c + 1], lateral_cell(sh, p + 0.5 * (cuts[c] + cuts[c + 1]) * d)});
}

// The veiled lamps' single scattering along p + s d, 0 <= s <= t:
//   sum over lamps of integral T'(camera, x) b(x) p(mu) I F(cone) T'(lamp, x) / r^2 ds
// with the exact phase function p and the unscaled b, attenuated with the
// delta-M scaled K' as the solve's direct light is (Nakajima & Tanaka 1988's
// TMS correction: the truncated peak travels with the beam). Substituting
// s - s0 = h tan(phi) (s0 the closest approach, h its distance) absorbs the
// inverse square (Kulla & Fajardo 2012); each piece between the cones'
// crossings is then smooth and gets kVeilNodes Gauss-Legendre nodes. With
// periodic sides, the piece of the ray in cell c sees the copies c + o for
// the offsets o of Shared::veil_offsets, as the solve left them out.
struct VeilIntegrator {
  const LightField::Shared& sh;
  const LightField::Pose& pose;
  const float* phase;  // the table of query.phase
  VeilQuery query;

  Vec3 offset_of(const Eigen::Vector2i& cell) const {
    const Vec3 ext = sh.grid.extent();
    return {cell.x() * ext.x(), cell.y() * ext.y(), 0.0};
  }
  bool wanted(const Eigen::Vector2i& copy) const {
    if (query.copy && copy != *query.copy) return false;
    return query.skip_within < 0 || copy.cwiseAbs().maxCoeff() > query.skip_within;
  }

  // With VeilPhase::no_peak, the frame's point for this lamp copy, if it
  // draws one (else the copy scatters with the exact phase functions).
  const LightField::LampImage* drawn_for(std::size_t li, const Eigen::Vector2i& copy) const {
    if (query.phase != VeilPhase::no_peak) return nullptr;
    for (const auto& image : query.drawn)
      if (std::size_t(image.lamp) == li && image.copy == copy) return &image;
    return nullptr;
  }

  template <bool Uniform>
  void add(const Vec3& p, const Vec3& d, double t_end, const TauTrack* track, InScattered into) const {
    thread_local std::vector<CellSpan> spans;
    const double t_veil = Uniform && sh.kt_min > 0.0 ? std::min(t_end, kVeilRayDepth / sh.kt_min) : t_end;
    cell_spans(sh, p, d, t_veil, spans);
    for (std::size_t li = 0; li < pose.veil_lamps.size(); ++li) {
      if (query.lamp && li != std::size_t(*query.lamp)) continue;
      const Lamp& lamp = pose.lamps[std::size_t(pose.veil_lamps[li])];
      for (const CellSpan& span : spans)
        for (const Eigen::Vector2i& off : sh.veil_offsets) {
          const Eigen::Vector2i copy = span.cell + off;
          if (!wanted(copy)) continue;
          const Piece piece{li, lamp, lamp.pos + offset_of(copy), offset_of(span.cell), drawn_for(li, copy)};
          along<Uniform>(piece, p, d, span.ta, span.tb, track, into);
          if (into.rate && span.tb == t_end) at_end<Uniform>(piece, p, d, t_end, track, into.rate);
        }
    }
  }

  // One lamp copy seen from one cell's piece of the ray; `shift` moves that
  // cell's points into the box (the solve's grid and optical depths).
  struct Piece {
    std::size_t li;
    const Lamp& lamp;
    Vec3 pos, shift;
    const LightField::LampImage* drawn;  // the frame's point for it, or null
  };

  template <bool Uniform>
  void along(const Piece& c, const Vec3& p, const Vec3& d, double t_begin, double t_end,
             const TauTrack* track, InScattered into) const {
    const auto& gl = gauss_nodes();
    thread_local std::vector<double> cuts, pieces;
    const Lamp& lamp = c.lamp;
    const Vec3 delta = p - c.pos;
    const double t0 = -delta.dot(d);
    const double h = std::sqrt(std::max(delta.squaredNorm() - t0 * t0, 1e-6));
    cuts.clear();
    cuts.push_back(t_begin);
    if (lamp.spot) {
      const double al = delta.dot(lamp.axis), be = d.dot(lamp.axis), ga = delta.dot(d),
                   de = delta.squaredNorm();
      for (double cc : {lamp.cos_inner, lamp.cos_outer}) {
        const double c2 = cc * cc;
        roots_in(be * be - c2, 2.0 * (al * be - c2 * ga), al * al - c2 * de, t_begin, t_end, cuts);
      }
      std::sort(cuts.begin() + 1, cuts.end());
    }
    cuts.push_back(t_end);
    // Pieces short enough that the angle and the attenuation change little
    // across each (kMaxPhi radians, kMaxTau optical depth).
    pieces.clear();
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      if (!(cuts[k + 1] > cuts[k])) continue;
      const double pa = std::atan2(cuts[k] - t0, h), pb = std::atan2(cuts[k + 1] - t0, h);
      const int m = std::clamp(static_cast<int>(std::ceil((pb - pa) / kMaxPhi)), 1, 16);
      for (int i = 0; i < m; ++i) {
        const double ta = i == 0 ? cuts[k] : t0 + h * std::tan(pa + (pb - pa) * i / m);
        const double tb = i == m - 1 ? cuts[k + 1] : t0 + h * std::tan(pa + (pb - pa) * (i + 1) / m);
        const int n = std::clamp(static_cast<int>(std::ceil(sh.kt_max * (tb - ta) / kMaxTau)), 1, 16);
        for (int j = 0; j < n; ++j) pieces.push_back(ta + (tb - ta) * j / n);
      }
    }
    pieces.push_back(t_end);
    std::size_t cursor = 0;
    for (std::size_t piece = 0; piece + 1 < pieces.size(); ++piece) {
      const double ta = pieces[piece], tb = pieces[piece + 1];
      if (!(tb > ta)) continue;
      const double tm = 0.5 * (ta + tb);
      if (lamp.falloff((delta + tm * d).normalized().dot(lamp.axis)) <= 0.0) continue;
      const double pa = std::atan2(ta - t0, h), pb = std::atan2(tb - t0, h);
      const double mid = 0.5 * (pa + pb), half = 0.5 * (pb - pa);
      for (int i = 0; i < kVeilNodes; ++i) {
        const double phi = mid + half * gl[2 * i];
        const double sn = std::sin(phi), cs = std::cos(phi);
        const double ts = t0 + h * sn / cs, r = h / cs;
        const double f = lamp.falloff((delta + ts * d).dot(lamp.axis) / r);
        if (f <= 0.0) continue;
        // ds / r^2 = dphi / h.
        const double w = gl[2 * i + 1] * half / h * f;
        point<Uniform>(c, {p + ts * d, ts, r, -sn, static_cast<float>(w)}, track, cursor, into.out,
                       into.peak);
      }
    }
  }

  // The integrand at t_end (per metre of ray).
  template <bool Uniform>
  void at_end(const Piece& c, const Vec3& p, const Vec3& d, double t_end, const TauTrack* track,
              float* rate) const {
    const Vec3 x = p + t_end * d;
    const double r = std::max((x - c.pos).norm(), 1e-3);
    const double f = c.lamp.falloff((x - c.pos).dot(c.lamp.axis) / r);
    if (f <= 0.0) return;
    const double t0 = -(p - c.pos).dot(d);
    std::size_t end_cursor = 0;
    point<Uniform>(c, {x, t_end, r, -(t_end - t0) / r, static_cast<float>(f / (r * r))}, track, end_cursor,
                   rate, nullptr);
  }

  // p of water kind `kind` at entry i0 + fu, band k: the query's table, or
  // for a lamp the frame draws as a point, the exact one less the point's
  // share of the peak (LightField::LampImage::weight).
  float entry(const Piece& c, std::size_t kind, int i0, float fu, int k) const {
    const std::size_t s = std::size_t(sh.stride), at = (kind * kPhaseEntries + std::size_t(i0)) * s + std::size_t(k);
    const float* p0 = (c.drawn ? sh.phase.data() : phase) + at;
    const float p = p0[0] + fu * (p0[s] - p0[0]);
    if (!c.drawn) return p;
    const float* q0 = sh.phase_no_peak.data() + at;
    return p + c.drawn->weight[std::size_t(k)] * (q0[0] + fu * (q0[s] - q0[0]) - p);
  }

  // Adds w I b p(mu) T'(camera) T'(lamp) at one point of the ray to out and,
  // if peak is not null, the share of it that scattered in the forward peak on
  // the way to the camera, 1 - e^{-(c - K') s}, to peak.
  template <bool Uniform>
  void point(const Piece& c, const VeilSample& at, const TauTrack* track, std::size_t& cursor,
             float* out, float* peak) const {
    const double ts = at.ts, r = at.r, mu = at.mu;
    const float w = at.w;
    const int s = sh.stride;
    const double u =
        std::sqrt(std::sqrt(std::clamp(0.5 * (1.0 - mu), 0.0, 1.0))) * (kPhaseEntries - 1);
    const int i0 = std::min(static_cast<int>(u), kPhaseEntries - 2);
    const auto fu = static_cast<float>(u - i0);
    const float* intensity = c.lamp.intensity.data();
    if constexpr (Uniform) {
      float t[kMaxStride];
      attenuate(sh, ts + r, t);
      for (int k = 0; k < s; ++k) {
        const float v = w * intensity[k] * sh.sigma_s[k] * entry(c, 0, i0, fu, k) * t[k];
        out[k] += v;
        if (peak) peak[k] += v * (1.0f - fast_exp(-(sh.c[k] - sh.kt[k]) * static_cast<float>(ts)));
      }
    } else {
      const Vec3 x = at.x - c.shift;  // in the box
      const auto cell = sh.grid.locate(x);
      const std::size_t v = sh.grid.index(cell[0], cell[1], cell[2]);
      const float* b = sh.sigma_s.data() + v * s;
      float tau_cam[kMaxStride], tau_lamp[kMaxStride], tau_peak[kMaxStride];
      track->at(ts, cursor, tau_cam, peak ? tau_peak : nullptr);
      pose.lamp_tau[c.li]->lookup(x, tau_lamp);
      for (int k = 0; k < s; ++k) {
        float ph = entry(c, sh.voxel_kind[v], i0, fu, k);
        if (sh.mineral_kind >= 0) {
          const float share = sh.mineral[v * s + k];
          ph = (1.0f - share) * ph + share * entry(c, std::size_t(sh.mineral_kind), i0, fu, k);
        }
        const float value = w * intensity[k] * b[k] * ph * fast_exp(-(tau_cam[k] + tau_lamp[k]));
        out[k] += value;
        if (peak) peak[k] += value * (1.0f - fast_exp(-tau_peak[k]));
      }
    }
  }
};

}  // namespace

// A moving lamp's lattice is rebuilt every frame, so it is coarse: at most 24
// cell-centred nodes per axis. A lamp that stays put gets one node per voxel
// corner, once: within a voxel K' is constant, so the depth is close to linear
// there, where a coarser lattice blurs the kink at a turbid layer's top by a
// voxel (measured: frames in turbid_plume 3-6 % too dark).
TauGrid lamp_tau_grid(const LightField::Shared& s, const Vec3& lamp, bool corners) {
  TauGrid t;
  const int n[3] = {s.grid.nx, s.grid.ny, s.grid.nz};
  for (int a = 0; a < 3; ++a) t.n[a] = corners ? n[a] + 1 : std::min(n[a], 24);
  if (corners) {
    t.step = s.grid.voxel;
    t.origin = s.grid.origin - 0.5 * t.step;  // node i at origin + i voxels
  } else {
    t.origin = s.grid.origin;
    t.step = s.grid.extent().cwiseQuotient(Vec3(t.n[0], t.n[1], t.n[2]));
  }
  t.stride = s.stride;
  t.tau.assign(std::size_t(t.n[0]) * t.n[1] * t.n[2] * s.stride, 0.0f);
  for (int k = 0; k < t.n[2]; ++k)
    for (int j = 0; j < t.n[1]; ++j)
      for (int i = 0; i < t.n[0]; ++i) {
        Vec3 q = t.origin + t.step.cwiseProduct(Vec3(i + 0.5, j + 0.5, k + 0.5));
        // Corners on the box's faces, nudged inside for the march.
        q = q.cwiseMax(s.grid.origin + 1e-9 * s.grid.voxel)
                .cwiseMin(s.grid.origin + s.grid.extent() - 1e-9 * s.grid.voxel);
        const Vec3 to = q - lamp;
        const double r = to.norm();
        float* out =
            t.tau.data() +
            (std::size_t(i) + std::size_t(t.n[0]) * (j + std::size_t(t.n[1]) * k)) * s.stride;
        if (r > 1e-12) optical_depth(s, lamp, to / r, r, out);
      }
  return t;
}

void add_veil(const LightField::Shared& sh, const LightField::Pose& pose, const Ray& ray,
              const TauTrack& track, InScattered into, VeilQuery query) {
  if (!query.lamp) add_sun_veil(sh, pose, ray, into, query.phase);
  if (pose.veil_lamps.empty()) return;
  const float* table = query.phase == VeilPhase::irradiance ? sh.phase_no_peak.data() : sh.phase.data();
  const VeilIntegrator veil{sh, pose, table, query};
  if (sh.uniform)
    veil.add<true>(ray.p, ray.d, ray.t, nullptr, into);
  else
    veil.add<false>(ray.p, ray.d, ray.t, &track, into);
}

}  // namespace detail

using detail::add_veil;
using detail::kMaxStride;
using detail::ray_track;
using detail::TauTrack;
using detail::track_ray;
using detail::transmit;
using detail::Vec3;
using detail::VeilPhase;

void LightField::add_lamp_veil(const Eigen::Vector3d& p, const Eigen::Vector3d& d, double t,
                               std::span<float> out, std::span<float> rate, std::span<float> peak,
                               std::span<const LampImage> drawn) const {
  if (pose_->veil_lamps.empty() && !shared_->sun_split) return;
  track_ray(*shared_, p, d, t, ray_track);
  detail::VeilQuery query;
  if (!drawn.empty()) {
    query.phase = VeilPhase::no_peak;
    query.drawn = drawn;
  }
  add_veil(*shared_, *pose_, {p, d, t}, ray_track,
           {out.data(), rate.empty() ? nullptr : rate.data(), peak.empty() ? nullptr : peak.data()}, query);
}

void LightField::lamp_images(const Eigen::Vector3d& p, std::vector<LampImage>& out) const {
  out.clear();
  const Shared& s = *shared_;
  const Vec3 ext = s.grid.extent();
  const Eigen::Vector2i own = detail::lateral_cell(s, p);
  for (std::size_t li = 0; li < pose_->veil_lamps.size(); ++li) {
    const detail::Lamp& lamp = pose_->lamps[std::size_t(pose_->veil_lamps[li])];
    for (const Eigen::Vector2i& off : s.veil_offsets) {
      const Eigen::Vector2i copy = own + off;
      LampImage image;
      image.lamp = static_cast<int>(li);
      image.copy = copy;
      image.position = lamp.pos + Vec3(copy.x() * ext.x(), copy.y() * ext.y(), 0.0);
      const Vec3 to = p - image.position;
      const double r = to.norm();
      const double f = r > 0.0 ? lamp.falloff(to.dot(lamp.axis) / r) : 0.0;
      if (f <= 0.0) continue;
      image.intensity.resize(std::size_t(s.stride));
      for (int k = 0; k < s.stride; ++k) image.intensity[std::size_t(k)] = static_cast<float>(f) * lamp.intensity[std::size_t(k)];
      out.push_back(std::move(image));
    }
  }
}

void LightField::veil_into(const Eigen::Vector3d& p, const Eigen::Vector3d& from, int lamp,
                           const Eigen::Vector2i& copy, int depth, float* out, bool objects) const {
  const Shared& s = *shared_;
  const RayStop stop = objects ? trace(p, from) : trace_water(p, from);
  TauTrack& track = ray_track;
  track_ray(s, p, from, stop.t, track);
  add_veil(s, *pose_, {p, from, stop.t}, track, {out, nullptr}, {VeilPhase::irradiance, lamp, copy, -1, {}});
  // What the water surface reflects down along -from came up along its mirror.
  if (stop.end != RayEnd::top || !s.bounds.water_surface || depth >= 3) return;
  const auto r =
      static_cast<float>(optics::fresnel_reflectance(from.z(), s.bounds.water_index, 1.0));
  Vec3 mirror = from;
  mirror.z() = -mirror.z();
  Vec3 q = stop.point;
  q.z() = std::min(q.z(), s.grid.origin.z() + s.grid.extent().z() - 1e-9 * s.grid.voxel.z());
  // The mirrored ray starts again in the box: the copy is named from its cell.
  float up[kMaxStride] = {}, t[kMaxStride];
  veil_into(q, mirror, lamp, copy - detail::lateral_cell(s, p + stop.t * from), depth + 1, up, objects);
  transmit(s, p, from, stop.t, t);
  for (int k = 0; k < s.stride; ++k) out[k] += r * t[k] * up[k];
}

}  // namespace murk::lightfield
