#include "murk/core/reference/tracer.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>
#include <numbers>

#include "murk/core/optics/interface.h"
#include "murk/core/optics/water_iop.h"

namespace murk::reference {

namespace {
constexpr double kPi = std::numbers::pi;

std::uint64_t mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// The angle between unit vectors, at least 1e-9 rad: sampled directions
// closer to their axis than doubles resolve come out on it, where a
// power-law forward peak is infinite; its density is read just off it.
double angle_between(const Vec3& a, const Vec3& b) {
  return std::max(1e-9, std::atan2(a.cross(b).norm(), a.dot(b)));
}

// A direction at angle acos(mu) from `axis`, azimuth uniform.
Vec3 around(const Vec3& axis, double mu, double u) {
  const Vec3 a = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 t = axis.cross(a).normalized();
  const Vec3 b = axis.cross(t);
  const double s = std::sqrt(std::max(0.0, 1.0 - mu * mu));
  const double phi = 2.0 * kPi * u;
  return (mu * axis + s * (std::cos(phi) * t + std::sin(phi) * b)).normalized();
}

BandWater::Part part_of(const optics::WaterIop& w, int band) {
  return {w.sigma_a[band], w.sigma_s[band], w.phase[static_cast<std::size_t>(band)]};
}
}  // namespace

AngleSampler::AngleSampler(const optics::PhaseFunction& phase) {
  // 0, then 1e-7 ... 0.1 rad log-spaced, then linear to pi.
  theta_.push_back(0.0);
  for (int i = 0; i <= 240; ++i) theta_.push_back(1e-7 * std::pow(1e6, i / 240.0));
  for (int i = 1; i <= 240; ++i) theta_.push_back(0.1 + (kPi - 0.1) * i / 240.0);
  cdf_.assign(theta_.size(), 0.0);
  for (std::size_t i = 1; i < theta_.size(); ++i) {
    const double mid = i == 1 ? 0.5 * theta_[1] : std::sqrt(theta_[i - 1] * theta_[i]);
    cdf_[i] = cdf_[i - 1] + phase.eval_angle(mid) * (theta_[i] - theta_[i - 1]);
  }
  // P(alpha) = cdf(pi) - cdf(alpha), integrated by trapezoids over each bin.
  glow_cdf_.assign(theta_.size(), 0.0);
  for (std::size_t i = 1; i < theta_.size(); ++i)
    glow_cdf_[i] = glow_cdf_[i - 1] +
                   0.5 * ((cdf_.back() - cdf_[i - 1]) + (cdf_.back() - cdf_[i])) * (theta_[i] - theta_[i - 1]);
}

double AngleSampler::sample_glow(double u) const {
  const double c = u * glow_cdf_.back();
  const auto it = std::upper_bound(glow_cdf_.begin(), glow_cdf_.end(), c);
  const std::size_t i =
      std::clamp<std::size_t>(static_cast<std::size_t>(it - glow_cdf_.begin()), 1, glow_cdf_.size() - 1);
  const double mass = glow_cdf_[i] - glow_cdf_[i - 1];
  const double f = mass > 0.0 ? (c - glow_cdf_[i - 1]) / mass : 0.0;
  return std::clamp(theta_[i - 1] + f * (theta_[i] - theta_[i - 1]), 0.0, kPi);
}

double AngleSampler::glow_density(double alpha) const {
  const std::size_t i = bin(alpha);
  return (glow_cdf_[i] - glow_cdf_[i - 1]) / (theta_[i] - theta_[i - 1]) / glow_cdf_.back();
}

std::size_t AngleSampler::bin(double theta) const {
  const auto it = std::upper_bound(theta_.begin(), theta_.end(), theta);
  return std::clamp<std::size_t>(static_cast<std::size_t>(it - theta_.begin()), 1,
                                 theta_.size() - 1);
}

double AngleSampler::cumulative(double theta) const {
  const std::size_t i = bin(theta);
  const double f = std::clamp((theta - theta_[i - 1]) / (theta_[i] - theta_[i - 1]), 0.0, 1.0);
  return cdf_[i - 1] + f * (cdf_[i] - cdf_[i - 1]);
}

double AngleSampler::sample(double lo, double hi, double u) const {
  const double c_lo = cumulative(lo), c = c_lo + u * (cumulative(hi) - c_lo);
  const auto it = std::upper_bound(cdf_.begin(), cdf_.end(), c);
  const std::size_t i =
      std::clamp<std::size_t>(static_cast<std::size_t>(it - cdf_.begin()), 1, cdf_.size() - 1);
  const double mass = cdf_[i] - cdf_[i - 1];
  const double f = mass > 0.0 ? (c - cdf_[i - 1]) / mass : 0.0;
  return std::clamp(theta_[i - 1] + f * (theta_[i] - theta_[i - 1]), lo, hi);
}

double AngleSampler::density(double theta, double lo, double hi) const {
  const double norm = cumulative(hi) - cumulative(lo);
  const std::size_t i = bin(theta);
  return norm > 0.0 ? (cdf_[i] - cdf_[i - 1]) / (theta_[i] - theta_[i - 1]) / norm : 0.0;
}

std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  return mix(mix(mix(mix(seed) ^ a) ^ b) ^ c);
}

