#pragma once
// What the light field's implementation files share (namespace detail; not
// for use outside core/lightfield). The files, one concept each:
// - light_field.cpp: construction, poses (LightField::moved makes a Pose),
//   accessors, ray geometry (trace), transmittance, radiance;
// - shared_data.cpp: LightField::Shared, the tables every pose shares;
// - in_scattering.cpp: the stored SH sources' light along a ray;
// - lamp_veil.cpp: the lamps' first scattering along a ray (the veil), and
//   the optical-depth lattices to the lamps;
// - surfaces.cpp: what a ray's end sends back, and the direct beams;
// - probe.cpp: irradiance probes;
// - clearance.h/.cpp: where rays that end on the seabed can skip the objects.
// Here: the constants, the fast exponential, the lamps, the optical-depth
// tables, LightField::Shared and LightField::Pose, attenuation along straight
// paths, column tables, the direct beams at a point, and the pieces of a ray's
// in-scattered light that several files call.

#include <Eigen/Core>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <optional>
#include <span>
#include <vector>

#include "murk/core/lightfield/clearance.h"
#include "murk/core/lightfield/light_field.h"
#include "murk/core/optics/forward_peak.h"
#include "murk/core/scene/boundaries.h"
#include "murk/core/scene/geometry.h"
#include "murk/core/scene/scene_desc.h"
#include "murk/core/solver/grid.h"
#include "murk/core/solver/march.h"
#include "murk/core/solver/medium.h"
#include "murk/core/solver/solver.h"

namespace murk::lightfield {
namespace detail {

inline constexpr double kPi = std::numbers::pi;
inline constexpr int kMaxStride = 96;       // BandVector's capacity, a multiple of 4
inline constexpr int kPhaseEntries = 1024;  // per band and water kind
// Scatterings in the forward peak the sun's veil spreads apart; the Poisson
// tail beyond takes the last one's spread (2e-4 of the light past 8 when the
// peak's optical depth f b D is 2).
inline constexpr int kSunPeakScatterings = 8;
inline constexpr int kMaxCoef = 625;        // SH order 24
inline constexpr double kAttenuationStep =
    0.01;  // m; linear between entries: relative error (K' step)^2 / 8
using Vec3 = Eigen::Vector3d;

// e^x for x <= 0 to 1.2e-7 relative (Cephes' expf polynomial on [-ln2/2,
// ln2/2] times 2^n from the exponent bits), and 0 below about -87. No
// floating-point branches, so loops over bands vectorise.
inline float fast_exp(float x) {
  const auto biased = static_cast<std::int32_t>(x * 1.44269504f + 126.5f);  // round(x / ln2) + 126
  const std::int32_t live = biased > 0;
  const std::int32_t b = biased & -live;
  const auto n = static_cast<float>(b - 126);
  const float r = x * static_cast<float>(live) - n * 0.693359375f + n * 2.12194440e-4f;
  float p = 1.9875691500e-4f;
  p = p * r + 1.3981999507e-3f;
  p = p * r + 8.3334519073e-3f;
  p = p * r + 4.1665795894e-2f;
  p = p * r + 1.6666665459e-1f;
  p = p * r + 5.0000001201e-1f;
  const float e = p * r * r + r + 1.0f;
  return e * std::bit_cast<float>((b + 1) << 23) * static_cast<float>(live);
}

// (1 - e^{-x}) / x for x >= 0, exact as x -> 0 (both sides computed: no branch).
inline float one_minus_exp_over(float x, float e) {
  const float series = 1.0f - 0.5f * x, direct = (1.0f - e) / (x + 1e-30f);
  return x < 1e-4f ? series : direct;
}

struct Lamp {
  Vec3 pos, axis;
  bool spot = false, vehicle = false;
  double cos_inner = -1.0, cos_outer = -1.0;
  std::vector<float> intensity;  // W/sr per band, 0 where the band is skipped
  // Offsets of the periodic copies whose cone can reach the domain (0 first).
  std::vector<Vec3> copies;

