#pragma once
// The engine the reference estimates share: one backward path at a time
// through the scene, per band (and, for light_tracer.h, one photon forward
// from the lamps: trace_photon). Free paths by delta tracking against a per-band
// majorant; next-event estimation to every lamp (and its periodic images) and
// the sun at each collision and surface hit; Lambertian seabed (shaded by its
// ripples, as the renderer shades it) and objects; a Fresnel water surface;
// open and periodic sides; Russian roulette.

#include <Eigen/Core>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <thread>
#include <vector>

#include "murk/core/optics/phase_function.h"
#include "murk/core/scene/boundaries.h"
#include "murk/core/scene/geometry.h"
#include "murk/core/scene/random.h"
#include "murk/core/scene/scene_desc.h"

namespace murk::reference {

using Rng = scene::SplitMix64;
using Vec3 = Eigen::Vector3d;

// An independent stream for (seed, a, b, c): each value passes through
// SplitMix64's finaliser, so neighbouring indices give unrelated streams.
std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t a, std::uint64_t b = 0,
                          std::uint64_t c = 0);

// Runs f(i) for i in [0, n) on `threads` threads (0: all cores), each i on
// one thread; results must depend on i alone, not on which thread ran it.
template <class F>
void parallel_for(int n, int threads, F&& f) {
  std::atomic<int> next{0};
  auto worker = [&] {
    for (int i; (i = next.fetch_add(1)) < n;) f(i);
  };
  const int count =
      threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min(count, n); ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
}

// A phase function as a density in the scattering angle itself, p(theta)
// dtheta (not per steradian), piecewise constant on a grid that is
// log-spaced through the forward peak: for sampling the angle at which a
// lamp's light scatters into a ray in proportion to the phase function.
class AngleSampler {
 public:
  explicit AngleSampler(const optics::PhaseFunction& phase);
  // Mass of [0, theta] (unnormalised).
  double cumulative(double theta) const;
  // An angle in [lo, hi] with density proportional to the table; its density there.
  double sample(double lo, double hi, double u) const;
  double density(double theta, double lo, double hi) const;
  // The glow of a lamp's light scattered once, seen from afar: the radiance
  // arriving from a direction at angle alpha from the lamp goes as
  // P(alpha) / sin(alpha), P(alpha) = integral_alpha^pi p(theta) dtheta. An
  // angle alpha in [0, pi] drawn in proportion to P(alpha), and its density per
  // radian: a sampling density per steradian proportional to the glow, which a
  // uniform alpha is not when p is forward peaked (the weights grow without
  // bound toward the lamp, and the variance with them).
  double sample_glow(double u) const;
  double glow_density(double alpha) const;

 private:
  std::size_t bin(double theta) const;
  std::vector<double> theta_, cdf_, glow_cdf_;
};

// The water of one band everywhere: z-layers over a base, plus plume minerals.
struct BandWater {
  struct Part {
    double a = 0, b = 0;
    optics::PhaseFunction phase;
  };
  struct Layer {
    double z_min = 0, z_max = 0;
    Part part;
  };
  Part base;
  std::vector<Layer> layers;
  const scene::PlumeDesc* plume = nullptr;
  double a_mineral = 0, b_mineral = 0;  // per g/m^3
  optics::PhaseFunction mineral = optics::PhaseFunction::petzold();
  double majorant = 0;
  int band = 0;
  // The angular densities of the phase functions met here: base, layers, minerals.
  std::vector<AngleSampler> angles;

