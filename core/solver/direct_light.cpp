#include "murk/core/solver/direct_light.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "murk/core/optics/interface.h"
#include "murk/core/solver/march.h"
#include "murk/core/solver/spherical_harmonics.h"

namespace murk::solver {

namespace {
using Vec3 = Eigen::Vector3d;

// Solid angle of triangle (a, b, c) seen from the origin (Van Oosterom & Strackee 1983).
double triangle_solid_angle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  const double num = std::abs(a.dot(b.cross(c)));
  const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
  return 2.0 * std::atan2(num, den);
}

// Tracks one ray's power per band through the grid until it is spent or leaves.
class RayTracer {
 public:
  // near_cells >= 0: collisions more than near_cells cells from where the ray
  // started (in x or y) go to the light's far part.
  RayTracer(const Grid& g, const scene::Boundaries& b, const std::vector<BandMedium>& media,
            const scene::ObjectSet& objects, DirectLoad& load, LightLoad& light, int sh_order, int near_cells = -1)
      : g_(g), b_(b), media_(media), objects_(objects), load_(load), light_(light), nb_(static_cast<int>(media.size())),
        near_cells_(near_cells), sh_order_(sh_order), y_(static_cast<std::size_t>(light.moments)) {}

  void trace(Vec3 p, Vec3 d, std::vector<double> w) {
    double w0 = 0.0;
    for (double x : w) w0 += x;
    if (!(w0 > 0.0)) return;
    const double t_far = 1e3 * g_.extent().norm();
    // The cells the ray has crossed before this leg (reflections restart p in the box).
    Eigen::Vector2d cells_before = Eigen::Vector2d::Zero();
    const Vec3 lo = g_.origin, ext = g_.extent();
    for (int bounce = 0; bounce < 64; ++bounce) {
      eval_sh(sh_order_, d, y_);
      double t_obj = t_far;
      std::optional<scene::Hit> hit;
      if (!objects_.empty()) {
        hit = objects_.intersect(p, d, 1e-9, t_far);
        if (hit) t_obj = hit->t;
      }
      bool spent = false;
      double t_leg = 0.0;
      const MarchEnd end = march(g_, b_.periodic_x, b_.periodic_y, p, d, t_obj, [&](std::size_t v, double len) {
        bool far = false;
        if (near_cells_ >= 0) {
          const Vec3 mid = p + (t_leg + 0.5 * len) * d;
          const double cx = cells_before.x() + std::floor((mid.x() - lo.x()) / ext.x());
          const double cy = cells_before.y() + std::floor((mid.y() - lo.y()) / ext.y());
          far = std::max(std::abs(cx), std::abs(cy)) > near_cells_;
        }
        t_leg += len;
        double* collided = (far ? light_.far_collided : light_.collided).data() + v * nb_;
        double left = 0.0, dep_sum = 0.0;
        for (int k = 0; k < nb_; ++k) {
          const BandMedium& m = media_[k];
          const double dep = w[k] * -std::expm1(-m.sigma_t[m.at(v)] * len);
          collided[k] += dep;
          w[k] -= dep;
          dep_sum += dep;
          left += w[k];
        }
        float* moments = (far ? light_.far_direction : light_.direction).data() + v * light_.moments;
        for (int i = 0; i < light_.moments; ++i) moments[i] += static_cast<float>(dep_sum * y_[i]);
        spent = left < 1e-13 * w0;
        return !spent;
      });
      if (spent || end.exit == MarchExit::stopped) {
        if (hit && !spent && end.t >= t_obj - 1e-12) {
          // On an object: it absorbs 1 - albedo and re-emits the rest isotropically
          // into the voxel just in front of it.
          const auto& albedo = objects_.albedo(hit->object);
          // Objects repeat across periodic sides, so the hit may be a copy
          // outside the box: its voxel is the box's own, wrapped.
          const auto cell = g_.locate(wrapped(p + (t_obj - 1e-6) * d));
          const std::size_t v = g_.index(cell[0], cell[1], cell[2]);
          for (int k = 0; k < nb_; ++k) {
            load_.object_reflected[v * nb_ + k] += albedo[k] * w[k];
            load_.tallies[k].objects_absorbed += (1.0 - albedo[k]) * w[k];
          }
        } else {
          for (int k = 0; k < nb_; ++k) load_.tallies[k].lost += w[k];
        }
        return;
      }
      if (end.exit == MarchExit::bottom && b_.seabed) {
        const std::size_t col = std::size_t(end.i) + std::size_t(g_.nx) * end.j;
        for (int k = 0; k < nb_; ++k) load_.seabed[col * nb_ + k] += w[k];
        return;
      }
      if (end.exit == MarchExit::top && b_.water_surface) {
        // Partly reflected back down (all of it beyond the critical angle).
        const double r = optics::fresnel_reflectance(d.z(), b_.water_index, 1.0);
        for (int k = 0; k < nb_; ++k) {
          load_.tallies[k].escaped += (1.0 - r) * w[k];
          w[k] *= r;
        }
        if (r <= 0.0) return;
        d.z() = -d.z();
        p = end.point;
        p.z() = std::min(p.z(), g_.origin.z() + g_.extent().z() - 1e-9 * g_.voxel.z());
        // The march went on across periodic sides without moving p back into
        // the box; the next one starts where p is, so move it there (march
        // clamps a start outside the box to the nearest edge voxel).
        const Vec3 in_box = wrapped(p);
        for (int a = 0; a < 2; ++a) cells_before[a] += std::round((p[a] - in_box[a]) / ext[a]);
        p = in_box;
        continue;
      }
      for (int k = 0; k < nb_; ++k) load_.tallies[k].escaped += w[k];
      return;
    }
    for (int k = 0; k < nb_; ++k) load_.tallies[k].lost += w[k];
  }

