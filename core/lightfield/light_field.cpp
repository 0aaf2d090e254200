#include "murk/core/lightfield/light_field.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <variant>
#include <vector>

#include "murk/core/lightfield/light_field_internal.h"
#include "murk/core/scene/boundaries.h"
#include "murk/core/solver/march.h"

namespace murk::lightfield {

using detail::add_stored;
using detail::add_veil;
using detail::column_lookup;
using detail::fast_exp;
using detail::heading_of;
using detail::kMaxStride;
using detail::kPi;
using detail::Lamp;
using detail::lamp_tau_grid;
using detail::ray_track;
using detail::TauGrid;
using detail::TauTrack;
using detail::transmit;
using detail::Vec3;

// ---------------------------------------------------------------------------
// Construction and poses (LightField::Shared is built in shared_data.cpp).

LightField::LightField(const solver::SolvedVolume& volume) {
  auto shared = std::make_shared<Shared>(volume);
  if (shared->world_split && !shared->uniform)
    for (const auto& l : shared->scene.lights) {
      const auto* lamp = std::get_if<scene::LampDesc>(&l.light);
      shared->world_tau.push_back(
          lamp && lamp->mount == scene::Mount::world
              ? lamp_tau_grid(*shared, scene::world_position(*lamp, shared->scene.vehicle), true)
              : TauGrid{});
    }
  shared_ = shared;
  *this = moved(volume.scene.vehicle);
  // The lamps' first scattering on the seabed needs the veil, so the field,
  // at the pose it was solved at; nothing else holds `shared` yet.
  build_seabed_first(*shared);
}

LightField LightField::moved(const scene::VehicleDesc& vehicle) const {
  const Shared& s = *shared_;
  auto pose = std::make_shared<Pose>();
  pose->vehicle = vehicle;
  const scene::SceneDesc& sc = s.scene;
  const scene::Boundaries& b = s.bounds;
  std::vector<std::size_t> veil_light;  // the scene light of each veil lamp
  for (const auto& l : sc.lights) {
    if (const auto* lamp = std::get_if<scene::LampDesc>(&l.light)) {
      Lamp m;
      m.pos = scene::world_position(*lamp, vehicle);
      m.axis = lamp->mount == scene::Mount::vehicle
                   ? (scene::world_from_vehicle(vehicle) * lamp->direction).normalized()
                   : lamp->direction.normalized();
      m.spot = lamp->spot;
      m.vehicle = lamp->mount == scene::Mount::vehicle;
      m.cos_inner = std::cos(lamp->inner_deg * kPi / 180.0);
      m.cos_outer = std::cos(lamp->outer_deg * kPi / 180.0);
      m.intensity.assign(std::size_t(s.stride), 0.0f);
      for (int k = 0; k < s.nb; ++k)
        m.intensity[k] = s.visible[k] * static_cast<float>(lamp->intensity_w_sr[k]);
      // A spot's copies whose outer cone misses the domain's bounding sphere send nothing.
      const Vec3 centre = s.grid.origin + 0.5 * s.grid.extent();
      const double radius = 0.5 * s.grid.extent().norm(), outer = lamp->outer_deg * kPi / 180.0;
      for (const Vec3& off : s.lamp_offsets) {
        const Vec3 to = centre - (m.pos + off);
        const double dist = to.norm();
        const bool reaches =
            !m.spot || dist <= radius ||
            std::acos(std::clamp(to.dot(m.axis) / dist, -1.0, 1.0)) - std::asin(radius / dist) <
                outer;
        if (off.isZero() || reaches) m.copies.push_back(off);
      }
      if (m.vehicle ? s.split : s.world_split) {
        pose->veil_lamps.push_back(static_cast<int>(pose->lamps.size()));
        veil_light.push_back(static_cast<std::size_t>(&l - sc.lights.data()));
      }
      pose->lamps.push_back(std::move(m));
    } else if (const auto* sun = std::get_if<scene::SunDesc>(&l.light)) {
      const scene::SunInWater sw = scene::sun_in_water(*sun, b);
      Pose::Sun beam{sw.direction, std::vector<float>(std::size_t(s.stride), 0.0f)};
      // Horizontal irradiance is kept through the surface (times T); on a plane
      // facing the refracted beam it is that over the beam's cosine.
      for (int k = 0; k < s.nb; ++k)
        beam.irradiance[k] =
            s.visible[k] * static_cast<float>(sun->irradiance_w_m2[k] * sw.cos_air *
                                              sw.transmitted / -sw.direction.z());
      pose->suns.push_back(std::move(beam));
    }
  }
  const double turn = s.solve_heading - heading_of(vehicle);
  pose->turn = Eigen::AngleAxisd(turn, Vec3::UnitZ()).toRotationMatrix();
  pose->position = vehicle.position;
  pose->moved =
      (vehicle.position - s.solve_position).head<2>().norm() > 1e-12 || std::abs(turn) > 1e-12;
  if (!s.uniform) {
    pose->own_tau.reserve(pose->veil_lamps.size());  // no reallocation: lamp_tau points into it
    for (std::size_t li = 0; li < pose->veil_lamps.size(); ++li) {
      const Lamp& lamp = pose->lamps[std::size_t(pose->veil_lamps[li])];
      if (lamp.vehicle) {
        pose->own_tau.push_back(lamp_tau_grid(s, lamp.pos, false));
        pose->lamp_tau.push_back(&pose->own_tau.back());
      } else {
        pose->lamp_tau.push_back(&s.world_tau[veil_light[li]]);
      }
    }
  }
  pose->seabed = s.seabed_fixed;
  if (!s.seabed_vehicle.empty()) {
    const solver::Grid& g = s.grid;
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const Vec3 q = g.centre(i, j, 0);
        column_lookup(s, s.seabed_vehicle, pose->moved ? pose->to_solve(s, q) : q,
                      pose->seabed.data() + (std::size_t(i) + std::size_t(g.nx) * j) * s.stride);
      }
  }
  return LightField(shared_, std::move(pose));
}