  double falloff(double c) const {
    if (!spot || c >= cos_inner) return 1.0;
    if (c <= cos_outer) return 0.0;
    const double t = (c - cos_outer) / (cos_inner - cos_outer);
    return t * t * (3.0 - 2.0 * t);
  }
};

// Heading of a vehicle: the angle of its forward axis in the horizontal plane.
inline double heading_of(const scene::VehicleDesc& v) {
  const Eigen::Matrix3d r = scene::world_from_vehicle(v);
  return std::atan2(r(1, 0), r(0, 0));
}

// The veiled lamps' first scattering's irradiance on the seabed, on a lattice
// finer than the solve's columns (seabed_first.cpp): frames light a seabed
// point with it and with the rest of the columns' irradiance, so a spot's
// scattered light keeps its shape across a column. Empty: no veiled lamp.
struct SeabedTable {
  int nx = 0, ny = 0;
  Vec3 origin = Vec3::Zero();      // the lattice's corner; nodes at cell centres
  double dx = 1.0, dy = 1.0;       // node spacing, m
  bool periodic_x = false, periodic_y = false;
  int stride = 0;
  std::vector<float> e;  // [node][stride], W/m^2

  bool empty() const { return e.empty(); }
  // Adds the bilinear value at q (wrapped across periodic sides, clamped at open ones).
  void add(const Vec3& q, float* out) const;
};

// Where a point lamp's single scattering reaches a point from: quantiles of
// the angle from the lamp's direction, per optical distance to it
// (glow_occlusion.cpp). Empty: frames shade that light as isotropic.
struct GlowTable {
  int rows = 0, quantiles = 0;
  int band = 0;  // the band whose phase function and c it was made with
  std::vector<float> gamma;  // [row][quantile], radians
};

// How many lattice nodes per column (along each axis) seabed_first.cpp
// computes for `lamps` veiled lamps, or 0 when that would cost too much (the
// columns then keep the lamps' first scattering).
int seabed_nodes_per_column(std::size_t columns, int lamps);

// Optical depth from each node of a coarse lattice to a lamp, for the veil in
// water that varies: trilinear between nodes.
struct TauGrid {
  int n[3] = {1, 1, 1};
  Vec3 origin = Vec3::Zero(), step = Vec3::Ones();
  int stride = 0;
  std::vector<float> tau;  // [node][stride]

  void lookup(const Vec3& p, float* out) const {
    const Vec3 u = (p - origin).cwiseQuotient(step).array() - 0.5;
    int i0[3];
    double f[3];
    for (int a = 0; a < 3; ++a) {
      const double c = std::clamp(u[a], 0.0, double(n[a] - 1));
      i0[a] = std::min(static_cast<int>(c), std::max(0, n[a] - 2));
      f[a] = n[a] > 1 ? c - i0[a] : 0.0;
    }
    for (int k = 0; k < stride; ++k) out[k] = 0.0f;
    for (int corner = 0; corner < 8; ++corner) {
      int idx[3];
      double w = 1.0;
      for (int a = 0; a < 3; ++a) {
        const int hi = (corner >> a) & 1;
        idx[a] = std::min(i0[a] + hi, n[a] - 1);
        w *= hi ? f[a] : 1.0 - f[a];
      }
      if (w == 0.0) continue;
      const float* t = tau.data() + (std::size_t(idx[0]) +
                                     std::size_t(n[0]) * (idx[1] + std::size_t(n[1]) * idx[2])) *
                                        std::size_t(stride);
      const auto wf = static_cast<float>(w);
      for (int k = 0; k < stride; ++k) out[k] += wf * t[k];
    }
  }
};

// The optical depth along a ray, segment by segment (varying water): what the
// veil needs between the camera and each point of the ray.
struct TauTrack {
  int stride = 0;
  std::vector<double> t;   // segment ends
  std::vector<float> tau;  // [segment][stride], at the segment's end
  // The same for the forward peak's share, (c - K') per metre: what scatters
  // in the peak on the way (the frames' peak blur splits the veil by it).
  std::vector<float> peak;
  void clear(int s) {
    stride = s;
    t.clear();
    tau.clear();
    peak.clear();
  }
  // Optical depth at distance s, for increasing s through one call sequence
  // (cursor); with peak_out, the peak's depth too.
  void at(double s, std::size_t& cursor, float* out, float* peak_out = nullptr) const {
    while (cursor < t.size() && t[cursor] < s) ++cursor;
    if (cursor >= t.size()) {  // past the recorded march: spent light
      for (int k = 0; k < stride; ++k) out[k] = 100.0f;
      if (peak_out)
        for (int k = 0; k < stride; ++k) peak_out[k] = 0.0f;
      return;
    }
    const double t0 = cursor ? t[cursor - 1] : 0.0;
    const double f = t[cursor] > t0 ? std::clamp((s - t0) / (t[cursor] - t0), 0.0, 1.0) : 1.0;
    const auto ff = static_cast<float>(f);
    lerp_row(tau, cursor, ff, out);
    if (peak_out) lerp_row(peak, cursor, ff, peak_out);
  }