  // The optical depth from a to b of the water without the plume (exact).
  double layered_optical_depth(const Vec3& a, const Vec3& b) const;
  // With the plume, where its column has a closed form (PlumeDesc::column).
  std::optional<double> optical_depth(const Vec3& a, const Vec3& b) const {
    const double tau = layered_optical_depth(a, b);
    if (!plume) return tau;
    const auto col = plume->column(a, b);
    if (!col) return std::nullopt;
    return tau + (a_mineral + b_mineral) * *col;
  }
  const Part& part_at(double z) const {
    for (const auto& l : layers)
      if (z >= l.z_min && z < l.z_max) return l.part;
    return base;
  }
  // a, b in total and b of the water without the plume, at p.
  void coefficients(const Vec3& p, double& a, double& b, double& b_water) const {
    const Part& w = part_at(p.z());
    const double c = plume ? plume->concentration_at(p) : 0.0;
    a = w.a + c * a_mineral;
    b_water = w.b;
    b = w.b + c * b_mineral;
  }
};

class Tracer {
 public:
  // Vehicle lamps sit where world_from_vehicle and vehicle_position put them
  // (a camera frame moves them with its pose). Keeps a pointer to the scene.
  Tracer(const scene::SceneDesc& scene, const Eigen::Matrix3d& world_from_vehicle,
         const Vec3& vehicle_position);
  explicit Tracer(const scene::SceneDesc& scene);  // the scene's own vehicle pose

  int bands() const { return static_cast<int>(water_.size()); }
  // Transmittance is estimated (ratio tracking through a plume whose column
  // has no closed form), not exact.
  bool random_transmittance() const {
    return !water_.empty() && water_.front().plume != nullptr &&
           !water_.front().plume->column(lo_, hi_).has_value();
  }
  bool inside(const Vec3& p) const;
  // One sample of the diffuse radiance arriving at p from direction `from`
  // (unit, pointing away from p); direct beams are deltas and not included.
  double trace(int band, Vec3 p, Vec3 from, Rng& rng, int max_depth) const;
  // Direct light reaching y from every lamp (and periodic copy) and the sun:
  // calls f(direction of travel, irradiance on a plane facing it). Exact for
  // layered water, unbiased (ratio tracking) through a plume.
  template <class F>
  void each_beam(int band, const Vec3& y, Rng& rng, F&& f) const;
  // The same with every periodic copy summed instead of one drawn at random:
  // for a probe's direct part, which is computed once, not per path.
  template <class F>
  void each_beam_all_copies(int band, const Vec3& y, Rng& rng, F&& f) const;
  // A probe's first direction at y: half uniform over the sphere, half toward
  // the lights (a lamp's glow, the sun's halo; see sample_toward_lamps), so
  // that the peaks of the diffuse radiance there are sampled where they are;
  // and its density per steradian.
  Vec3 sample_first_direction(int band, const Vec3& y, Rng& rng) const;
  double first_direction_density(int band, const Vec3& y, const Vec3& dir) const;

  // Forward: one photon from the lamps, traced as the light travels (delta
  // tracking, the phase functions, Lambertian surfaces, the Fresnel top, open
  // and periodic sides, Russian roulette). A lamp is drawn in proportion to
  // its flux, a direction uniformly within its cone, weighted by its falloff.
  // Calls flight(from, dir, length, weight) for every straight flight, weight
  // the photon's throughput: a photon carries emitted_flux(band) / N of N.
  // The sun is not emitted (photons_cover_lights says whether any is).
  using Flight = std::function<void(const Vec3& from, const Vec3& dir, double length, double weight)>;
  void trace_photon(int band, Rng& rng, int max_depth, const Flight& flight) const;
  double emitted_flux(int band) const;  // W, every lamp
  bool photons_cover_lights() const { return sun_ == nullptr; }
  // p moved into the domain through its periodic sides (unchanged when open).
  Vec3 wrap(Vec3 p) const;

