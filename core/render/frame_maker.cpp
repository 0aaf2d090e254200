#include "murk/core/render/frame_maker.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "murk/core/scene/geometry.h"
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
      return follow_cable(s, {t.altitude, t.lateral_offset, t.speed, t.heading_noise_deg, 1.0, t.seed});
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

double gaussian(scene::SplitMix64& rng) {
  const double u1 = std::max(rng.uniform(), 1e-300), u2 = rng.uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

double poisson(scene::SplitMix64& rng, double mean) {
  if (mean > 30.0) return std::max(0.0, std::round(mean + std::sqrt(mean) * gaussian(rng)));
  // Knuth's method for small means.
  const double l = std::exp(-mean);
  double k = 0.0, p = 1.0;
  do {
    k += 1.0;
    p *= rng.uniform();
  } while (p > l);
  return k - 1.0;
}

}  // namespace

void add_sensor_noise(DevelopedFrame& f, double full_well, double read_noise, std::uint64_t seed) {
  if (full_well <= 0.0) return;
  scene::SplitMix64 rng(seed);
  for (float& v : f.linear) {
    const double electrons = poisson(rng, std::clamp(double(v), 0.0, 1.0) * full_well) + read_noise * gaussian(rng);
    v = static_cast<float>(std::clamp(electrons, 0.0, full_well) / full_well);
  }
}

FrameMaker::FrameMaker(const solver::SolvedVolume& volume, const scene::RenderDesc& desc, int threads)
    : volume_(volume), desc_(desc), field_(volume), threads_(threads) {
  const auto& c = desc.camera;
  camera_ = camera_of(c, volume.scene.domain.water_index);
  mount_ = mount_of(c);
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
}

Frame FrameMaker::render(int index) const {
  Frame f;
  const Pose& pose = poses_.at(static_cast<std::size_t>(index));
  // Vehicle lamps move with the camera: direct light per frame.
  scene::VehicleDesc vehicle;
  vehicle.position = pose.position;
  const Eigen::Vector3d ypr = pose.world_from_vehicle.toRotationMatrix().eulerAngles(2, 1, 0) * (180.0 / std::numbers::pi);
  vehicle.yaw_deg = ypr[0];
  vehicle.pitch_deg = ypr[1];
  vehicle.roll_deg = ypr[2];
  field_.set_vehicle(vehicle);
  f.bands = render_bands(field_, pose, camera_, mount_, threads_);
  f.image = develop(f.bands, camera_, sensor_, exposure_);
  if (desc_.camera.auto_exposure) {
    const auto g = static_cast<float>(auto_exposure_gain(f.image));
    for (float& v : f.image.linear) v *= g;
  }
  add_sensor_noise(f.image, desc_.camera.full_well_e, desc_.camera.read_noise_e,
                   std::uint64_t(desc_.camera.seed) * 1000003ULL + std::uint64_t(index));

  GroundTruth& t = f.truth;
  t.index = index;
  t.pose = pose;
  const Eigen::Matrix3d world_from_vehicle = pose.world_from_vehicle.toRotationMatrix();
  const Eigen::Matrix3d world_from_camera = world_from_vehicle * vehicle_from_camera(mount_);
  t.camera_position = pose.position + world_from_vehicle * mount_.offset;
  t.world_from_camera = Eigen::Quaterniond(world_from_camera);
  t.intrinsics = camera_.intrinsics();
  t.depth = f.bands.depth;
  const int w = f.bands.width, h = f.bands.height;
  t.cable_mask.assign(std::size_t(w) * h, 0);
  int cable_object = -1;
  for (std::size_t o = 0; o < volume_.scene.objects.size(); ++o)
    if (std::holds_alternative<scene::CableDesc>(volume_.scene.objects[o].shape)) {
      cable_object = static_cast<int>(o);
      break;
    }
  if (cable_object < 0) return f;
  for (std::size_t px = 0; px < t.cable_mask.size(); ++px) t.cable_mask[px] = f.bands.object[px] == cable_object;
  // The centreline: its points in order, kept where the pixel they land on sees the cable.
  const auto& cable = std::get<scene::CableDesc>(volume_.scene.objects[std::size_t(cable_object)].shape);
  const auto line = scene::cable_centreline(cable, 64);
  const Eigen::Matrix3d camera_from_world = world_from_camera.transpose();
  std::vector<Eigen::Vector2d> run;
  auto close_run = [&] {
    if (run.size() >= 2) t.centreline.push_back(run);
    run.clear();
  };
  for (const auto& p : line) {
    const auto px = camera_.project(camera_from_world * (p - t.camera_position));
    bool seen = false;
    if (px && px->x() >= 0 && px->y() >= 0 && px->x() < w && px->y() < h) {
      // Visible when the ray through that pixel ends on the cable (not buried,
      // not behind a rock), or grazes it one pixel off.
      for (int dy = -1; dy <= 1 && !seen; ++dy)
        for (int dx = -1; dx <= 1 && !seen; ++dx) {
          const int xx = int(px->x()) + dx, yy = int(px->y()) + dy;
          if (xx >= 0 && yy >= 0 && xx < w && yy < h) seen = t.cable_mask[std::size_t(yy) * w + xx];
        }
    }
    if (seen) run.push_back(*px);
    else close_run();
  }
  close_run();
  t.cable_visible = !t.centreline.empty();
  return f;
}

}  // namespace murk::render