 private:
  void lerp_row(const std::vector<float>& rows, std::size_t cursor, float f, float* out) const {
    const float* b = rows.data() + cursor * std::size_t(stride);
    if (cursor == 0)
      for (int k = 0; k < stride; ++k) out[k] = f * b[k];
    else
      for (int k = 0; k < stride; ++k) out[k] = b[k - stride] + f * (b[k] - b[k - stride]);
  }
};

}  // namespace detail

// ---------------------------------------------------------------------------
// What every pose shares.

struct LightField::Shared {
  scene::SceneDesc scene;  // a copy: a field outlives the volume it was made from
  bool split = false, world_split = false, sun_split = false;
  solver::Grid grid;
  scene::Boundaries bounds;
  scene::ObjectSet objects;
  detail::Clearance clearance;
  std::vector<solver::BandMedium> media;
  int nb = 0, stride = 0, order = 0, ncoef = 0;
  bool uniform = true;
  // K', c = a + b and the unscaled b, [cell][stride]: one cell in uniform water.
  std::vector<float> kt, c, sigma_s;
  double kt_max = 0.0;
  std::vector<float> visible;  // 1 for solved bands, 0 for skipped ones and the padding
  // Sources [voxel][coef][stride]: the lights that stay put, and (split
  // volumes) the vehicle lamps' orders >= 2. Empty when there is none.
  std::vector<float> fixed, vehicle;
  // Diffuse irradiance [column][stride], less the veiled lamps' first
  // scattering where seabed_first_* carry it per point.
  std::vector<float> seabed_fixed, seabed_vehicle;
  // The world lamps' and (in the solve's frame, moved with the vehicle as
  // seabed_vehicle is) the vehicle lamps' first scattering on the seabed.
  detail::SeabedTable seabed_first_world, seabed_first_vehicle;
  // The solve kept the lamps' first scattering apart, and the field computes it
  // on seabed_nodes x seabed_nodes nodes per column (seabed_first.cpp).
  bool seabed_per_point = false;
  int seabed_nodes = 0;
  detail::GlowTable glow;  // with seabed_per_point and objects
  // Lamps are the only lights: the columns' diffuse light near an object, the
  // lamps' higher orders, is shaded as their first scattering is
  // (glow_occlusion.cpp).
  bool glow_shades_all = false;
  std::vector<float> seabed_albedo;                 // [stride]
  // The exact phase functions, for the veil: [kind][entry][stride] over
  // x = ((1 - mu) / 2)^(1/4) in [0, 1], fine near the forward peak. Kind 0 is
  // the base water, then the layers, then the plume's minerals.
  std::vector<float> phase;
  // The same layout for the phase functions the solve scattered with: delta-M
  // truncated to the SH order, sum over l <= L of (2l + 1) / 4pi (chi_l - f) P_l,
  // on the unscaled b. Irradiances scatter the sun's beam with it
  // (VeilPhase::irradiance). It rings below zero in places; irradiances
  // integrate it unclamped, as the solve's moments are.
  std::vector<float> phase_series;
  // The same layout for the exact ones less their delta-M forward peak
  // (optics::DeltaMPeak::rest), on the unscaled b (so mixtures of kinds add):
  // what irradiances scatter a lamp's light with, since the cut peak already
  // travels with the direct beams, and what the veil of a lamp that a frame
  // draws as a blurred point scatters with, for the drawn share
  // (LightField::LampImage). Equal to `phase` without delta-M.
  std::vector<float> phase_no_peak;
  // With sun_split: the base water's forward peak spread by n scatterings in
  // it, f times optics::peak_convolutions, [n - 2][entry][stride] for
  // n = 2..kSunPeakScatterings (sun_veil.cpp). Empty without delta-M.
  std::vector<float> sun_peak;
  int kinds = 1, mineral_kind = -1;
  std::vector<std::uint8_t> voxel_kind;  // varying water
  std::vector<float> mineral;  // varying water with a plume: minerals' share of b, [voxel][stride]
  detail::Vec3 solve_position = detail::Vec3::Zero();
  double solve_heading = 0.0;
  std::vector<detail::Vec3>
      lamp_offsets;  // the lamps' periodic copies (solver::lamp_images); {0} with open sides
  // The veiled lamps' copies around a point that the veil computes
  // (SolvedVolume::veil_cells), as cells from the point's own: (0, 0) first.
  int veil_cells = 0;
  std::vector<Eigen::Vector2i> veil_offsets;
  double kt_min = 0.0;  // the clearest solved band's K' (uniform water), 1/m
  // Uniform water: e^{-K' s} per band over s in steps of kAttenuationStep, to
  // twice the domain's diagonal ([entry][stride]): direct light and the veil.
  std::vector<float> attenuation;
  // Varying water with world_split: optical depth to each world lamp, per
  // scene light (empty for the others), at every voxel corner.
  std::vector<detail::TauGrid> world_tau;

