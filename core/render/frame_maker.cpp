#include "murk/core/render/frame_maker.h"



#include <chrono>
#include <cmath>
#include <mutex>
#include <numbers>
#include <span>
#include <stdexcept>
#include <vector>

#include "murk/core/scene/geometry.h"
#include "murk/core/scene/quality.h"
#include "murk/core/scene/random.h"

namespace murk::render {

Intrinsics intrinsics_of(const scene::CameraDesc& c) {
  Intrinsics k = c.fov_deg ? Intrinsics::from_fov(c.width, c.height, *c.fov_deg) : Intrinsics{};
  if (!c.fov_deg) {
    k.width = c.width;
    k.height = c.height;
    k.fx = *c.fx;
    k.fy = *c.fy;
    k.cx = *c.cx;
    k.cy = *c.cy;
  }
  k.distortion = {c.k1, c.k2, c.p1, c.p2, c.k3};
  return k;
}

Trajectory trajectory_of(const scene::SceneDesc& s, const scene::TrajectoryDesc& t) {
  switch (t.kind) {
    case scene::TrajectoryKind::waypoints: {
      std::vector<Pose> w;
      for (const auto& p : t.waypoints) w.push_back({p.t, p.position, attitude_from_ypr(p.yaw_deg, p.pitch_deg, p.roll_deg)});
      return Trajectory(std::move(w));
    }
    case scene::TrajectoryKind::follow_cable:
      return follow_cable(s, {t.altitude, t.lateral_offset, t.speed, t.heading_noise_deg, 1.0, t.seed, t.cable});
    case scene::TrajectoryKind::crossing_pass:
      return crossing_pass(s, {t.cable, t.at_m, t.angle_deg, t.length, t.altitude, t.speed});
    case scene::TrajectoryKind::lawnmower: {
      Lawnmower o;
      o.min = t.from.cwiseMin(t.to);
      o.max = t.from.cwiseMax(t.to);
      o.altitude = t.altitude;
      o.spacing = t.spacing;
      o.speed = t.speed;
      return lawnmower(s, o);
    }
    case scene::TrajectoryKind::straight_pass:
      return straight_pass(s, t.from, t.to, t.altitude, t.speed);
  }
  throw std::invalid_argument("unknown trajectory kind");
}

Camera camera_of(const scene::CameraDesc& c, double water_index) {
  return Camera(intrinsics_of(c), c.flat_port, water_index, c.vignetting);
}

CameraMount mount_of(const scene::CameraDesc& c) { return {c.offset, c.tilt_deg}; }

std::vector<Pose> frame_poses(const scene::SceneDesc& s, const scene::TrajectoryDesc& t) {
  const Trajectory traj = trajectory_of(s, t);
  std::vector<Pose> poses = traj.sample(t.frame_rate);
  if (t.duration_s) {
    const double end = traj.start() + *t.duration_s;
    while (!poses.empty() && poses.back().t > end + 1e-9) poses.pop_back();
  }
  return poses;
}

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Standard normal numbers from uniforms u in (0, 1), in place, by Acklam's
// rational approximation of the normal quantile (relative error below 1.2e-9
// in double, float here; coefficients from P. J. Acklam, "An algorithm for
// computing the inverse normal cumulative distribution function", 2003).
// The central branch, taken by 95 % of draws, has no transcendental call and
// runs as one vectorised loop over the row; the tails are redone after.
// Box-Muller's log, sqrt, cos and sin per pair took most of a frame's noise
// time.
void normals_from_uniforms(std::span<float> u) {
  constexpr float a[6] = {-3.969683028665376e+01f, 2.209460984245205e+02f, -2.759285104469687e+02f,
                          1.383577518672690e+02f,  -3.066479806614716e+01f, 2.506628277459239e+00f};
  constexpr float b[5] = {-5.447609879822406e+01f, 1.615858368580409e+02f, -1.556989798598866e+02f,
                          6.680131188771972e+01f,  -1.328068155288572e+01f};
  constexpr double c[6] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                           -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  constexpr double d[4] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                           3.754408661907416e+00};
  constexpr float kLow = 0.02425f;
  thread_local std::vector<float> p;
  p.assign(u.begin(), u.end());
  for (std::size_t i = 0; i < u.size(); ++i) {
    const float q = p[i] - 0.5f, r = q * q;
    u[i] = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
           (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0f);
  }
  for (std::size_t i = 0; i < u.size(); ++i) {
    if (p[i] > kLow && p[i] < 1.0f - kLow) continue;
    const double pi = p[i] < 0.5f ? double(p[i]) : 1.0 - double(p[i]);
    const double q = std::sqrt(-2.0 * std::log(pi));
    const double x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
                     ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
    u[i] = static_cast<float>(p[i] < 0.5f ? x : -x);
  }
}