Tracer::Tracer(const scene::SceneDesc& s)
    : Tracer(s, scene::world_from_vehicle(s.vehicle), s.vehicle.position) {}

Tracer::Tracer(const scene::SceneDesc& s, const Eigen::Matrix3d& world_from_vehicle,
               const Vec3& vehicle_position)
    : scene_(&s),
      bounds_(scene::boundaries_of(s.domain)),
      lo_(s.domain.min),
      hi_(s.domain.max),
      size_(s.domain.size()),
      objects_(s) {
  const auto& wl = s.wavelengths;
  const optics::WaterIop base = optics::make_water_iop(s.water, wl);
  std::vector<optics::WaterIop> layers;
  for (const auto& l : s.layers) layers.push_back(optics::make_water_iop(l.water, wl));
  optics::WaterIop with_minerals = base;
  if (s.plume) with_minerals = optics::add_minerals(base, 1.0, optics::PhaseDesc{});
  double c_min = 1e300;
  for (int k = 0; k < wl.size(); ++k) {
    BandWater w;
    w.base = part_of(base, k);
    double maj = w.base.a + w.base.b;
    for (std::size_t l = 0; l < layers.size(); ++l) {
      w.layers.push_back({s.layers[l].z_min, s.layers[l].z_max, part_of(layers[l], k)});
      maj = std::max(maj, layers[l].sigma_a[k] + layers[l].sigma_s[k]);
    }
    if (s.plume) {
      w.plume = &*s.plume;
      w.a_mineral = with_minerals.sigma_a[k] - base.sigma_a[k];
      w.b_mineral = with_minerals.sigma_s[k] - base.sigma_s[k];
      maj += s.plume->concentration_g_m3 * (w.a_mineral + w.b_mineral);
    }
    w.majorant = maj;
    w.band = k;
    w.angles.emplace_back(w.base.phase);
    for (const auto& l : w.layers) w.angles.emplace_back(l.part.phase);
    if (w.plume) w.angles.emplace_back(w.mineral);
    c_min = std::min(c_min, w.base.a + w.base.b);
    water_.push_back(std::move(w));
  }
  for (const auto& l : s.lights) {
    if (const auto* lamp = std::get_if<scene::LampDesc>(&l.light)) {
      const bool on_vehicle = lamp->mount == scene::Mount::vehicle;
      const Vec3 pos = on_vehicle ? Vec3(vehicle_position + world_from_vehicle * lamp->position)
                                  : lamp->position;
      const Vec3 axis =
          on_vehicle ? Vec3((world_from_vehicle * lamp->direction).normalized()) : lamp->direction;
      lamps_.push_back({pos, axis, lamp, scene::lamp_solid_angle(*lamp)});
    } else if (const auto* sun = std::get_if<scene::SunDesc>(&l.light)) {
      sun_ = sun;
      sun_w_ = scene::sun_in_water(*sun, bounds_);
    }
  }
  // Periodic copies of the lamps, as far out as e^-30 of attenuation.
  lamp_images_.push_back(Vec3::Zero());
  if (periodic()) {
    const double reach = 30.0 / std::max(c_min, 1e-6);
    const int mx = std::min(50, static_cast<int>(std::ceil(reach / size_.x())));
    const int my = std::min(50, static_cast<int>(std::ceil(reach / size_.y())));
    for (int i = -mx; i <= mx; ++i)
      for (int j = -my; j <= my; ++j)
        if (i || j) {
          lamp_images_.emplace_back(i * size_.x(), j * size_.y(), 0.0);
          const double r = lamp_images_.back().norm();
          image_cdf_.push_back((image_cdf_.empty() ? 0.0 : image_cdf_.back()) +
                               std::exp(-c_min * r) / (r * r));
        }
  }
}