  explicit Shared(const solver::SolvedVolume& v);
  std::size_t cell(std::size_t voxel) const { return uniform ? 0 : voxel; }
  const float* kt_at(std::size_t voxel) const {
    return kt.data() + cell(voxel) * std::size_t(stride);
  }
  const float* c_at(std::size_t voxel) const { return c.data() + cell(voxel) * std::size_t(stride); }

 private:
  void load_sources(const solver::SolvedVolume& v);
  void build_phase_tables(const solver::SolvedVolume& v);
  void build_sun_peak(const std::vector<optics::DeltaMPeak>& peaks, const std::vector<double>& f);
};

// ---------------------------------------------------------------------------
// What changes with the vehicle's pose.

struct LightField::Pose {
  scene::VehicleDesc vehicle;
  std::vector<detail::Lamp> lamps;  // every lamp, world frame
  std::vector<int> veil_lamps;      // the lamps whose first scattering is computed along rays
  struct Sun {
    detail::Vec3 direction;         // of travel in the water
    std::vector<float> irradiance;  // on a plane facing the beam, before attenuation
  };
  std::vector<Sun> suns;
  // The vehicle lamps' scattered light moves with the vehicle: a world point x
  // is found at turn * (x - position) + solve_position horizontally.
  Eigen::Matrix3d turn = Eigen::Matrix3d::Identity();
  detail::Vec3 position = detail::Vec3::Zero();
  bool moved = false;
  // Varying water: optical depth to each veil lamp (world lamps' in Shared,
  // the vehicle lamps' in own_tau).
  std::vector<const detail::TauGrid*> lamp_tau;
  std::vector<detail::TauGrid> own_tau;
  std::vector<float>
      seabed;  // diffuse seabed irradiance, the vehicle lamps' share moved: [column][stride]