const scene::VehicleDesc& LightField::vehicle() const {
  return pose_->vehicle;
}
int LightField::bands() const {
  return shared_->nb;
}
int LightField::band_stride() const {
  return shared_->stride;
}
const scene::SceneDesc& LightField::scene() const {
  return shared_->scene;
}
bool LightField::uniform_water() const {
  return shared_->uniform;
}

double LightField::extinction(int band, const Eigen::Vector3d& p) const {
  const Shared& s = *shared_;
  const auto c = s.grid.locate(p);
  return s.kt[s.cell(s.grid.index(c[0], c[1], c[2])) * s.stride + band];
}

double LightField::unscaled_extinction(int band, const Eigen::Vector3d& p) const {
  const Shared& s = *shared_;
  const auto c = s.grid.locate(p);
  return s.c[s.cell(s.grid.index(c[0], c[1], c[2])) * s.stride + band];
}

// ---------------------------------------------------------------------------
// Geometry and transmittance.

namespace {

// A point of a periodic domain, moved into the box.
Vec3 wrap_lateral(const LightField::Shared& s, Vec3 q) {
  const Vec3 lo = s.grid.origin, ext = s.grid.extent();
  for (int a = 0; a < 2; ++a)
    if (a == 0 ? s.bounds.periodic_x : s.bounds.periodic_y)
      q[a] = lo[a] + std::fmod(std::fmod(q[a] - lo[a], ext[a]) + ext[a], ext[a]);
  return q;
}

}  // namespace

RayStop LightField::trace(const Eigen::Vector3d& p, const Eigen::Vector3d& d) const {
  const Shared& s = *shared_;
  RayStop stop = trace_water(p, d);
  const bool clear = stop.end == RayEnd::seabed && s.clearance.clear(p + stop.t * d, -d);
  if (s.objects.empty() || clear) return stop;
  if (const auto hit = s.objects.intersect(p, d, 1e-9, stop.t)) {
    stop.t = hit->t;
    stop.end = RayEnd::object;
    stop.object = static_cast<int>(hit->object);
    stop.normal = hit->normal;
    const bool periodic = s.bounds.periodic_x || s.bounds.periodic_y;
    stop.point = periodic ? wrap_lateral(s, p + stop.t * d) : Vec3(p + stop.t * d);
  }
  return stop;
}

