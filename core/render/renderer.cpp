#include "murk/core/render/renderer.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

namespace murk::render {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Pixels whose ray length differs from a lattice point's by more than this
// fraction do not take that point's in-scattered light.
constexpr double kDepthTolerance = 0.1;

// The lattice step: a power of two with about 80 points across, or as asked.
int lattice_step(const RenderOptions& o, int width) {
  if (o.lattice > 0) return o.lattice;
  int step = 1;
  while (step * 2 <= width / std::max(1, o.lattice_across)) step *= 2;
  return step;
}

// Lattice points along one axis: 0, s, 2s, ... and the last pixel.
struct LatticeAxis {
  int step = 1, n = 1, pixels = 1;
  LatticeAxis(int pixel_count, int s) : step(s), pixels(pixel_count) { n = (pixel_count - 1 + s - 1) / s + 1; }
  int pixel(int i) const { return std::min(i * step, pixels - 1); }
  // The cell holding pixel p and the weight of its upper end.
  void cell(int p, int& i, float& f) const {
    if (n < 2) {
      i = 0;
      f = 0.0f;
      return;
    }
    i = std::min(p / step, n - 2);
    const int p0 = pixel(i), p1 = pixel(i + 1);
    f = p1 > p0 ? float(p - p0) / float(p1 - p0) : 0.0f;
  }
};
}  // namespace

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