  detail::Vec3 to_solve(const Shared& s, const detail::Vec3& x) const {
    detail::Vec3 r = x - position;
    r.z() = 0.0;
    detail::Vec3 out = turn * r + s.solve_position;
    out.z() = x.z();
    return out;
  }
};

namespace detail {

// A ray p + s d, 0 <= s <= t (d unit).
struct Ray {
  Vec3 p, d;
  double t = 0.0;
};

// Where the light scattered into a ray is added: to out and, if rate is not
// null, to rate (its derivative with respect to the ray's length t at t: what a
// slightly longer ray would add per metre). Each holds the stride's floats.
struct InScattered {
  float* out = nullptr;
  float* rate = nullptr;
  // If not null: the share of the lamps' veil in out that scattered in the
  // forward peak between its point and the ray's origin, (1 - e^{-(c - K') s})
  // of it, for the frames' peak blur.
  float* peak = nullptr;
};

// The phase functions a veil integral uses: the exact ones (what a camera
// sees), the exact ones less the share of their forward peak a frame draws
// as points (VeilQuery::drawn), or what irradiances scatter with, the cut
// peak already travelling with the direct beams: a lamp's light with the
// exact ones less their delta-M peak, since a lamp's lit water subtends a
// few scattering angles from a point and the solve's truncated series is not
// the water's phase function at any one of them (Fournier-Forand at SH order
// 3 sends 1.2 times the light out of a spot's cone); the sun's with the
// series, whose plane beam is integrated over whole hemispheres of angles,
// consistently with the solve's higher orders (docs/solver.md).
enum class VeilPhase { exact, no_peak, irradiance };

// Which veil a ray gathers: with which phase functions, and from every veil
// lamp or from one.
// With periodic sides a lamp's copies are named by their cell, (i, j) boxes
// away from the lamp in x and y.
struct VeilQuery {
  VeilPhase phase = VeilPhase::exact;
  std::optional<int> lamp;             // an index into Pose::veil_lamps; empty: every veil lamp
  std::optional<Eigen::Vector2i> copy;  // only this copy of each lamp
  int skip_within = -1;                 // >= 0: leave out the copies within this many cells
  // With VeilPhase::no_peak: the lamp copies the frame draws as points (the
  // others scatter with the exact phase functions).
  std::span<const LightField::LampImage> drawn;
};

// Optical depth of every band along a straight path inside the grid.
inline void optical_depth(const LightField::Shared& s, const Vec3& from, const Vec3& d, double len,
                          float* tau) {
  for (int k = 0; k < s.stride; ++k) tau[k] = 0.0f;
  if (s.uniform) {
    for (int k = 0; k < s.stride; ++k) tau[k] = s.kt[k] * static_cast<float>(len);
    return;
  }
  solver::march(s.grid, s.bounds.periodic_x, s.bounds.periodic_y, from, d, len,
                [&](std::size_t v, double l) {
                  const float* kt = s.kt_at(v);
                  const auto lf = static_cast<float>(l);
                  for (int k = 0; k < s.stride; ++k) tau[k] += kt[k] * lf;
                  return true;
                });
}

// Uniform water: e^{-K' len} per band, from the table (or computed past its end).
inline void attenuate(const LightField::Shared& s, double len, float* out) {
  const double u = len / kAttenuationStep;
  const std::size_t entries = s.attenuation.size() / std::size_t(s.stride);
  if (!(u < double(entries - 1))) {
    const auto l = static_cast<float>(len);
    for (int k = 0; k < s.stride; ++k) out[k] = fast_exp(-s.kt[k] * l);
    return;
  }
  const auto i = static_cast<std::size_t>(u);
  const auto f = static_cast<float>(u - double(i));
  const float* a = s.attenuation.data() + i * std::size_t(s.stride);
  const float* b = a + s.stride;
  for (int k = 0; k < s.stride; ++k) out[k] = a[k] + f * (b[k] - a[k]);
}

// exp(-integral of K') along a straight path inside the grid, per band.
inline void transmit(const LightField::Shared& s, const Vec3& from, const Vec3& d, double len,
                     float* out) {
  if (s.uniform) {
    attenuate(s, len, out);
    return;
  }
  optical_depth(s, from, d, len, out);
  for (int k = 0; k < s.stride; ++k) out[k] = fast_exp(-out[k]);
}

// Bilinear between column centres of a [column][stride] table at (x, y).
// One axis of a bilinear lookup on n nodes at c (in node units): the two
// nodes and the weight of the second, wrapped when periodic, clamped if not.
inline void bilinear_axis(double c, int n, bool periodic, int& i0, int& i1, double& f) {
  const double fl = std::floor(c);
  f = c - fl;
  i0 = static_cast<int>(fl);
  i1 = i0 + 1;
  if (periodic) {
    i0 = solver::wrap_index(i0, n);
    i1 = solver::wrap_index(i1, n);
  } else {
    if (c <= 0.0) i0 = i1 = 0, f = 0.0;
    if (c >= n - 1) i0 = i1 = n - 1, f = 0.0;
  }
}

// Adds the bilinear value at lattice coordinate (u, v) (node centres at
// integers) of table [nx * ny][stride]: wrapped across periodic sides, clamped
// at open ones.
inline void bilinear_add(const float* table, int nx, int ny, bool periodic_x, bool periodic_y, double u,
                         double v, int stride, float* out) {
  int i0, i1, j0, j1;
  double fx, fy;
  bilinear_axis(u, nx, periodic_x, i0, i1, fx);
  bilinear_axis(v, ny, periodic_y, j0, j1, fy);
  const float* a = table + (std::size_t(i0) + std::size_t(nx) * j0) * stride;
  const float* b = table + (std::size_t(i1) + std::size_t(nx) * j0) * stride;
  const float* c = table + (std::size_t(i0) + std::size_t(nx) * j1) * stride;
  const float* d = table + (std::size_t(i1) + std::size_t(nx) * j1) * stride;
  const auto wa = static_cast<float>((1 - fx) * (1 - fy)), wb = static_cast<float>(fx * (1 - fy)),
             wc = static_cast<float>((1 - fx) * fy), wd = static_cast<float>(fx * fy);
  for (int k = 0; k < stride; ++k) out[k] += wa * a[k] + wb * b[k] + wc * c[k] + wd * d[k];
}

// Occlusion rays beside objects (surfaces.cpp, glow_occlusion.cpp). An object
// at horizontal distance D at least, its top H above q, can block only
// directions below elevation atan(H / D): the share H^2 / (H^2 + D^2) of the
// cosine-weighted sky, 0 when q is above every object; below kMinOcclusion q
// is taken as open. Their azimuths are a Hammersley set (i's base-2 radical
// inverse) turned by a hash of q: no pattern across pixels, the same every frame.
inline constexpr double kMinOcclusion = 0.01;

inline double occlusion_band(const LightField::Shared& s, const Vec3& q) {
  const double h = s.clearance.top - q.z();
  if (!(h > 0.0)) return 0.0;
  const double d = s.clearance.horizontal(q);
  return h * h / (h * h + d * d);
}

inline double occlusion_spin(const Vec3& q) {
  const double turn = std::abs(std::sin(q.x() * 12.9898 + q.y() * 78.233) * 43758.5453);
  return turn - std::floor(turn);
}

inline double radical_inverse(unsigned i) {
  double inverse = 0.0, bit = 0.5;
  for (; i; i >>= 1, bit *= 0.5)
    if (i & 1u) inverse += bit;
  return inverse;
}

inline void column_lookup(const LightField::Shared& s, const std::vector<float>& table,
                          const Vec3& q, float* out) {
  const solver::Grid& g = s.grid;
  bilinear_add(table.data(), g.nx, g.ny, s.bounds.periodic_x, s.bounds.periodic_y,
               (q.x() - g.origin.x()) / g.voxel.x() - 0.5, (q.y() - g.origin.y()) / g.voxel.y() - 0.5,
               s.stride, out);
}

// Calls f(direction of travel, irradiance per band) for every light's direct
// beam at p (shadowed by objects, attenuated by K').
template <class F>
void each_beam(const LightField::Shared& s, const LightField::Pose& pose, const Vec3& p, F&& f) {
  float t[kMaxStride], e[kMaxStride];
  for (const Lamp& lamp : pose.lamps)
    for (const Vec3& off : lamp.copies) {  // the lamp, then its periodic copies (unshadowed)
      const Vec3 to = p - lamp.pos - off;
      const double r = to.norm();
      if (r < 1e-12) continue;  // at the lamp itself the beam is undefined
      const Vec3 d = to / r;
      const double fall = lamp.falloff(d.dot(lamp.axis)) / (r * r);
      if (fall <= 0.0) continue;
      if (off.isZero()) {
        if (!s.objects.empty() && !s.clearance.clear(p, -d) &&
            s.objects.intersect(lamp.pos, d, 1e-9, r).has_value())
          continue;
        transmit(s, lamp.pos, d, r, t);
      } else {
        transmit(s, p, -d, r, t);  // from p, inside the grid, wrapping
      }
      const auto ff = static_cast<float>(fall);
      for (int k = 0; k < s.stride; ++k) e[k] = lamp.intensity[k] * ff * t[k];
      f(d, e);
    }
  const double top = s.grid.origin.z() + s.grid.extent().z();
  for (const auto& sun : pose.suns) {
    const double len = std::max(0.0, (top - p.z()) / -sun.direction.z());
    if (!scene::reaches_from_top(s.bounds, s.grid.origin, s.grid.origin + s.grid.extent(), p, sun.direction))
      continue;
    if (!s.objects.empty() && !s.clearance.clear(p, -sun.direction) &&
        s.objects.intersect(p, -sun.direction, 1e-9, len).has_value())
      continue;
    transmit(s, p, -sun.direction, len, t);
    for (int k = 0; k < s.stride; ++k) e[k] = sun.irradiance[k] * t[k];
    f(sun.direction, e);
  }
}

// Optical depth from a lattice of points to a lamp at `lamp`: one node per voxel
// corner, or (corners false) a coarse cell-centred lattice (lamp_veil.cpp says
// why).
TauGrid lamp_tau_grid(const LightField::Shared& s, const Vec3& lamp, bool corners);

// Adds the stored sources' light along the ray (the lights that stay put, and
// the vehicle lamps' higher orders moved with the vehicle) to out and rate;
// leaves the transmittance to t in trans_end and, in varying water, the
// optical depth along the ray in track.
void add_stored(const LightField::Shared& sh, const LightField::Pose& pose, const Ray& ray,
                InScattered into, float* trans_end, TauTrack& track);

// Adds the veiled lamps' first scattering along the ray (the vehicle lamps in
// a split volume, the world lamps with world_split) to into; `track` holds the
// optical depth along the ray in varying water (from add_stored or track_ray).
void add_veil(const LightField::Shared& sh, const LightField::Pose& pose, const Ray& ray,
              const TauTrack& track, InScattered into, VeilQuery query = {});

// Adds the sun's first scattering along the ray in a volume with sun_split
// (sun_veil.cpp); add_veil calls it for a query of every veil lamp.
// glow_occlusion.cpp: the table, and what a surface at q with normal n
// receives of the veiled lamps' first scattering, as a share of the seabed's
// irradiance there, no object hiding it (on the seabed, 1 away from objects).
GlowTable build_glow_table(const LightField::Shared& sh);
float open_to_lamps(const LightField::Shared& s, const LightField::Pose& pose, const Vec3& q, const Vec3& n,
                    bool on_object);

void add_sun_veil(const LightField::Shared& sh, const LightField::Pose& pose, const Ray& ray, InScattered into,
                  VeilPhase phase);

// The optical depth along the ray, for the veil in varying water.
void track_ray(const LightField::Shared& sh, const Vec3& p, const Vec3& d, double t,
               TauTrack& track);

// Where add_stored and track_ray leave the optical depth along the ray being
// traced for add_veil: one per thread (in_scattering.cpp).
extern thread_local TauTrack ray_track;

}  // namespace detail
}  // namespace murk::lightfield