bool Tracer::inside(const Vec3& p) const {
  const double eps = 1e-9;
  for (int a = 0; a < 2; ++a)
    if (!periodic() && (p[a] < lo_[a] - eps || p[a] > hi_[a] + eps)) return false;
  return p.z() >= lo_.z() - eps && p.z() <= hi_.z() + eps;
}

Vec3 Tracer::wrap(Vec3 p) const {
  if (!periodic()) return p;
  for (int a = 0; a < 2; ++a)
    p[a] = lo_[a] + std::fmod(std::fmod(p[a] - lo_[a], size_[a]) + size_[a], size_[a]);
  return p;
}

Vec3 Tracer::seabed_normal(const Vec3& q) const {
  if (!scene_->seabed || !scene_->seabed->heightfield) return Vec3::UnitZ();
  double hx, hy;
  scene_->seabed->heightfield->height_and_slope(q.x(), q.y(), hx, hy);
  return Vec3(-hx, -hy, 1.0).normalized();
}

double BandWater::layered_optical_depth(const Vec3& from, const Vec3& to) const {
  // Layers replace the base water over their z range: the base optical
  // depth, corrected by each layer's share of the segment.
  const double len = (to - from).norm();
  double tau = (base.a + base.b) * len;
  const double z0 = std::min(from.z(), to.z()), z1 = std::max(from.z(), to.z());
  for (const auto& l : layers) {
    double share;
    if (z1 - z0 > 1e-12 * len)
      share = std::max(0.0, std::min(z1, l.z_max) - std::max(z0, l.z_min)) / (z1 - z0);
    else
      share = (z0 >= l.z_min && z0 < l.z_max) ? 1.0 : 0.0;
    tau += (l.part.a + l.part.b - base.a - base.b) * share * len;
  }
  return tau;
}

double Tracer::transmittance(const BandWater& w, const Vec3& from, const Vec3& to, Rng& rng) const {
  const Vec3 d = to - from;
  const double len = d.norm();
  if (len <= 0.0) return 1.0;
  if (const auto tau = w.optical_depth(from, to)) return std::exp(-*tau);
  // Ratio tracking (Novak et al. 2014): unbiased with the majorant.
  double tr = 1.0, t = 0.0;
  const Vec3 u = d / len;
  for (;;) {
    t -= std::log(1.0 - rng.uniform()) / w.majorant;
    if (t >= len) return tr;
    double a, b, bw;
    w.coefficients(wrap(from + t * u), a, b, bw);
    tr *= 1.0 - (a + b) / w.majorant;
    if (tr < 1e-12) return 0.0;
  }
}