// Poisson for small means by inversion: one uniform draw, then the CDF walked
// up from 0 (Knuth's product method drew one uniform per count, which made
// the noise of dim frames, where most pixels hold few electrons, slow).
float poisson(scene::SplitMix64& rng, float mean) {
  const double u = rng.uniform();
  double p = std::exp(-double(mean)), cdf = p;
  int k = 0;
  while (u > cdf && k < 200) {
    ++k;
    p *= double(mean) / k;
    cdf += p;
  }
  return static_cast<float>(k);
}

}  // namespace

RenderQuality render_quality(scene::Quality quality) {
  const scene::QualityPreset& p = scene::quality_preset(quality);
  return {p.lattice_across, p.surface_step, p.peak_blur};
}

double pixels_per_radian(const PixelRays& rays) {
  const int w = rays.width, h = rays.height;
  const Eigen::Vector3f a = rays.direction[std::size_t(h / 2) * w + w / 2];
  const Eigen::Vector3f b = rays.direction[std::size_t(h / 2) * w + std::min(w / 2 + 1, w - 1)];
  const double angle = std::acos(std::clamp(double(a.dot(b)), -1.0, 1.0));
  return angle > 0.0 ? 1.0 / angle : 0.0;
}

scene::VehicleDesc vehicle_at(const Pose& pose) {
  scene::VehicleDesc vehicle;
  vehicle.position = pose.position;
  const Eigen::Vector3d ypr = pose.world_from_vehicle.toRotationMatrix().eulerAngles(2, 1, 0) * (180.0 / std::numbers::pi);
  vehicle.yaw_deg = ypr[0];
  vehicle.pitch_deg = ypr[1];
  vehicle.roll_deg = ypr[2];
  return vehicle;
}

void add_sensor_noise(DevelopedFrame& f, double full_well, double read_noise, std::uint64_t seed, int threads) {
  if (full_well <= 0.0) return;
  const auto well = static_cast<float>(full_well), read = static_cast<float>(read_noise);
  const std::size_t row = std::size_t(f.width) * f.channels;
  // One random stream per row, so the noise does not depend on the threads.
  parallel_rows(f.height, threads, [&](int y, int) {
    scene::SplitMix64 rng(seed ^ (0x9e3779b97f4a7c15ULL * (std::uint64_t(y) + 1)));
    float* v = f.linear.data() + std::size_t(y) * row;
    // One normal number per value: uniforms (k + 1/2) 2^-23, k of 23 bits,
    // two per 64-bit draw (all exact in float, so never 0 or 1; the tails
    // reach 5.2 sigma), turned into normals in one pass.
    thread_local std::vector<float> z;
    z.resize(row);
    for (std::size_t i = 0; i < row; i += 2) {
      const std::uint64_t bits = rng.next();
      z[i] = (static_cast<float>(bits >> 41) + 0.5f) * 0x1.0p-23f;
      if (i + 1 < row) z[i + 1] = (static_cast<float>((bits >> 9) & 0x7fffff) + 0.5f) * 0x1.0p-23f;
    }
    normals_from_uniforms(z);
    for (std::size_t j = 0; j < row; ++j) {
      const float mean = std::clamp(v[j], 0.0f, 1.0f) * well;
      // Shot noise: Poisson; above 30 electrons its normal limit, which adds
      // to the read noise's in quadrature.
      const float e = mean > 30.0f ? mean + std::sqrt(mean + read * read) * z[j] : poisson(rng, mean) + read * z[j];
      v[j] = std::clamp(e, 0.0f, well) / well;
    }
  });
}

FrameMaker::FrameMaker(const solver::SolvedVolume& volume, const scene::RenderDesc& desc, int threads)
    : volume_(volume),
      desc_(desc),
      field_(volume),
      camera_(camera_of(desc.camera, volume.scene.domain.water_index)),
      rays_(camera_),
      mount_(mount_of(desc.camera)),
      trajectory_(trajectory_of(volume.scene, desc.trajectory)),
      threads_(threads) {
  const auto& c = desc.camera;
  const auto& wl = volume.scene.wavelengths;
  sensor_ = c.sensor == "mono_machine_vision" ? spectral::mono_machine_vision_sensor(wl) : spectral::cie_srgb_sensor(wl);
  exposure_.exposure_s = c.exposure_s;
  exposure_.gain = c.gain;
  if (c.white_balance)
    for (const auto& l : volume.scene.lights)
      if (const auto* lamp = std::get_if<scene::LampDesc>(&l.light)) {
        exposure_.white_balance = spectral::white_balance_gains(sensor_, lamp->spectrum.band_integrals(wl));
        break;
      }
  poses_ = frame_poses(volume.scene, desc.trajectory);
  followed_ = scene::find_cable(volume.scene, desc.trajectory.cable);
  if (followed_ < 0 && !desc.trajectory.cable.empty())
    throw std::invalid_argument("trajectory: the scene has no cable \"" + desc.trajectory.cable + "\"");
  if (c.peak_blur && render_quality(volume.scene.solver.quality).peak_blur)
    if (const double scale = pixels_per_radian(rays_); scale > 0.0) blur_.emplace(volume, scale);
}