 private:
  struct Lamp {
    Vec3 pos, axis;
    const scene::LampDesc* desc;
    double solid_angle;  // of its falloff, sr (scene::lamp_solid_angle)
  };
  template <class F>
  void each_lamp_beam(int band, const Vec3& y, Rng& rng, bool all_copies, F&& f) const;
  template <class F>
  void sun_beam(int band, const Vec3& y, Rng& rng, F&& f) const;
  // Single scattering of every lamp into the ray p + t dir, t in [0, t_max],
  // toward p: one equiangular sample per lamp (Kulla & Fajardo 2012), whose
  // density follows the lamp's 1/r^2, so the estimate has finite variance
  // even where the path passes next to a lamp (next-event estimation at
  // collisions does not: its variance diverges there).
  double lamp_in_scattering(const BandWater& w, const Vec3& p, const Vec3& dir, double t_max,
                            Rng& rng) const;
  // Light-guided directions, mixed with phase or cosine sampling (`natural`)
  // by one-sample MIS: a share `guide` of the bounces goes toward the lights,
  // split between the lamps and the sun. Toward the lamps: toward one (uniform
  // among them) at an angle alpha drawn by the base water's glow density
  // (AngleSampler::sample_glow), which follows the glow of light scattered
  // next to a lamp; phase or cosine sampling alone meets it with unbounded
  // variance. Toward the sun: around the direction it comes from, by the base
  // water's phase function, following the forward-peaked halo that the sun's
  // next events at collisions see. Guided only for the first bounces
  // (guide_share): each phase-sampled bounce of a mixture weighs up to
  // 1 / (1 - guide), which over the tens of collisions of thick, bright water
  // grows the variance geometrically, while the glow matters most to the
  // light seen after a bounce or two.
  static constexpr int kGuidedBounces = 3;
  static constexpr double kLaterGuide = 0.1;
  double guide_share(int depth) const {
    if (lamps_.empty() && !sun_) return 0.0;
    return depth < kGuidedBounces ? 0.5 : kLaterGuide;
  }
  Vec3 sample_guided(int band, const Vec3& y, const Vec3& natural, double guide, Rng& rng) const;
  double mixture_density(int band, const Vec3& y, const Vec3& dir, double natural, double guide) const;
  Vec3 sample_toward_lamps(int band, const Vec3& y, Rng& rng) const;
  // Where the segment from p along dir ends: the first object (hit) or the
  // box's face (exit_axis; open sides only), at the returned distance.
  double segment_end(const Vec3& p, const Vec3& dir, int& exit_axis, std::optional<scene::Hit>& hit) const;
  double toward_lamps_density(int band, const Vec3& y, const Vec3& dir) const;
  double toward_sun_density(int band, const Vec3& dir) const;
  // Where a path segment ends: a Lambertian surface (object or seabed, with
  // its shading normal and the point next events leave from), the top, or
  // nowhere (out through an open side or bottom).
  struct End {
    enum Kind { none, surface, seabed, top } kind = none;
    Vec3 q = Vec3::Zero(), normal = Vec3::UnitZ();
    double albedo = 0.0;
  };
  End end_of(int band, const Vec3& p, const Vec3& dir, double t_end,
             const std::optional<scene::Hit>& hit, int exit_axis) const;
  bool periodic() const { return bounds_.periodic_x; }
  double transmittance(const BandWater& w, const Vec3& from, const Vec3& to, Rng& rng) const;
  // The next real collision along p + t dir before t_max, if any: where, and
  // the water's coefficients there.
  struct Collision {
    bool found = false;
    double t = 0.0, a = 0.0, b = 0.0, b_water = 0.0;
    Vec3 y = Vec3::Zero();
  };
  Collision next_collision(const BandWater& w, const Vec3& p, const Vec3& dir, double t_max, Rng& rng) const;
  // The seabed's shading normal at (x, y): flat, or the ripples' (as the renderer shades them).
  Vec3 seabed_normal(const Vec3& q) const;

