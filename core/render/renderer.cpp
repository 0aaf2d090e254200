#include "murk/core/render/renderer.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <numbers>

#include "murk/core/render/frame_pipeline.h"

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

PixelRays::PixelRays(const Camera& camera) : width(camera.intrinsics().width), height(camera.intrinsics().height) {
  direction.resize(std::size_t(width) * height);
  vignetting.resize(direction.size());
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const std::size_t px = std::size_t(y) * width + x;
      direction[px] = camera.ray(x + 0.5, y + 0.5).cast<float>();
      vignetting[px] = static_cast<float>(camera.vignetting(x + 0.5, y + 0.5));
    }
}

RenderTimes& RenderTimes::operator+=(const RenderTimes& o) {
  surfaces += o.surfaces;
  march += o.march;
  veil += o.veil;
  interpolation += o.interpolation;
  blur += o.blur;
  return *this;
}

BandFrame render_bands(const lightfield::LightField& field, const Pose& pose, const PixelRays& rays,
                       const CameraMount& mount, const RenderOptions& options, RenderTimes* times) {
  detail::BandFramePipeline frame(field, pose, rays, mount, options);
  frame.place_lamps();
  // With a surface step > 1: first the geometry of every pixel and the
  // lighting of the lattice pixels, then every other pixel interpolates
  // between its lattice neighbours when they agree. Without the peak blur,
  // what a lattice pixel receives in all (its surface attenuated, plus the
  // in-scattered light) is interpolated whole, and a pixel that agrees with
  // its neighbours costs one interpolation.
  if (frame.surface_lattice()) {
    frame.trace_surfaces();
    if (frame.interpolates_whole()) frame.light_lattice();
    frame.light_surface_nodes();
    frame.mark_smooth_cells();
  }
  frame.shade_pixels();
  // Every pixel's in-scattered light (already added where surfaces were
  // interpolated whole); with the peak blur, the lamps' veil's peak share
  // joins the surfaces' in the blur.
  if (!frame.interpolates_whole()) {
    frame.light_lattice();
    frame.add_in_scattered();
  }
  if (frame.blurs_peak())
    frame.blur_peak();
  else
    frame.add_sharp_lamps();
  if (times) frame.add_times(*times);
  return frame.take_frame();
}

BandFrame render_bands(const lightfield::LightField& field, const Pose& pose, const Camera& camera,
                       const CameraMount& mount, int threads) {
  RenderOptions o;
  o.threads = threads;
  return render_bands(field, pose, PixelRays(camera), mount, o);
}

DevelopedFrame develop(const BandFrame& frame, const PixelRays& rays, const spectral::SensorResponse& sensor,
                       const spectral::Exposure& exposure, int threads) {
  DevelopedFrame d;
  d.width = frame.width;
  d.height = frame.height;
  d.channels = sensor.channels;
  const std::size_t pixels = std::size_t(d.width) * d.height;
  d.linear.assign(pixels * d.channels, 0.0f);
  // Per channel: the sensor weight of each band, times exposure and white balance.
  const int nb = frame.bands;
  std::vector<float> weight(std::size_t(d.channels) * nb);
  const std::array<double, 3> scale = exposure.apply({1.0, 1.0, 1.0});
  for (int c = 0; c < d.channels; ++c)
    for (int b = 0; b < nb; ++b) weight[std::size_t(c) * nb + b] = static_cast<float>(sensor.weight[c][b] * scale[c]);
  parallel_rows(d.height, threads, [&](int y, int) {
    for (std::size_t px = std::size_t(y) * d.width; px < std::size_t(y + 1) * d.width; ++px) {
      const float* l = frame.radiance.data() + px * nb;
      for (int c = 0; c < d.channels; ++c) {
        const float* wc = weight.data() + std::size_t(c) * nb;
        float v = 0.0f;
        for (int b = 0; b < nb; ++b) v += wc[b] * l[b];
        d.linear[px * d.channels + c] = rays.vignetting[px] * v;
      }
    }
  });
  return d;
}

DevelopedFrame develop(const BandFrame& frame, const Camera& camera, const spectral::SensorResponse& sensor,
                       const spectral::Exposure& exposure) {
  return develop(frame, PixelRays(camera), sensor, exposure);
}

double auto_exposure_gain(const DevelopedFrame& f, double percentile, double target) {
  if (f.linear.empty()) return 1.0;
  const std::size_t every = std::max<std::size_t>(1, f.linear.size() >> 17);
  std::vector<float> v;
  v.reserve(f.linear.size() / every + 1);
  for (std::size_t i = 0; i < f.linear.size(); i += every) v.push_back(f.linear[i]);
  const auto k = static_cast<std::ptrdiff_t>(std::clamp(percentile, 0.0, 1.0) * double(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  const double p = v[static_cast<std::size_t>(k)];
  return p > 0.0 ? target / p : 1.0;
}

std::vector<std::uint8_t> encode_srgb8(const DevelopedFrame& f) {
  // A table over linear values in steps of 2^-16: its codes differ from
  // quantize(srgb_encode(v), 8) only where v is within 2^-16 of a code boundary.
  static const std::vector<std::uint8_t> table = [] {
    std::vector<std::uint8_t> t(65537);
    for (std::size_t i = 0; i < t.size(); ++i)
      t[i] = static_cast<std::uint8_t>(spectral::quantize(spectral::srgb_encode(double(i) / 65536.0), 8));
    return t;
  }();
  std::vector<std::uint8_t> out(f.linear.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    // NaN (which std::clamp passes through) maps to 0, never outside the table.
    out[i] = table[static_cast<std::size_t>((f.linear[i] > 0.0f ? std::min(f.linear[i], 1.0f) : 0.0f) * 65536.0f + 0.5f)];
  return out;
}

std::vector<std::uint16_t> encode_srgb16(const DevelopedFrame& f) {
  std::vector<std::uint16_t> out(f.linear.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = static_cast<std::uint16_t>(spectral::quantize(spectral::srgb_encode(f.linear[i]), 16));
  return out;
}

}  // namespace murk::render