double Tracer::lamp_in_scattering(const BandWater& w, const Vec3& p, const Vec3& dir, double t_max,
                                  Rng& rng) const {
  // Along the ray, the angle theta_e = atan((t - delta) / dist) seen from the
  // lamp is the scattering angle less pi/2, and dt = r^2 / dist dtheta: so
  // sampling the scattering angle by the phase function (a mixture of the
  // phase functions met here) cancels both the lamp's 1/r^2 and the phase
  // function's forward peak from the estimate.
  double total = 0.0;
  const double k = static_cast<double>(w.angles.size());
  for (const auto& lamp : lamps_)
    each_image(rng, p, [&](const Vec3& off, double weight) {
      const Vec3 pos = lamp.pos + off;
      const double delta = (pos - p).dot(dir);  // the foot of the perpendicular from the lamp
      const double dist = std::max(1e-9, (pos - p - delta * dir).norm());
      const double lo = std::atan2(-delta, dist) + 0.5 * kPi,
                   hi = std::atan2(t_max - delta, dist) + 0.5 * kPi;
      if (!(hi > lo)) return;
      const auto pick = std::min(w.angles.size() - 1, static_cast<std::size_t>(rng.uniform() * k));
      const double theta = w.angles[pick].sample(lo, hi, rng.uniform());
      double pdf = 0.0;
      for (const auto& a : w.angles) pdf += a.density(theta, lo, hi) / k;
      const double t = delta - dist / std::tan(theta);  // tan(theta - pi/2) = -1 / tan(theta)
      if (!(pdf > 0.0 && t > 0.0 && t < t_max)) return;
      const Vec3 x = p + t * dir;
      const Vec3 to = x - pos;
      const double r = to.norm();
      const Vec3 d = to / r;
      const double fall = lamp.desc->falloff(d.dot(lamp.axis));
      if (fall <= 0.0) return;
      const double intensity = weight * lamp.desc->intensity_w_sr[w.band] * fall;
      if (intensity <= 0.0) return;
      if (off.isZero() && !objects_.empty() && objects_.intersect(pos, d, 1e-9, r - 1e-9)) return;
      // sigma_s times the phase function of the water and of the plume's minerals there.
      const Vec3 xw = wrap(x);
      double a, b, b_water;
      w.coefficients(xw, a, b, b_water);
      const double scatter = b_water * w.part_at(xw.z()).phase.eval_angle(theta) +
                             (b - b_water) * w.mineral.eval_angle(theta);
      if (scatter <= 0.0) return;
      // (T sigma_s p I / r^2 T) / (pdf_theta dist / r^2)
      total += transmittance(w, p, x, rng) * scatter * intensity * transmittance(w, pos, x, rng) /
               (pdf * dist);
    });
  return total;
}

double Tracer::segment_end(const Vec3& p, const Vec3& dir, int& exit_axis, std::optional<scene::Hit>& hit) const {
  // Distance to the boundary faces (sides only when open), or to the first object.
  double t_exit = std::numeric_limits<double>::infinity();
  exit_axis = -1;
  for (int a = 0; a < 3; ++a) {
    if (a < 2 && periodic()) continue;
    if (dir[a] > 0) {
      const double t = (hi_[a] - p[a]) / dir[a];
      if (t < t_exit) t_exit = t, exit_axis = a;
    } else if (dir[a] < 0) {
      const double t = (lo_[a] - p[a]) / dir[a];
      if (t < t_exit) t_exit = t, exit_axis = a;
    }
  }
  t_exit = std::max(t_exit, 0.0);
  hit.reset();
  if (!objects_.empty()) hit = objects_.intersect(p, dir, 1e-9, t_exit);
  return hit ? hit->t : t_exit;
}

Vec3 Tracer::sample_guided(int band, const Vec3& y, const Vec3& natural, double guide, Rng& rng) const {
  const double u = rng.uniform();
  if (u >= guide) return natural;
  if (!lamps_.empty() && (!sun_ || u < 0.5 * guide)) return sample_toward_lamps(band, y, rng);
  return around(-sun_w_.direction, water_[static_cast<std::size_t>(band)].base.phase.sample_mu(rng.uniform()),
                rng.uniform());
}

double Tracer::mixture_density(int band, const Vec3& y, const Vec3& dir, double natural, double guide) const {
  const double each = guide / double(int(!lamps_.empty()) + int(sun_ != nullptr));
  double q = (1.0 - guide) * natural;
  if (!lamps_.empty()) q += each * toward_lamps_density(band, y, dir);
  if (sun_) q += each * toward_sun_density(band, dir);
  return q;
}