RayStop LightField::trace_water(const Eigen::Vector3d& p, const Eigen::Vector3d& d) const {
  const Shared& s = *shared_;
  const solver::Grid& g = s.grid;
  const Vec3 lo = g.origin, hi = g.origin + g.extent();
  RayStop stop;
  double t = 1e3 * g.extent().norm();
  if (d.z() < 0.0) {
    t = (lo.z() - p.z()) / d.z();
    stop.end = s.bounds.seabed ? RayEnd::seabed : RayEnd::none;
  } else if (d.z() > 0.0) {
    t = (hi.z() - p.z()) / d.z();
    stop.end = RayEnd::top;
  }
  for (int a = 0; a < 2; ++a) {
    if ((a == 0 && s.bounds.periodic_x) || (a == 1 && s.bounds.periodic_y) || d[a] == 0.0) continue;
    const double ta = ((d[a] > 0.0 ? hi[a] : lo[a]) - p[a]) / d[a];
    if (ta < t) {
      t = ta;
      stop.end = RayEnd::none;
    }
  }
  // A ray along a periodic side meets the top or the seabed only after
  // thousands of kilometres, or never: it ends in the water at a thousand
  // diagonals, where any water has absorbed it (and marches stay finite).
  const double far = 1e3 * g.extent().norm();
  if (t > far) {
    t = far;
    stop.end = RayEnd::none;
  }
  t = std::max(t, 0.0);
  const bool periodic = s.bounds.periodic_x || s.bounds.periodic_y;
  stop.t = t;
  stop.point = periodic ? wrap_lateral(s, p + t * d) : Vec3(p + t * d);
  return stop;
}

void LightField::transmittance(const Eigen::Vector3d& p, const Eigen::Vector3d& d, double t,
                               std::span<float> out, std::span<float> unscaled) const {
  const Shared& s = *shared_;
  transmit(s, p, d, t, out.data());
  if (unscaled.empty()) return;
  const auto l = static_cast<float>(t);
  if (s.uniform) {
    for (int k = 0; k < s.stride; ++k) unscaled[k] = fast_exp(-s.c[k] * l);
    return;
  }
  for (int k = 0; k < s.stride; ++k) unscaled[k] = 0.0f;
  solver::march(s.grid, s.bounds.periodic_x, s.bounds.periodic_y, p, d, t,
                [&](std::size_t v, double len) {
                  const float* c = s.c.data() + s.cell(v) * std::size_t(s.stride);
                  const auto lf = static_cast<float>(len);
                  for (int k = 0; k < s.stride; ++k) unscaled[k] += c[k] * lf;
                  return true;
                });
  for (int k = 0; k < s.stride; ++k) unscaled[k] = fast_exp(-unscaled[k]);
}

// ---------------------------------------------------------------------------
// Radiance: the stored sources and the veil along the ray (in_scattering.cpp,
// lamp_veil.cpp), plus the surface it ends on (surfaces.cpp).

void LightField::radiance_into(const Eigen::Vector3d& p, const Eigen::Vector3d& from, int depth,
                               bool with_veil, std::span<float> out, RayStop* stop_out) const {
  const Shared& s = *shared_;
  RayStop stop = trace(p, from);
  if (stop_out) *stop_out = stop;
  float trans[kMaxStride], end[kMaxStride];
  for (int k = 0; k < s.stride; ++k) out[k] = 0.0f;
  TauTrack& track = ray_track;
  add_stored(s, *pose_, {p, from, stop.t}, {out.data(), nullptr}, trans, track);
  if (with_veil) add_veil(s, *pose_, {p, from, stop.t}, track, {out.data(), nullptr});
  end_radiance_at(stop, from, depth, with_veil, std::span<float>(end, std::size_t(s.stride)));
  for (int k = 0; k < s.stride; ++k) out[k] += trans[k] * end[k];
}

std::vector<double> LightField::radiance(const Eigen::Vector3d& p, const Eigen::Vector3d& from,
                                         SurfaceHit* hit) const {
  float l[kMaxStride];
  RayStop stop;
  radiance_into(p, from.normalized(), 0, true, std::span<float>(l, std::size_t(shared_->stride)),
                &stop);
  if (hit) *hit = {stop.surface() ? stop.t : std::numeric_limits<double>::infinity(), stop.object};
  return std::vector<double>(l, l + bands());
}

}  // namespace murk::lightfield
