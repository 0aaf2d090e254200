#include "murk/core/render/renderer.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>
#include <thread>

namespace murk::render {

Eigen::Matrix3d vehicle_from_camera(const CameraMount& mount) {
  // Camera z (forward) -> vehicle x, camera x (right) -> vehicle -y, camera y (down) -> vehicle -z.
  Eigen::Matrix3d base;
  base.col(0) = -Eigen::Vector3d::UnitY();
  base.col(1) = -Eigen::Vector3d::UnitZ();
  base.col(2) = Eigen::Vector3d::UnitX();
  const Eigen::Matrix3d tilt =
      Eigen::AngleAxisd(mount.tilt_deg * std::numbers::pi / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return tilt * base;
}

BandFrame render_bands(const solver::LightField& field, const Pose& pose, const Camera& camera,
                       const CameraMount& mount, int threads) {
  const Intrinsics& k = camera.intrinsics();
  BandFrame f;
  f.width = k.width;
  f.height = k.height;
  f.bands = field.bands();
  f.radiance.assign(std::size_t(f.width) * f.height * f.bands, 0.0f);
  f.depth.assign(std::size_t(f.width) * f.height, std::numeric_limits<float>::infinity());
  f.object.assign(std::size_t(f.width) * f.height, -1);
  const Eigen::Matrix3d world_from_vehicle = pose.world_from_vehicle.toRotationMatrix();
  const Eigen::Matrix3d world_from_camera = world_from_vehicle * vehicle_from_camera(mount);
  const Eigen::Vector3d origin = pose.position + world_from_vehicle * mount.offset;
  std::atomic<int> next_row{0};
  auto worker = [&] {
    for (int y; (y = next_row.fetch_add(1)) < f.height;)
      for (int x = 0; x < f.width; ++x) {
        const Eigen::Vector3d dir = world_from_camera * camera.ray(x + 0.5, y + 0.5);
        solver::SurfaceHit hit;
        const auto l = field.radiance(origin, dir, &hit);
        const std::size_t px = std::size_t(y) * f.width + x;
        for (int b = 0; b < f.bands; ++b) f.radiance[px * f.bands + b] = static_cast<float>(l[b]);
        f.depth[px] = static_cast<float>(hit.distance);
        f.object[px] = hit.object;
      }
  };
  const int n = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  return f;
}

DevelopedFrame develop(const BandFrame& frame, const Camera& camera, const spectral::SensorResponse& sensor,
                       const spectral::Exposure& exposure) {
  DevelopedFrame d;
  d.width = frame.width;
  d.height = frame.height;
  d.channels = sensor.channels;
  d.linear.assign(std::size_t(d.width) * d.height * d.channels, 0.0f);
  spectral::BandVector l(frame.bands, 0.0);
  for (int y = 0; y < d.height; ++y)
    for (int x = 0; x < d.width; ++x) {
      const std::size_t px = std::size_t(y) * d.width + x;
      for (int b = 0; b < frame.bands; ++b) l[b] = frame.radiance[px * frame.bands + b];
      const double v = camera.vignetting(x + 0.5, y + 0.5);
      const auto c = exposure.apply(sensor.apply(l));
      for (int ch = 0; ch < d.channels; ++ch) d.linear[px * d.channels + ch] = static_cast<float>(v * c[ch]);
    }
  return d;
}

double auto_exposure_gain(const DevelopedFrame& f, double percentile, double target) {
  if (f.linear.empty()) return 1.0;
  std::vector<float> v = f.linear;
  const auto k = static_cast<std::ptrdiff_t>(std::clamp(percentile, 0.0, 1.0) * double(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  const double p = v[static_cast<std::size_t>(k)];
  return p > 0.0 ? target / p : 1.0;
}

std::vector<std::uint8_t> encode_srgb8(const DevelopedFrame& f) {
  std::vector<std::uint8_t> out(f.linear.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = static_cast<std::uint8_t>(spectral::quantize(spectral::srgb_encode(f.linear[i]), 8));
  return out;
}

std::vector<std::uint16_t> encode_srgb16(const DevelopedFrame& f) {
  std::vector<std::uint16_t> out(f.linear.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = static_cast<std::uint16_t>(spectral::quantize(spectral::srgb_encode(f.linear[i]), 16));
  return out;
}

}  // namespace murk::render