Vec3 Tracer::sample_toward_lamps(int band, const Vec3& y, Rng& rng) const {
  const auto j =
      std::min(lamps_.size() - 1, static_cast<std::size_t>(rng.uniform() * double(lamps_.size())));
  const Vec3 to = lamps_[j].pos - y;
  const Vec3 axis = to.squaredNorm() > 0.0 ? Vec3(to.normalized()) : Vec3::UnitZ();
  const AngleSampler& glow = water_[static_cast<std::size_t>(band)].angles.front();
  return around(axis, std::cos(glow.sample_glow(rng.uniform())), rng.uniform());
}

Vec3 Tracer::sample_first_direction(int band, const Vec3& y, Rng& rng) const {
  const bool lamps = !lamps_.empty(), sun = sun_ != nullptr;
  const double u = rng.uniform();
  if (!(lamps || sun) || u < 0.5) {
    const double z = 1.0 - 2.0 * rng.uniform();
    return around(Vec3::UnitZ(), z, rng.uniform());
  }
  if (lamps && (!sun || u < 0.75)) return sample_toward_lamps(band, y, rng);
  return around(-sun_w_.direction, water_[static_cast<std::size_t>(band)].base.phase.sample_mu(rng.uniform()),
                rng.uniform());
}

double Tracer::first_direction_density(int band, const Vec3& y, const Vec3& dir) const {
  const bool lamps = !lamps_.empty(), sun = sun_ != nullptr;
  const double uniform = 1.0 / (4.0 * kPi);
  if (!(lamps || sun)) return uniform;
  const double guide = 0.5 / double(int(lamps) + int(sun));
  double q = 0.5 * uniform;
  if (lamps) q += guide * toward_lamps_density(band, y, dir);
  if (sun) q += guide * toward_sun_density(band, dir);
  return q;
}

double Tracer::toward_lamps_density(int band, const Vec3& y, const Vec3& dir) const {
  const AngleSampler& glow = water_[static_cast<std::size_t>(band)].angles.front();
  double q = 0.0;
  for (const auto& lamp : lamps_) {
    const Vec3 to = lamp.pos - y;
    const double n = to.norm();
    if (!(n > 0.0)) continue;
    const double alpha = std::atan2(to.cross(dir).norm(), to.dot(dir));
    q += glow.glow_density(alpha) / (2.0 * kPi * std::max(1e-12, std::sin(alpha)));
  }
  return q / double(lamps_.size());
}

double Tracer::toward_sun_density(int band, const Vec3& dir) const {
  const Vec3 from = -sun_w_.direction;
  return water_[static_cast<std::size_t>(band)].base.phase.eval_angle(angle_between(from, dir));
}

Tracer::End Tracer::end_of(int band, const Vec3& p, const Vec3& dir, double t_end,
                           const std::optional<scene::Hit>& hit, int exit_axis) const {
  End e;
  e.q = wrap(p + t_end * dir);
  if (hit) {
    e.kind = End::surface;
    e.normal = hit->normal;
    e.albedo = objects_.albedo(hit->object)[band];
  } else if (exit_axis == 2 && dir.z() < 0) {
    if (!bounds_.seabed) return e;
    // The seabed: flat for transport, its ripples shade it (as in the
    // renderer); next events leave from the ripple's crest height.
    e.kind = End::seabed;
    e.normal = seabed_normal(e.q);
    if (scene_->seabed && scene_->seabed->heightfield)
      e.q.z() += std::max(0.0, scene_->seabed->heightfield->height_at(e.q.x(), e.q.y()));
    e.albedo = scene_->seabed ? scene_->seabed->albedo[band] : 0.0;
  } else if (exit_axis == 2) {
    e.kind = End::top;
  }
  if (e.kind == End::surface || e.kind == End::seabed) e.q = wrap(e.q + 1e-7 * e.normal);
  return e;
}

Tracer::Collision Tracer::next_collision(const BandWater& w, const Vec3& p, const Vec3& dir, double t_max,
                                         Rng& rng) const {
  // Delta tracking against the majorant.
  Collision c;
  for (;;) {
    c.t -= std::log(1.0 - rng.uniform()) / w.majorant;
    if (c.t >= t_max) return c;
    c.y = wrap(p + c.t * dir);
    w.coefficients(c.y, c.a, c.b, c.b_water);
    if (rng.uniform() * w.majorant < c.a + c.b) {
      c.found = true;
      return c;
    }
  }
}