 private:
  // p moved by whole periods along the periodic sides into the box.
  Vec3 wrapped(Vec3 p) const {
    const Vec3 lo = g_.origin, ext = g_.extent();
    for (int a = 0; a < 2; ++a)
      if (a == 0 ? b_.periodic_x : b_.periodic_y)
        p[a] = lo[a] + std::fmod(std::fmod(p[a] - lo[a], ext[a]) + ext[a], ext[a]);
    return p;
  }

  const Grid& g_;
  const scene::Boundaries& b_;
  const std::vector<BandMedium>& media_;
  const scene::ObjectSet& objects_;
  DirectLoad& load_;
  LightLoad& light_;
  int nb_;
  int near_cells_;
  int sh_order_;
  std::vector<double> y_;  // Y_lm of the current leg's direction
};

void load_lamp(const scene::LampDesc& lamp, const scene::VehicleDesc& vehicle, const Grid& g,
               int s, RayTracer& tracer, DirectLoad& load) {
  const int nb = load.bands;
  const Vec3 pos = scene::world_position(lamp, vehicle);
  const Vec3 axis = lamp.mount == scene::Mount::vehicle
                        ? (scene::world_from_vehicle(vehicle) * lamp.direction).normalized()
                        : lamp.direction;
  // The rays: one toward each sub-patch of every boundary face, carrying the
  // intensity times the patch's solid angle (the patches tile the sphere).
  struct Ray {
    Vec3 dir;
    double weight;  // falloff x solid angle, sr
  };
  std::vector<Ray> rays;
  const Vec3 lo = g.origin, hi = g.origin + g.extent();
  for (int face = 0; face < 6; ++face) {
    const int w_axis = face / 2, u_axis = (w_axis + 1) % 3, v_axis = (w_axis + 2) % 3;
    const double w_val = face % 2 ? hi[w_axis] : lo[w_axis];
    const int nu = (u_axis == 0 ? g.nx : u_axis == 1 ? g.ny : g.nz) * s;
    const int nv = (v_axis == 0 ? g.nx : v_axis == 1 ? g.ny : g.nz) * s;
    const double du = g.extent()[u_axis] / nu, dv = g.extent()[v_axis] / nv;
    for (int iu = 0; iu < nu; ++iu)
      for (int iv = 0; iv < nv; ++iv) {
        Vec3 c[4];
        for (int q = 0; q < 4; ++q) {
          c[q][w_axis] = w_val;
          c[q][u_axis] = lo[u_axis] + (iu + (q == 1 || q == 2 ? 1 : 0)) * du;
          c[q][v_axis] = lo[v_axis] + (iv + (q >= 2 ? 1 : 0)) * dv;
          c[q] -= pos;
        }
        const double sa = triangle_solid_angle(c[0], c[1], c[2]) + triangle_solid_angle(c[0], c[2], c[3]);
        if (!(sa > 0.0)) continue;
        const Vec3 dir = (0.25 * (c[0] + c[1] + c[2] + c[3])).normalized();
        const double f = lamp.falloff(dir.dot(axis));
        if (f > 0.0) rays.push_back({dir, f * sa});
      }
  }
  // A lamp strictly inside the box sends all its power in: rescale so the
  // sampled cone carries exactly I x (effective solid angle). On the boundary,
  // what points outward leaves at once.
  const double omega = scene::lamp_solid_angle(lamp);
  double launched = 0.0;
  for (const auto& r : rays) launched += r.weight;
  const bool inside = (pos - lo).minCoeff() > 1e-9 && (hi - pos).minCoeff() > 1e-9;
  const double gain = launched > 0.0 ? (inside ? omega / launched : std::min(1.0, omega / launched)) : 0.0;
  for (int k = 0; k < nb; ++k) {
    load.tallies[k].emitted += lamp.intensity_w_sr[k] * omega;
    load.tallies[k].escaped += lamp.intensity_w_sr[k] * (omega - launched * gain);
  }
  std::vector<double> w(static_cast<std::size_t>(nb));
  for (const auto& r : rays) {
    for (int k = 0; k < nb; ++k) w[k] = lamp.intensity_w_sr[k] * r.weight * gain;
    tracer.trace(pos, r.dir, w);
  }
}

LightLoad& new_light(DirectLoad& load, std::size_t voxels, int moments) {
  LightLoad& ll = load.lights.emplace_back();
  ll.moments = moments;
  ll.collided.assign(voxels * load.bands, 0.0);
  ll.direction.assign(voxels * moments, 0.0f);
  return ll;
}

}  // namespace