int thread_count(int threads) {
  return threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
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

BandFrame render_bands(const solver::LightField& field, const Pose& pose, const PixelRays& rays,
                       const CameraMount& mount, const RenderOptions& options, RenderTimes* times) {
  const int w = rays.width, h = rays.height, nb = field.bands(), st = field.band_stride();
  const std::size_t pixels = std::size_t(w) * h;
  BandFrame f;
  f.width = w;
  f.height = h;
  f.bands = nb;
  f.radiance.resize(pixels * nb);  // every value is written below
  f.depth.assign(pixels, std::numeric_limits<float>::infinity());
  f.object.assign(pixels, -1);
  const Eigen::Matrix3d world_from_vehicle = pose.world_from_vehicle.toRotationMatrix();
  const Eigen::Matrix3d world_from_camera = world_from_vehicle * vehicle_from_camera(mount);
  const Eigen::Vector3d origin = pose.position + world_from_vehicle * mount.offset;
  auto ray = [&](std::size_t px) -> Eigen::Vector3d {
    return (world_from_camera * rays.direction[px].cast<double>()).normalized();
  };
  const int workers = thread_count(options.threads);
  std::vector<RenderTimes> spent(static_cast<std::size_t>(workers));

  // Surfaces, per pixel: what each ray ends on, lit and attenuated. With the
  // peak blur, what arrives unscattered (e^{-c D}) stays sharp and what
  // scattered in the peak (e^{-K' D} - e^{-c D}) is blurred below.
  const PeakBlur* blur = options.peak_blur;
  std::vector<float> length(pixels);
  // Written whole below, so not zeroed first.
  const std::unique_ptr<float[]> peak(blur ? new float[pixels * st] : nullptr);
  // With a surface step > 1: first the geometry of every pixel and the
  // lighting of the lattice pixels, then every other pixel interpolates
  // between its lattice neighbours when they agree.
  // Neighbours whose rays differ in length by more than this see seabed
  // points too far apart for their lighting to be interpolated (grazing views).
  constexpr float kSurfaceAgree = 0.02f;
  const int ss = std::max(1, options.surface_step);
  const LatticeAxis sx(w, ss), sy(h, ss);
  // Each pixel's stop from the first pass, reused by the lattice and by
  // pixels that light themselves (no ray is traced twice).
  std::vector<solver::RayStop> stops(ss > 1 ? pixels : 0);
  std::vector<float> node_end(ss > 1 ? std::size_t(sx.n) * sy.n * st : 0);
  if (ss > 1) {
    parallel_rows(h, workers, [&](int y, int worker) {
      const auto t0 = Clock::now();
      for (int x = 0; x < w; ++x) {
        const std::size_t px = std::size_t(y) * w + x;
        stops[px] = field.trace(origin, ray(px));
        length[px] = static_cast<float>(stops[px].t);
      }
      spent[std::size_t(worker)].surfaces += since(t0);
    });
    parallel_rows(sy.n, workers, [&](int j, int worker) {
      const auto t0 = Clock::now();
      for (int i = 0; i < sx.n; ++i) {
        const std::size_t px = std::size_t(sy.pixel(j)) * w + sx.pixel(i);
        const Eigen::Vector3d d = ray(px);
        field.end_radiance(stops[px], d,
                           std::span<float>(node_end.data() + (std::size_t(j) * sx.n + i) * st, std::size_t(st)));
      }
      spent[std::size_t(worker)].surfaces += since(t0);
    });
  }
  parallel_rows(h, workers, [&](int y, int worker) {
    const auto t0 = Clock::now();
    std::vector<float> trans(static_cast<std::size_t>(st)), sharp(trans), end(trans);
    int j = 0;
    float fy = 0.0f;
    if (ss > 1) sy.cell(y, j, fy);
    for (int x = 0; x < w; ++x) {
      const std::size_t px = std::size_t(y) * w + x;
      const Eigen::Vector3d d = ray(px);
      solver::RayStop stop;
      bool lit = false;
      if (ss > 1) {
        int i;
        float fx;
        sx.cell(x, i, fx);
        const int i1 = std::min(i + 1, sx.n - 1), j1 = std::min(j + 1, sy.n - 1);
        const std::size_t nodes[4] = {std::size_t(j) * sx.n + i, std::size_t(j) * sx.n + i1,
                                      std::size_t(j1) * sx.n + i, std::size_t(j1) * sx.n + i1};
        const std::size_t at[4] = {std::size_t(sy.pixel(j)) * w + sx.pixel(i), std::size_t(sy.pixel(j)) * w + sx.pixel(i1),
                                   std::size_t(sy.pixel(j1)) * w + sx.pixel(i), std::size_t(sy.pixel(j1)) * w + sx.pixel(i1)};
        // Every pixel of the cell ends on the same surface as this one (a
        // silhouette in the cell can cast a contact shadow into it), the
        // corners at similar distances, and the corners' lighting within 25 %
        // of each other (a shadow or cone edge crosses the cell otherwise).
        bool agree = true;
        for (int yy = sy.pixel(j); agree && yy <= sy.pixel(j1); ++yy)
          for (int xx = sx.pixel(i); agree && xx <= sx.pixel(i1); ++xx) {
            const std::size_t c = std::size_t(yy) * w + xx;
            agree = stops[c].end == stops[px].end && stops[c].object == stops[px].object;
          }
        float lo = std::numeric_limits<float>::infinity(), hi = 0.0f;
        for (int c = 0; agree && c < 4; ++c) {
          agree = std::abs(length[at[c]] - length[px]) <= kSurfaceAgree * length[px];
          float sum = 0.0f;
          for (int k = 0; k < nb; ++k) sum += node_end[nodes[c] * st + k];
          lo = std::min(lo, sum);
          hi = std::max(hi, sum);
        }
        agree = agree && hi <= 1.25f * lo;
        stop = stops[px];
        if (agree) {
          const float wq[4] = {(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy};
          for (int k = 0; k < st; ++k) {
            float v = 0.0f;
            for (int c = 0; c < 4; ++c) v += wq[c] * node_end[nodes[c] * st + k];
            end[k] = v;
          }
          lit = true;
        }
      } else {
        stop = field.trace(origin, d);
        length[px] = static_cast<float>(stop.t);
      }
      if (stop.surface()) {
        f.depth[px] = static_cast<float>(stop.t);
        f.object[px] = stop.object;
      }
      field.transmittance(origin, d, stop.t, trans, blur ? std::span<float>(sharp) : std::span<float>());
      if (!lit) field.end_radiance(stop, d, end);
      float* out = f.radiance.data() + px * nb;
      if (blur) {
        float* pk = peak.get() + px * st;
        for (int k = 0; k < st; ++k) pk[k] = (trans[k] - sharp[k]) * end[k];
        for (int k = 0; k < nb; ++k) out[k] = sharp[k] * end[k];
      } else {
        for (int k = 0; k < nb; ++k) out[k] = trans[k] * end[k];
      }
    }
    spent[std::size_t(worker)].surfaces += since(t0);
  });
  if (blur) {
    // The frame's typical peak depth f b D, from the median surface distance.
    const auto t0 = Clock::now();
    std::vector<float> depths;
    for (std::size_t px = 0; px < pixels; px += 7)
      if (std::isfinite(f.depth[px])) depths.push_back(f.depth[px]);
    double median = 0.0;
    if (!depths.empty()) {
      std::nth_element(depths.begin(), depths.begin() + std::ptrdiff_t(depths.size() / 2), depths.end());
      median = depths[depths.size() / 2];
    }
    std::vector<double> lambda(static_cast<std::size_t>(nb));
    for (int k = 0; k < nb; ++k) lambda[std::size_t(k)] = blur->peak_rate(k) * median;
    blur->apply(w, h, st, std::span<float>(peak.get(), pixels * st), lambda, workers);
    parallel_rows(h, workers, [&](int y, int) {
      for (int x = 0; x < w; ++x) {
        const std::size_t px = std::size_t(y) * w + x;
        const float* pk = peak.get() + px * st;
        float* out = f.radiance.data() + px * nb;
        for (int k = 0; k < nb; ++k) out[k] += pk[k];
      }
    });
    spent[0].blur += since(t0) * workers;  // wall time on every worker
  }

  // In-scattered light on the lattice, with its rate of change along the ray.
  const int step = lattice_step(options, w);
  const LatticeAxis ax(w, step), ay(h, step);
  const std::size_t nodes = std::size_t(ax.n) * ay.n;
  std::vector<float> node_light(nodes * st), node_rate(nodes * st), node_length(nodes);
  auto in_scattered = [&](std::size_t px, float* out, float* rate, RenderTimes& t) {
    const Eigen::Vector3d d = ray(px);
    const std::span<float> o(out, std::size_t(st)), r = rate ? std::span<float>(rate, std::size_t(st)) : std::span<float>();
    std::fill(o.begin(), o.end(), 0.0f);
    std::fill(r.begin(), r.end(), 0.0f);
    const auto t0 = Clock::now();
    field.add_stored_light(origin, d, length[px], o, r);
    const auto t1 = Clock::now();
    field.add_vehicle_veil(origin, d, length[px], o, r);
    t.march += std::chrono::duration<double>(t1 - t0).count();
    t.veil += since(t1);
  };
  parallel_rows(ay.n, workers, [&](int j, int worker) {
    for (int i = 0; i < ax.n; ++i) {
      const std::size_t node = std::size_t(j) * ax.n + i;
      const std::size_t px = std::size_t(ay.pixel(j)) * w + ax.pixel(i);
      node_length[node] = length[px];
      in_scattered(px, node_light.data() + node * st, node_rate.data() + node * st, spent[std::size_t(worker)]);
    }
  });

  // Every pixel: the lattice's light, moved to the pixel's ray length, or its own.
  parallel_rows(h, workers, [&](int y, int worker) {
    RenderTimes& t = spent[std::size_t(worker)];
    std::vector<float> light(static_cast<std::size_t>(st));
    int j;
    float fy;
    ay.cell(y, j, fy);
    const auto t_row = Clock::now();
    const double own_before = t.march + t.veil;
    for (int x = 0; x < w; ++x) {
      const std::size_t px = std::size_t(y) * w + x;
      int i;
      float fx;
      ax.cell(x, i, fx);
      const std::size_t corner[4] = {std::size_t(j) * ax.n + i, std::size_t(j) * ax.n + std::min(i + 1, ax.n - 1),
                                     std::size_t(std::min(j + 1, ay.n - 1)) * ax.n + i,
                                     std::size_t(std::min(j + 1, ay.n - 1)) * ax.n + std::min(i + 1, ax.n - 1)};
      const float weight[4] = {(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy};
      const float len = length[px];
      float total = 0.0f, usable = 0.0f;
      for (int k = 0; k < st; ++k) light[k] = 0.0f;
      for (int c = 0; c < 4; ++c) {
        if (weight[c] <= 0.0f) continue;
        total += weight[c];
        const float dl = len - node_length[corner[c]];
        if (std::abs(dl) > static_cast<float>(kDepthTolerance) * std::max(len, node_length[corner[c]])) continue;
        usable += weight[c];
        const float* a = node_light.data() + corner[c] * st;
        const float* r = node_rate.data() + corner[c] * st;
        for (int k = 0; k < st; ++k) light[k] += weight[c] * (a[k] + dl * r[k]);
      }
      if (usable >= 0.25f * total) {
        const float norm = 1.0f / usable;
        for (int k = 0; k < st; ++k) light[k] *= norm;
      } else {
        in_scattered(px, light.data(), nullptr, t);
      }
      float* out = f.radiance.data() + px * nb;
      for (int k = 0; k < nb; ++k) out[k] += light[k];
    }
    t.interpolation += since(t_row) - (t.march + t.veil - own_before);
  });
  if (times)
    for (const auto& t : spent) *times += t;
  return f;
}

BandFrame render_bands(const solver::LightField& field, const Pose& pose, const Camera& camera,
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