BandFrame FrameMaker::bands_at(const Pose& pose, RenderTimes* times) const {
  // Vehicle lamps move with the camera, and so does their light in the water.
  const lightfield::LightField field = field_.moved(vehicle_at(pose));
  return render_bands(field, pose, rays_, mount_, render_options(), times);
}

RenderOptions FrameMaker::render_options() const {
  RenderOptions options;
  options.threads = threads_;
  // The water's in-scattered light varies slowly across a frame: the quality
  // sets how finely it is sampled (docs/tradeoff.md measures what it costs).
  const RenderQuality q = render_quality(volume_.scene.solver.quality);
  options.lattice_across = q.lattice_across;
  options.surface_step = q.surface_step;
  options.peak_blur = blur_ ? &*blur_ : nullptr;
  return options;
}

Frame FrameMaker::render(int index) const {
  Frame f;
  const Pose& pose = poses_.at(static_cast<std::size_t>(index));
  const int samples = desc_.camera.motion_blur_samples;
  if (samples < 2) {
    f.bands = bands_at(pose, &f.times.render);
  } else {
    // Motion blur: the mean of frames at poses spread evenly over the
    // exposure, centred on the frame's time; depth and objects from the
    // sample nearest that time (the frame's own pose when samples is odd).
    for (int s = 0; s < samples; ++s) {
      const double dt = ((s + 0.5) / samples - 0.5) * desc_.camera.exposure_s;
      BandFrame b = bands_at(trajectory_.at(pose.t + dt), &f.times.render);
      if (s == 0) {
        f.bands = std::move(b);
        continue;
      }
      for (std::size_t i = 0; i < b.radiance.size(); ++i) f.bands.radiance[i] += b.radiance[i];
      if (s == samples / 2) {
        f.bands.depth = std::move(b.depth);
        f.bands.object = std::move(b.object);
      }
    }
    const float mean = 1.0f / static_cast<float>(samples);
    for (float& v : f.bands.radiance) v *= mean;
  }
  auto t0 = Clock::now();
  f.image = develop(f.bands, rays_, sensor_, exposure_, threads_);
  if (desc_.camera.auto_exposure) {
    const auto g = static_cast<float>(auto_exposure_gain(f.image));
    for (float& v : f.image.linear) v *= g;
  }
  f.times.develop = since(t0);
  t0 = Clock::now();
  // The noise-free frame, for the cables' contrast to noise.
  const DevelopedFrame clean = f.image;
  add_sensor_noise(f.image, desc_.camera.full_well_e, desc_.camera.read_noise_e,
                   std::uint64_t(desc_.camera.seed) * 1000003ULL + std::uint64_t(index), threads_);
  f.times.noise = since(t0);
  t0 = Clock::now();

  GroundTruth& t = f.truth;
  t.index = index;
  t.pose = pose;
  const Eigen::Matrix3d world_from_vehicle = pose.world_from_vehicle.toRotationMatrix();
  const Eigen::Matrix3d world_from_camera = world_from_vehicle * vehicle_from_camera(mount_);
  t.camera_position = pose.position + world_from_vehicle * mount_.offset;
  t.world_from_camera = Eigen::Quaterniond(world_from_camera);
  t.intrinsics = camera_.intrinsics();
  t.depth = f.bands.depth;
  TruthInputs in;
  in.camera = &camera_;
  in.camera_position = t.camera_position;
  in.world_from_camera = world_from_camera;
  in.bands = &f.bands;
  in.clean = &clean;
  in.full_well_e = desc_.camera.full_well_e;
  in.read_noise_e = desc_.camera.read_noise_e;
  in.bits = desc_.camera.bits;
  make_cable_truth(volume_.scene, followed_, in, t);
  f.times.truth = since(t0);
  return f;
}

}  // namespace murk::render
