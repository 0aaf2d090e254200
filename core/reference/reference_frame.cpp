#include "murk/core/reference/reference_frame.h"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "murk/core/reference/tracer.h"

namespace murk::reference {

double ReferenceFrame::relative_stderr() const {
  double s2 = 0.0, l2 = 0.0;
  for (std::size_t i = 0; i < radiance.size(); ++i) {
    s2 += double(stderr_[i]) * double(stderr_[i]);
    l2 += double(radiance[i]) * double(radiance[i]);
  }
  return l2 > 0.0 ? std::sqrt(s2 / l2) : 0.0;
}

ReferenceFrame reference_frame(const scene::SceneDesc& scene, const render::Pose& pose,
                               const render::Camera& camera, const render::CameraMount& mount,
                               const FrameOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const Eigen::Matrix3d world_from_vehicle = pose.world_from_vehicle.toRotationMatrix();
  const Eigen::Matrix3d world_from_camera = world_from_vehicle * render::vehicle_from_camera(mount);
  const Vec3 origin = pose.position + world_from_vehicle * mount.offset;
  const Tracer tracer(scene, world_from_vehicle, pose.position);
  if (!tracer.inside(origin) || !scene.domain.contains(origin))
    throw std::invalid_argument("the camera is outside the water");
  const render::Intrinsics& k = camera.intrinsics();
  ReferenceFrame f;
  f.pixels = options.pixels;
  for (const auto& q : f.pixels)
    if (q[0] < 0 || q[0] >= k.width || q[1] < 0 || q[1] >= k.height)
      throw std::invalid_argument("reference frame: no pixel " + std::to_string(q[0]) + "," + std::to_string(q[1]));
  f.width = f.pixels.empty() ? k.width : static_cast<int>(f.pixels.size());
  f.height = f.pixels.empty() ? k.height : 1;
  f.band_index = options.bands;
  if (f.band_index.empty())
    for (int b = 0; b < tracer.bands(); ++b) f.band_index.push_back(b);
  for (int b : f.band_index)
    if (b < 0 || b >= tracer.bands()) throw std::invalid_argument("reference frame: no band " + std::to_string(b));
  f.bands = static_cast<int>(f.band_index.size());
  const std::size_t pixels = std::size_t(f.width) * f.height;
  const std::size_t values = pixels * std::size_t(f.bands);
  std::vector<Vec3> rays(pixels);
  f.object.assign(pixels, -1);
  const scene::ObjectSet objects(scene);
  for (int y = 0; y < f.height; ++y)
    for (int x = 0; x < f.width; ++x) {
      const std::size_t px = std::size_t(y) * f.width + x;
      const auto cam = f.pixels.empty() ? std::array<int, 2>{x, y} : f.pixels[px];
      rays[px] = world_from_camera * camera.ray(cam[0] + 0.5, cam[1] + 0.5);
      if (const auto hit =
              objects.intersect(origin, rays[px], 1e-9, 1e3 * scene.domain.size().norm()))
        f.object[px] = static_cast<int>(hit->object);
    }
  std::vector<double> sum(values, 0.0), sum2(values, 0.0);
  long long done = 0;
  const int n = std::max(1, options.paths_per_pixel);
  for (int pass = 0;; ++pass) {
    const long long count = pass < 2 ? n : done;  // N, N, 2N, 4N, ...: the total doubles
    parallel_for(f.height, options.threads, [&](int y) {
      for (int x = 0; x < f.width; ++x) {
        const std::size_t px = std::size_t(y) * f.width + x;
        for (int b = 0; b < f.bands; ++b) {
          const std::size_t i = px * std::size_t(f.bands) + b;
          // Streams by camera pixel and scene band, so a subset traces what the full frame does.
          const int band = f.band_index[std::size_t(b)];
          const std::size_t cam = f.pixels.empty() ? px : std::size_t(f.pixels[px][1]) * k.width + f.pixels[px][0];
          Rng rng(stream_seed(options.seed, std::uint64_t(pass), cam * std::size_t(tracer.bands()) + std::size_t(band)));
          double s = 0.0, s2 = 0.0;
          for (long long p = 0; p < count; ++p) {
            const double l = tracer.trace(band, origin, rays[px], rng, options.max_depth);
            s += l;
            s2 += l * l;
          }
          sum[i] += s;
          sum2[i] += s2;
        }
      }
    });
    done += count;
    f.paths_per_pixel = done;
    f.radiance.resize(values);
    f.stderr_.resize(values);
    const double m = double(done);
    for (std::size_t i = 0; i < values; ++i) {
      const double mean = sum[i] / m;
      f.radiance[i] = static_cast<float>(mean);
      f.stderr_[i] = static_cast<float>(
          std::sqrt(std::max(0.0, sum2[i] / m - mean * mean) / std::max(1.0, m - 1.0)));
    }
    if (options.target_relative_stderr <= 0.0 ||
        f.relative_stderr() <= options.target_relative_stderr ||
        2 * done > options.max_paths_per_pixel)
      break;
  }
  f.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return f;
}

}  // namespace murk::reference