double Tracer::emitted_flux(int band) const {
  double flux = 0.0;
  for (const auto& lamp : lamps_) flux += lamp.desc->intensity_w_sr[band] * lamp.solid_angle;
  return flux;
}

void Tracer::trace_photon(int band, Rng& rng, int max_depth, const Flight& flight) const {
  const double total = emitted_flux(band);
  if (!(total > 0.0)) return;
  // The lamp, in proportion to its flux I * (integral of its falloff).
  double u = rng.uniform() * total;
  const Lamp* lamp = &lamps_.back();
  for (const auto& l : lamps_) {
    const double f = l.desc->intensity_w_sr[band] * l.solid_angle;
    if (u < f) {
      lamp = &l;
      break;
    }
    u -= f;
  }
  // A direction uniform in its cone (the sphere for a point lamp), weighted by
  // the falloff there over the falloff's mean in the cone.
  const double cos_outer = lamp->desc->spot ? std::cos(lamp->desc->outer_deg * kPi / 180.0) : -1.0;
  const double cone = 2.0 * kPi * (1.0 - cos_outer);
  Vec3 dir = around(lamp->axis, 1.0 - rng.uniform() * (1.0 - cos_outer), rng.uniform());
  double w = lamp->desc->falloff(dir.dot(lamp->axis)) * cone / lamp->solid_angle;
  Vec3 p = lamp->pos;
  const BandWater& water = water_[static_cast<std::size_t>(band)];
  for (int depth = 0; depth < max_depth && w > 0.0; ++depth) {
    int exit_axis = -1;
    std::optional<scene::Hit> hit;
    const double t_surface = segment_end(p, dir, exit_axis, hit);
    if (!std::isfinite(t_surface)) return;  // level in a periodic slab: never ends
    const Collision c = next_collision(water, p, dir, t_surface, rng);
    flight(p, dir, c.found ? c.t : t_surface, w);
    if (c.found) {
      w *= c.b / (c.a + c.b);
      const bool mineral = rng.uniform() * c.b >= c.b_water;
      const optics::PhaseFunction& phase = mineral ? water.mineral : water.part_at(c.y.z()).phase;
      dir = around(dir, phase.sample_mu(rng.uniform()), rng.uniform());
      p = c.y;
    } else {
      const End end = end_of(band, p, dir, t_surface, hit, exit_axis);
      if (end.kind == End::none) return;
      if (end.kind == End::top) {
        if (!bounds_.water_surface ||
            rng.uniform() >= optics::fresnel_reflectance(dir.z(), bounds_.water_index, 1.0))
          return;
        dir.z() = -dir.z();
        p = end.q;
        p.z() = std::min(p.z(), hi_.z() - 1e-9);
        continue;
      }
      // Lambertian about the shading normal (the seabed's ripples), as the
      // backward paths shade it: what a flat seabed receives, times its
      // cosine to the rippled surface over the cosine to the flat one.
      w *= end.albedo;
      if (end.kind == End::seabed) w *= std::max(0.0, -dir.dot(end.normal)) / std::max(1e-12, -dir.z());
      dir = around(end.normal, std::sqrt(rng.uniform()), rng.uniform());
      if (end.kind == End::seabed && dir.z() <= 0.0) return;  // into the sand
      p = end.q;
      if (end.kind == End::seabed) p.z() = std::max(p.z(), lo_.z() + 1e-7);
    }
    if (depth > 4) {
      const double q = std::min(1.0, w / 0.3);
      if (rng.uniform() >= q) return;
      w /= q;
    }
  }
}