  const scene::SceneDesc* scene_;
  scene::Boundaries bounds_;
  Vec3 lo_, hi_, size_;
  scene::ObjectSet objects_;
  std::vector<BandWater> water_;
  std::vector<Lamp> lamps_;
  std::vector<Vec3> lamp_images_;  // lateral offsets of periodic copies (just 0 when open)
  std::vector<double> image_cdf_;  // cumulative selection weights of the copies after the first
  // Calls g(offset, weight) for the copy of the lamp in the cell that holds
  // `at` (the lamp itself inside the box) and for one other copy drawn at
  // random by its distance from that one (weight 1 / its probability):
  // unbiased, at the cost of two where the copies are hundreds. Centring the
  // draw on `at`'s cell keeps the nearest copies likely for paths that have
  // wandered cells away from the box.
  template <class G>
  void each_image(Rng& rng, const Vec3& at, G&& g) const;
  const scene::SunDesc* sun_ = nullptr;
  scene::SunInWater sun_w_;
};

template <class F>
void Tracer::each_beam(int band, const Vec3& y, Rng& rng, F&& f) const {
  each_lamp_beam(band, y, rng, false, f);
  sun_beam(band, y, rng, f);
}

template <class F>
void Tracer::each_beam_all_copies(int band, const Vec3& y, Rng& rng, F&& f) const {
  each_lamp_beam(band, y, rng, true, f);
  sun_beam(band, y, rng, f);
}

template <class F>
void Tracer::each_lamp_beam(int band, const Vec3& y, Rng& rng, bool all_copies, F&& f) const {
  const BandWater& w = water_[static_cast<std::size_t>(band)];
  for (const auto& lamp : lamps_) {
    auto beam = [&](const Vec3& off, double weight) {
      const Vec3 pos = lamp.pos + off;
      const Vec3 to = y - pos;
      const double r2 = to.squaredNorm();
      if (r2 < 1e-20) return;
      const double r = std::sqrt(r2);
      const Vec3 d = to / r;
      const double fall = lamp.desc->falloff(d.dot(lamp.axis));
      if (fall <= 0.0) return;
      const double i = weight * lamp.desc->intensity_w_sr[band] * fall / r2;
      if (i <= 0.0) return;
      if (off.isZero() && !objects_.empty() && objects_.intersect(pos, d, 1e-9, r - 1e-9)) return;
      f(d, i * transmittance(w, pos, y, rng));
    };
    if (all_copies)
      for (const Vec3& off : lamp_images_) beam(off, 1.0);
    else
      each_image(rng, y, beam);
  }
}

template <class G>
void Tracer::each_image(Rng& rng, const Vec3& at, G&& g) const {
  Vec3 cell = Vec3::Zero();
  if (!image_cdf_.empty())
    for (int a = 0; a < 2; ++a) cell[a] = std::floor((at[a] - lo_[a]) / size_[a]) * size_[a];
  g(cell, 1.0);
  if (image_cdf_.empty()) return;
  // One periodic copy, drawn in proportion to e^{-c r} / r^2 at its offset.
  const double u = rng.uniform() * image_cdf_.back();
  const auto i =
      std::min(image_cdf_.size() - 1,
               static_cast<std::size_t>(std::upper_bound(image_cdf_.begin(), image_cdf_.end(), u) -
                                        image_cdf_.begin()));
  const double p = (image_cdf_[i] - (i ? image_cdf_[i - 1] : 0.0)) / image_cdf_.back();
  g(cell + lamp_images_[i + 1], 1.0 / p);
}

template <class F>
void Tracer::sun_beam(int band, const Vec3& y, Rng& rng, F&& f) const {
  if (!sun_) return;
  const Vec3 up = -sun_w_.direction;
  const double t_top = (hi_.z() - y.z()) / up.z();
  const Vec3 top = y + t_top * up;
  if (!periodic() && !inside(top)) return;  // the beam enters only through the top
  if (!objects_.empty() && objects_.intersect(y, up, 1e-9, t_top)) return;
  const double e =
      sun_->irradiance_w_m2[band] * sun_w_.cos_air * sun_w_.transmitted / -sun_w_.direction.z();
  f(sun_w_.direction, e * transmittance(water_[static_cast<std::size_t>(band)], y, top, rng));
}

}  // namespace murk::reference