DirectLoad load_direct(const scene::SceneDesc& scene, const Grid& g,
                       const scene::Boundaries& b, const std::vector<BandMedium>& media,
                       const scene::ObjectSet& objects, const LoadOptions& options) {
  DirectLoad load;
  const int nb = static_cast<int>(media.size());
  load.bands = nb;
  load.seabed.assign(g.columns() * nb, 0.0);
  load.object_reflected.assign(g.count() * nb, 0.0);
  load.tallies.assign(nb, {});
  const int s = std::max(1, options.rays_per_patch);
  const int order = std::max(0, options.sh_order);
  const int moments = (order + 1) * (order + 1);
  for (const auto& light : scene.lights) {
    if (const auto* lamp = std::get_if<scene::LampDesc>(&light.light)) {
      LightLoad& ll = new_light(load, g.count(), moments);
      const bool split = options.near_cells >= 0 && (b.periodic_x || b.periodic_y);
      if (split) {
        ll.far_collided.assign(g.count() * nb, 0.0);
        ll.far_direction.assign(g.count() * moments, 0.0f);
      }
      RayTracer tracer(g, b, media, objects, load, ll, order, split ? options.near_cells : -1);
      load_lamp(*lamp, scene.vehicle, g, s, tracer, load);
    } else if (const auto* sun = std::get_if<scene::SunDesc>(&light.light)) {
      LightLoad& ll = new_light(load, g.count(), moments);
      RayTracer tracer(g, b, media, objects, load, ll, order);
      const scene::SunInWater sw = scene::sun_in_water(*sun, b);
      const double top = g.origin.z() + g.extent().z() - 1e-9 * g.voxel.z();
      const double da = g.voxel.x() * g.voxel.y() / (s * s);
      std::vector<double> w(static_cast<std::size_t>(nb));
      for (int k = 0; k < nb; ++k) {
        w[k] = sun->irradiance_w_m2[k] * sw.cos_air * sw.transmitted * da;
        load.tallies[k].emitted += w[k] * g.nx * g.ny * s * s;
      }
      for (int j = 0; j < g.ny * s; ++j)
        for (int i = 0; i < g.nx * s; ++i) {
          const Vec3 p(g.origin.x() + (i + 0.5) * g.voxel.x() / s, g.origin.y() + (j + 0.5) * g.voxel.y() / s, top);
          tracer.trace(p, sw.direction, w);
        }
    }
  }
  return load;
}

std::vector<Eigen::Vector3d> lamp_images(const Grid& g, const scene::Boundaries& b, const std::vector<BandMedium>& media,
                                         double depth) {
  std::vector<Vec3> images{Vec3::Zero()};
  if (!b.periodic_x && !b.periodic_y) return images;
  double k_min = std::numeric_limits<double>::infinity();
  for (const auto& m : media)
    for (double k : m.sigma_t) k_min = std::min(k_min, k);
  const double reach = depth / std::max(k_min, 1e-9);
  const Vec3 size = g.extent();
  auto cells = [&](bool periodic, double l) {
    return periodic ? std::min(kMaxLampImages, static_cast<int>(std::ceil(reach / l))) : 0;
  };
  const int mx = cells(b.periodic_x, size.x()), my = cells(b.periodic_y, size.y());
  for (int i = -mx; i <= mx; ++i)
    for (int j = -my; j <= my; ++j) {
      const Vec3 off(i * size.x(), j * size.y(), 0.0);
      if ((i || j) && off.norm() <= reach) images.push_back(off);
    }
  std::stable_sort(images.begin() + 1, images.end(),
                   [](const Vec3& a, const Vec3& c) { return a.squaredNorm() < c.squaredNorm(); });
  return images;
}