double Tracer::trace(int band, Vec3 p, Vec3 dir, Rng& rng, int max_depth) const {
  const BandWater& w = water_[static_cast<std::size_t>(band)];
  double beta = 1.0, total = 0.0, albedos = 1.0;
  for (int depth = 0; depth < max_depth; ++depth) {
    int exit_axis = -1;
    std::optional<scene::Hit> hit;
    const double t_surface = segment_end(p, dir, exit_axis, hit);
    if (!lamps_.empty()) total += beta * lamp_in_scattering(w, p, dir, t_surface, rng);
    // What the segment ends on shows its direct light (a lit surface, the
    // sky) with the segment's transmittance: its expected value, rather than
    // only when the free path happens to reach it.
    const End end = end_of(band, p, dir, t_surface, hit, exit_axis);
    double shown = 0.0;
    if (end.kind == End::surface || end.kind == End::seabed) {
      if (end.albedo > 0.0)
        each_beam(band, end.q, rng, [&](const Vec3& d, double e) {
          shown += end.albedo / kPi * e * std::max(0.0, -d.dot(end.normal));
        });
    } else if (end.kind == End::top) {
      shown = scene::sky_radiance_in_water(*scene_, bounds_, band, -dir);
    }
    if (shown > 0.0 && std::isfinite(t_surface))
      total += beta * shown * transmittance(w, p, p + t_surface * dir, rng);
    // Russian roulette once the path is long, after this segment's next
    // events, and never on a weight the guiding made small. A bounce guided
    // toward a lamp carries a small weight exactly when its segment passes
    // close to the lamp, where the lamp's in-scattering along it grows as
    // 1 / distance, and in forward-peaked water the segments after it keep
    // nearly its direction. Rouletting on that weight raised it to 0.3 in the
    // rare survivor, for those later segments too, and made fireflies
    // (turbid_plume's frame, docs/tradeoff.md). So the survival probability
    // follows the albedos met, or the weight where the guiding raised it.
    if (depth > 4) {
      const double q = std::min(1.0, std::max(beta, albedos) / 0.3);
      if (q <= 0.0 || rng.uniform() >= q) return total;
      beta /= q;
      albedos /= q;
    }
    const Collision c = next_collision(w, p, dir, t_surface, rng);
    const double a = c.a, b = c.b, b_water = c.b_water;
    const Vec3& y = c.y;
    if (c.found) {
      beta *= b / (a + b);
      albedos *= b / (a + b);
      const bool mineral = rng.uniform() * b >= b_water;
      const optics::PhaseFunction& phase = mineral ? w.mineral : w.part_at(y.z()).phase;
      // The lamps' light scattered here is counted along the segment above.
      sun_beam(band, y, rng,
               [&](const Vec3& d, double e) { total += beta * e * phase.eval_angle(angle_between(d, -dir)); });
      const double guide = guide_share(depth);
      const Vec3 next = sample_guided(band, y, around(dir, phase.sample_mu(rng.uniform()), rng.uniform()), guide, rng);
      if (guide > 0.0) {
        const double p_next = phase.eval_angle(angle_between(next, dir));
        beta *= p_next / mixture_density(band, y, next, p_next, guide);
      }
      dir = next;
      p = y;
    } else if (end.kind == End::top) {
      // A water surface reflects the path back down (the sky is counted above).
      if (!bounds_.water_surface) return total;
      if (rng.uniform() >= optics::fresnel_reflectance(dir.z(), bounds_.water_index, 1.0))
        return total;
      dir.z() = -dir.z();
      p = end.q;
      p.z() = std::min(p.z(), hi_.z() - 1e-9);
      continue;
    } else if (end.kind == End::none) {
      return total;  // out through an open side or an open bottom
    } else {
      // A Lambertian surface (its direct light is counted above): a bounce,
      // cosine-weighted or toward the lamps.
      beta *= end.albedo;
      albedos *= end.albedo;
      const double guide = guide_share(depth);
      dir = sample_guided(band, end.q, around(end.normal, std::sqrt(rng.uniform()), rng.uniform()), guide, rng);
      const double cosine = dir.dot(end.normal);
      if (cosine <= 0.0 || (end.kind == End::seabed && dir.z() <= 0.0))
        return total;  // into the surface
      if (guide > 0.0) beta *= cosine / kPi / mixture_density(band, end.q, dir, cosine / kPi, guide);
      p = end.q;
      if (end.kind == End::seabed) p.z() = std::max(p.z(), lo_.z() + 1e-7);
    }
    if (beta <= 0.0) return total;
  }
  return total;
}

}  // namespace murk::reference