std::vector<DirectBeam> direct_beams_at(const scene::SceneDesc& scene, const Grid& g,
                                        const scene::Boundaries& b, const std::vector<BandMedium>& media,
                                        const scene::ObjectSet& objects, const Eigen::Vector3d& p) {
  return direct_beams_at(scene, g, b, media, objects, lamp_images(g, b, media), p);
}

std::vector<DirectBeam> direct_beams_at(const scene::SceneDesc& scene, const Grid& g,
                                        const scene::Boundaries& b, const std::vector<BandMedium>& media,
                                        const scene::ObjectSet& objects,
                                        const std::vector<Eigen::Vector3d>& images, const Eigen::Vector3d& p) {
  const int nb = static_cast<int>(media.size());
  std::vector<DirectBeam> beams;
  // Optical depth along a straight path from a point inside the grid (wrapping
  // round periodic sides; the sun's path runs straight up to the surface).
  auto transmittance = [&](const Vec3& from, const Vec3& d, double len, bool shadows, std::vector<double>& out) {
    std::vector<double> tau(static_cast<std::size_t>(nb), 0.0);
    const bool uniform = std::all_of(media.begin(), media.end(), [](const BandMedium& m) { return m.stride == 0; });
    if (uniform) {
      // Homogeneous water: the optical depth is K' times the length; no traversal.
      for (int k = 0; k < nb; ++k) tau[k] = media[k].sigma_t[0] * len;
    } else {
      march(g, b.periodic_x, b.periodic_y, from, d, len, [&](std::size_t v, double l) {
        for (int k = 0; k < nb; ++k) tau[k] += media[k].sigma_t[media[k].at(v)] * l;
        return true;
      });
    }
    const bool shadowed = shadows && !objects.empty() && objects.intersect(from, d, 1e-9, len).has_value();
    out.resize(static_cast<std::size_t>(nb));
    for (int k = 0; k < nb; ++k) out[k] = shadowed ? 0.0 : std::exp(-tau[k]);
  };
  std::vector<double> t;
  for (const auto& light : scene.lights) {
    if (const auto* lamp = std::get_if<scene::LampDesc>(&light.light)) {
      const Vec3 axis = lamp->mount == scene::Mount::vehicle
                            ? (scene::world_from_vehicle(scene.vehicle) * lamp->direction).normalized()
                            : lamp->direction;
      for (const Vec3& off : images) {
        const Vec3 pos = scene::world_position(*lamp, scene.vehicle) + off;
        const Vec3 to = p - pos;
        const double r = to.norm();
        if (r < 1e-12) continue;  // at the lamp itself the beam is undefined
        const Vec3 d = to / r;
        const double f = lamp->falloff(d.dot(axis)) / (r * r);
        if (!(f > 0.0) && !off.isZero()) continue;
        // A copy lies outside the grid: march back from p (inside), wrapping
        // round the sides; objects shadow only the lamp itself (as the loading's
        // wrapped rays and the reference do).
        if (off.isZero()) transmittance(pos, d, r, true, t);
        else transmittance(p, -d, r, false, t);
        DirectBeam beam{d, std::vector<double>(static_cast<std::size_t>(nb))};
        for (int k = 0; k < nb; ++k) beam.irradiance[k] = lamp->intensity_w_sr[k] * f * t[k];
        beams.push_back(beam);
      }
    } else if (const auto* sun = std::get_if<scene::SunDesc>(&light.light)) {
      const scene::SunInWater sw = scene::sun_in_water(*sun, b);
      const double top = g.origin.z() + g.extent().z();
      const double len = (top - p.z()) / -sw.direction.z();
      if (!scene::reaches_from_top(b, g.origin, g.origin + g.extent(), p, sw.direction)) continue;
      transmittance(p, -sw.direction, len, true, t);
      DirectBeam beam{sw.direction, std::vector<double>(static_cast<std::size_t>(nb))};
      // Horizontal irradiance is kept through the surface (times T); on a plane
      // facing the refracted beam it is that over the beam's cosine.
      for (int k = 0; k < nb; ++k)
        beam.irradiance[k] = sun->irradiance_w_m2[k] * sw.cos_air * sw.transmitted / -sw.direction.z() * t[k];
      beams.push_back(beam);
    }
  }
  return beams;
}

}  // namespace murk::solver
