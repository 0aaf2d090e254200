#include "murk/core/render/frame_pipeline.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <span>


namespace murk::render::detail {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Pixels whose ray length differs from a lattice point's by more than this
// fraction do not take that point's in-scattered light.
constexpr double kDepthTolerance = 0.1;

// A lattice cell whose corners' in-scattered light (summed over the bands)
// differs by more than this factor is not interpolated: a lamp's glow in view
// grows as 1 / angle toward the lamp, which no bilinear step follows (a point
// lamp 0.8 m above the seabed was 75 % off on the pixels beside it).
constexpr float kLightSpread = 1.25f;

// Neighbours whose rays differ in length by more than this see seabed
// points too far apart for their lighting to be interpolated (grazing views).
constexpr float kSurfaceAgree = 0.02f;

// The lattice step: a power of two with about 80 points across, or as asked.
int lattice_step(const RenderOptions& o, int width) {
  if (o.lattice > 0) return o.lattice;
  int step = 1;
  while (step * 2 <= width / std::max(1, o.lattice_across)) step *= 2;
  return step;
}

// The surface a ray stop is on, as an id: the end, or the object.
int surface_id(const lightfield::RayStop& stop) {
  return stop.end == lightfield::RayEnd::object ? stop.object : -1 - static_cast<int>(stop.end);
}
}  // namespace

BandFramePipeline::BandFramePipeline(const lightfield::LightField& field, const Pose& pose, const PixelRays& rays,
                                     const CameraMount& mount, const RenderOptions& options)
    : field_(field),
      rays_(rays),
      w_(rays.width),
      h_(rays.height),
      nb_(field.bands()),
      st_(field.band_stride()),
      pixels_(std::size_t(w_) * h_),
      world_from_vehicle_(pose.world_from_vehicle.toRotationMatrix()),
      world_from_camera_(world_from_vehicle_ * vehicle_from_camera(mount)),
      origin_(pose.position + world_from_vehicle_ * mount.offset),
      workers_(thread_count(options.threads)),
      spent_(static_cast<std::size_t>(workers_)),
      length_(pixels_),
      ax_(w_, lattice_step(options, w_)),
      ay_(h_, ax_.step),
      nodes_(std::size_t(ax_.n) * ay_.n),
      node_light_(nodes_ * st_),
      node_rate_(nodes_ * st_),
      node_length_(nodes_),
      node_sum_(nodes_),
      node_peak_(options.peak_blur ? nodes_ * st_ : 0),
      light_columns_(ax_, w_),
      blur_(options.peak_blur),
      // Written whole by shade_pixels, so not zeroed first.
      peak_(blur_ ? new float[pixels_ * st_] : nullptr),
      margin_(std::max(w_, h_) / 4),
      ss_(std::max(1, options.surface_step)),
      whole_(ss_ > 1 && !blur_),
      sx_(w_, ss_),
      sy_(h_, ss_),
      surface_(ss_ > 1 ? pixels_ : 0),
      node_stop_(ss_ > 1 ? std::size_t(sx_.n) * sy_.n : 0),
      node_end_(ss_ > 1 ? std::size_t(sx_.n) * sy_.n * st_ : 0),
      node_total_(whole_ ? std::size_t(sx_.n) * sy_.n * nb_ : 0),
      cell_smooth_(ss_ > 1 ? std::size_t(sx_.n) * sy_.n : 0),
      surface_columns_(sx_, ss_ > 1 ? w_ : 0) {
  f_.width = w_;
  f_.height = h_;
  f_.bands = nb_;
  f_.radiance.resize(pixels_ * nb_);  // every value is written by the stages
  f_.depth.assign(pixels_, std::numeric_limits<float>::infinity());
  f_.object.assign(pixels_, -1);
}

// The lamps the frame draws as points, before any veil is computed (the
// veil leaves their peak out).
void BandFramePipeline::place_lamps() {
  lamps_ = lamps_in_view(field_, origin_, world_from_camera_, rays_);
}

void BandFramePipeline::add_times(RenderTimes& times) const {
  for (const auto& t : spent_) times += t;
}

// Pixel px's in-scattered light (st_ floats) and, unless rate is null, its
// rate of change along the ray, computed along the ray's whole length; unless
// peak is null, the share of it to blur (LightField::add_lamp_veil).
void BandFramePipeline::in_scattered(std::size_t px, float* out, float* rate, float* peak, RenderTimes& t) const {
  const Eigen::Vector3d d = ray(px);
  const std::span<float> o(out, std::size_t(st_)),
      r = rate ? std::span<float>(rate, std::size_t(st_)) : std::span<float>(),
      pk = peak ? std::span<float>(peak, std::size_t(st_)) : std::span<float>();
  std::fill(o.begin(), o.end(), 0.0f);
  std::fill(r.begin(), r.end(), 0.0f);
  std::fill(pk.begin(), pk.end(), 0.0f);
  const auto t0 = Clock::now();
  field_.add_stored_light(origin_, d, length_[px], o, r);
  const auto t1 = Clock::now();
  field_.add_lamp_veil(origin_, d, length_[px], o, r, pk, lamps_.images);
  t.march += std::chrono::duration<double>(t1 - t0).count();
  t.veil += since(t1);
}

// The in-scattered light and its rate of change at every node of the
// lattice, and the node rays' lengths (once every ray's length is known).
void BandFramePipeline::light_lattice() {
  parallel_rows(ay_.n, workers_, [&](int j, int worker) {
    for (int i = 0; i < ax_.n; ++i) {
      const std::size_t node = std::size_t(j) * ax_.n + i;
      const std::size_t px = std::size_t(ay_.pixel(j)) * w_ + ax_.pixel(i);
      node_length_[node] = length_[px];
      in_scattered(px, node_light_.data() + node * st_, node_rate_.data() + node * st_,
                   blur_ ? node_peak_.data() + node * st_ : nullptr, spent_[std::size_t(worker)]);
      float sum = 0.0f;
      for (int k = 0; k < st_; ++k) sum += node_light_[node * st_ + k];
      node_sum_[node] = sum;
    }
  });
}

// A pixel's in-scattered light (st floats): the lattice's, moved to the
// pixel's ray length, or its own when too few corners have similar lengths.
// Unless peak is null (with the peak blur), the share of it to blur, likewise.
void BandFramePipeline::light_at(int x, int y, float* light, float* peak, RenderTimes& t) const {
  const std::size_t px = std::size_t(y) * w_ + x;
  int j;
  float fy;
  ay_.cell(y, j, fy);
  const int i = light_columns_.i[std::size_t(x)];
  const float fx = light_columns_.f[std::size_t(x)];
  const int i1 = std::min(i + 1, ax_.n - 1), j1 = std::min(j + 1, ay_.n - 1);
  const std::size_t corner[4] = {std::size_t(j) * ax_.n + i, std::size_t(j) * ax_.n + i1, std::size_t(j1) * ax_.n + i,
                                 std::size_t(j1) * ax_.n + i1};
  const float weight[4] = {(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy};
  const float len = length_[px];
  float total = 0.0f, usable = 0.0f, lo = std::numeric_limits<float>::infinity(), hi = 0.0f;
  for (int k = 0; k < st_; ++k) light[k] = 0.0f;
  if (peak)
    for (int k = 0; k < st_; ++k) peak[k] = 0.0f;
  for (int c = 0; c < 4; ++c) {
    if (weight[c] <= 0.0f) continue;
    total += weight[c];
    lo = std::min(lo, node_sum_[corner[c]]);
    hi = std::max(hi, node_sum_[corner[c]]);
    const float dl = len - node_length_[corner[c]];
    if (std::abs(dl) > static_cast<float>(kDepthTolerance) * std::max(len, node_length_[corner[c]])) continue;
    usable += weight[c];
    // Restricted: the compiler may then vectorise across the bands.
    const float* __restrict a = node_light_.data() + corner[c] * st_;
    const float* __restrict r = node_rate_.data() + corner[c] * st_;
    float* __restrict l = light;
    const float wc = weight[c];
    for (int k = 0; k < st_; ++k) l[k] += wc * (a[k] + dl * r[k]);
    if (peak) {
      const float* __restrict pa = node_peak_.data() + corner[c] * st_;
      for (int k = 0; k < st_; ++k) peak[k] += wc * pa[k];
    }
  }
  if (usable >= 0.25f * total && !(hi > kLightSpread * lo)) {
    const float norm = 1.0f / usable;
    for (int k = 0; k < st_; ++k) light[k] *= norm;
    if (peak)  // the rate moved light[k] to this ray's length; the peak share stays within it
      for (int k = 0; k < st_; ++k) peak[k] = std::min(peak[k] * norm, std::max(light[k], 0.0f));
  } else {
    in_scattered(px, light, nullptr, peak, t);
  }
}

// The first pass with a surface step > 1: every pixel's ray to what it ends
// on (its length, depth, object and surface id), and the stops at the
// surface-lattice nodes.
void BandFramePipeline::trace_surfaces() {
  parallel_rows(h_, workers_, [&](int y, int worker) {
    const auto t0 = Clock::now();
    const int j = sy_.point_at(y);
    for (int x = 0; x < w_; ++x) {
      const std::size_t px = std::size_t(y) * w_ + x;
      const lightfield::RayStop stop = field_.trace(origin_, ray(px));
      length_[px] = static_cast<float>(stop.t);
      surface_[px] = surface_id(stop);
      if (stop.surface()) {
        f_.depth[px] = static_cast<float>(stop.t);
        f_.object[px] = stop.object;
      }
      if (const int i = sx_.point_at(x); j >= 0 && i >= 0) node_stop_[std::size_t(j) * sx_.n + i] = stop;
    }
    spent_[std::size_t(worker)].surfaces += since(t0);
  });
}

// At the surface-lattice nodes: the end radiance and, when interpolating
// whole, what the node's pixel receives in all (its surface attenuated, plus
// its in-scattered light).
void BandFramePipeline::light_surface_nodes() {
  parallel_rows(sy_.n, workers_, [&](int j, int worker) {
    RenderTimes& t = spent_[std::size_t(worker)];
    const auto t0 = Clock::now();
    std::vector<float> trans(static_cast<std::size_t>(st_)), light(trans);
    const int y = sy_.pixel(j);
    for (int i = 0; i < sx_.n; ++i) {
      const std::size_t node = std::size_t(j) * sx_.n + i, px = std::size_t(y) * w_ + sx_.pixel(i);
      const Eigen::Vector3d d = ray(px);
      float* end = node_end_.data() + node * st_;
      field_.end_radiance(node_stop_[node], d, std::span<float>(end, std::size_t(st_)));
      if (!whole_) continue;
      field_.transmittance(origin_, d, node_stop_[node].t, trans);
      float* out = node_total_.data() + node * nb_;
      for (int k = 0; k < nb_; ++k) out[k] = trans[k] * end[k];
    }
    const auto t1 = Clock::now();
    t.surfaces += std::chrono::duration<double>(t1 - t0).count();
    if (!whole_) return;
    const double own_before = t.march + t.veil;
    for (int i = 0; i < sx_.n; ++i) {
      light_at(sx_.pixel(i), y, light.data(), nullptr, t);
      float* out = node_total_.data() + (std::size_t(j) * sx_.n + i) * nb_;
      for (int k = 0; k < nb_; ++k) out[k] += light[k];
    }
    t.interpolation += since(t1) - (t.march + t.veil - own_before);
  });
}

// Which surface-lattice cells are smooth (cell_smooth_): one surface over
// the cell, and the corners' end radiances within 25 %.
void BandFramePipeline::mark_smooth_cells() {
  parallel_rows(sy_.n, workers_, [&](int j, int worker) {
    const auto t0 = Clock::now();
    const int j1 = std::min(j + 1, sy_.n - 1);
    for (int i = 0; i < sx_.n; ++i) {
      const int i1 = std::min(i + 1, sx_.n - 1);
      const std::size_t first = std::size_t(sy_.pixel(j)) * w_ + sx_.pixel(i);
      bool same = true;
      for (int yy = sy_.pixel(j); same && yy <= sy_.pixel(j1); ++yy)
        for (int xx = sx_.pixel(i); same && xx <= sx_.pixel(i1); ++xx) {
          const std::size_t c = std::size_t(yy) * w_ + xx;
          same = surface_[c] == surface_[first];
        }
      float lo = std::numeric_limits<float>::infinity(), hi = 0.0f;
      for (const std::size_t node : {std::size_t(j) * sx_.n + i, std::size_t(j) * sx_.n + i1,
                                     std::size_t(j1) * sx_.n + i, std::size_t(j1) * sx_.n + i1}) {
        float sum = 0.0f;
        for (int k = 0; k < nb_; ++k) sum += node_end_[node * st_ + k];
        lo = std::min(lo, sum);
        hi = std::max(hi, sum);
      }
      cell_smooth_[std::size_t(j) * sx_.n + i] = same && hi <= 1.25f * lo;
    }
    spent_[std::size_t(worker)].surfaces += since(t0);
  });
}

// With a surface lattice, for pixel (x, px) in lattice row j at weight fy:
// where its cell and corners agree, interpolates the corners' lighting (when
// interpolating whole, what they receive in all, into out; else their end
// radiance, into end) and returns true.
bool BandFramePipeline::surface_from_corners(int x, std::size_t px, int j, float fy, float* out, float* end) const {
  const int i = surface_columns_.i[std::size_t(x)];
  const float fx = surface_columns_.f[std::size_t(x)];
  const int i1 = std::min(i + 1, sx_.n - 1), j1 = std::min(j + 1, sy_.n - 1);
  const std::size_t nodes4[4] = {std::size_t(j) * sx_.n + i, std::size_t(j) * sx_.n + i1,
                                 std::size_t(j1) * sx_.n + i, std::size_t(j1) * sx_.n + i1};
  const std::size_t at[4] = {std::size_t(sy_.pixel(j)) * w_ + sx_.pixel(i),
                             std::size_t(sy_.pixel(j)) * w_ + sx_.pixel(i1),
                             std::size_t(sy_.pixel(j1)) * w_ + sx_.pixel(i),
                             std::size_t(sy_.pixel(j1)) * w_ + sx_.pixel(i1)};
  // The cell allows it, and the corners' rays have lengths like this one's.
  bool agree = cell_smooth_[std::size_t(j) * sx_.n + i] != 0;
  for (int c = 0; agree && c < 4; ++c)
    agree = std::abs(length_[at[c]] - length_[px]) <= kSurfaceAgree * length_[px];
  if (agree) {
    const float wq[4] = {(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy};
    const std::vector<float>& from = whole_ ? node_total_ : node_end_;
    const int n = whole_ ? nb_ : st_;
    float* to = whole_ ? out : end;
    for (int k = 0; k < n; ++k) {
      float v = 0.0f;
      for (int c = 0; c < 4; ++c) v += wq[c] * from[nodes4[c] * std::size_t(n) + k];
      to[k] = v;
    }
  }
  return agree;
}

// Surfaces, per pixel: what each ray ends on, lit and attenuated. With the
// peak blur, what arrives unscattered (e^{-c D}) stays sharp and what
// scattered in the peak (e^{-K' D} - e^{-c D}) is blurred by blur_peak.
// With a surface lattice, pixels whose corners agree take their lighting
// (interpolating whole: their total, in-scattered light included); without
// it, every ray is traced here.
void BandFramePipeline::shade_pixels() {
  parallel_rows(h_, workers_, [&](int y, int worker) {
    const auto t0 = Clock::now();
    std::vector<float> trans(static_cast<std::size_t>(st_)), sharp(trans), end(trans), light(trans);
    int j = 0;
    float fy = 0.0f;
    if (ss_ > 1) sy_.cell(y, j, fy);
    for (int x = 0; x < w_; ++x) {
      const std::size_t px = std::size_t(y) * w_ + x;
      float* out = f_.radiance.data() + px * nb_;
      bool lit = false;
      if (ss_ > 1 && surface_from_corners(x, px, j, fy, out, end.data())) {
        if (whole_) continue;
        lit = true;
      }
      lightfield::RayStop stop;
      if (ss_ > 1) {
        const int nj = sy_.point_at(y), ni = sx_.point_at(x);
        stop = nj >= 0 && ni >= 0 ? node_stop_[std::size_t(nj) * sx_.n + ni] : field_.trace(origin_, ray(px));
      } else {
        stop = field_.trace(origin_, ray(px));
        length_[px] = static_cast<float>(stop.t);
        if (stop.surface()) {
          f_.depth[px] = static_cast<float>(stop.t);
          f_.object[px] = stop.object;
        }
      }
      const Eigen::Vector3d d = ray(px);
      field_.transmittance(origin_, d, stop.t, trans, blur_ ? std::span<float>(sharp) : std::span<float>());
      if (!lit) field_.end_radiance(stop, d, end);
      if (blur_) {
        float* pk = peak_.get() + px * st_;
        for (int k = 0; k < st_; ++k) pk[k] = (trans[k] - sharp[k]) * end[k];
        for (int k = 0; k < nb_; ++k) out[k] = sharp[k] * end[k];
      } else {
        for (int k = 0; k < nb_; ++k) out[k] = trans[k] * end[k];
      }
      if (whole_) {
        light_at(x, y, light.data(), nullptr, spent_[std::size_t(worker)]);
        for (int k = 0; k < nb_; ++k) out[k] += light[k];
      }
    }
    spent_[std::size_t(worker)].surfaces += since(t0);
  });
}

// With the peak blur: what scattered in the peak, and the lamps in view as
// points (lamp_points.h), blurred by the frame's typical peak depth on a
// canvas a margin wider than the frame (its border the frame's edge pixels
// repeated: light is blurred out of the frame as the world beyond it blurs
// light in), and added to the frame.
void BandFramePipeline::blur_peak() {
  // The frame's typical peak depth f b D, from the median surface distance.
  const auto t0 = Clock::now();
  std::vector<float> depths;
  for (std::size_t px = 0; px < pixels_; px += 7)
    if (std::isfinite(f_.depth[px])) depths.push_back(f_.depth[px]);
  double median = 0.0;
  if (!depths.empty()) {
    std::nth_element(depths.begin(), depths.begin() + std::ptrdiff_t(depths.size() / 2), depths.end());
    median = depths[depths.size() / 2];
  }
  std::vector<double> lambda(static_cast<std::size_t>(nb_));
  for (int k = 0; k < nb_; ++k) lambda[std::size_t(k)] = blur_->peak_rate(k) * median;
  const int m = margin_;
  const int cw = w_ + 2 * m, ch = h_ + 2 * m;
  std::vector<float> canvas_store(std::size_t(cw) * ch * st_);
  const Canvas canvas{cw, ch, m, st_, canvas_store};
  parallel_rows(ch, workers_, [&](int y, int) {
    const int fy = std::clamp(y - m, 0, h_ - 1);
    for (int x = 0; x < cw; ++x) {
      const float* from = peak_.get() + (std::size_t(fy) * w_ + std::clamp(x - m, 0, w_ - 1)) * st_;
      std::copy(from, from + st_, canvas.at(x, y));
    }
  });
  add_lamp_points(lamps_.points, canvas);
  blur_->apply(cw, ch, st_, canvas.v, lambda, workers_);
  parallel_rows(h_, workers_, [&](int y, int) {
    for (int x = 0; x < w_; ++x) {
      const float* pk = canvas.at(x + m, y + m);
      float* out = f_.radiance.data() + (std::size_t(y) * w_ + x) * nb_;
      for (int k = 0; k < nb_; ++k) out[k] += pk[k];
    }
  });
  spent_[0].blur += since(t0) * workers_;  // wall time on every worker
}

// Without the peak blur, the lamps in view as points added to the frame
// sharp, as the surfaces' peak-scattered light arrives: their light is in the
// frame, and their veil no longer counts every scattering in the peak.
void BandFramePipeline::add_sharp_lamps() {
  const Canvas frame{w_, h_, 0, nb_, f_.radiance};
  add_lamp_points(lamps_.points, frame);
}

// Every pixel's in-scattered light, from the lattice (light_lattice first),
// added to the frame; with the peak blur, the share to blur goes to its
// buffer (blur_peak then).
void BandFramePipeline::add_in_scattered() {
  parallel_rows(h_, workers_, [&](int y, int worker) {
    RenderTimes& t = spent_[std::size_t(worker)];
    std::vector<float> light(static_cast<std::size_t>(st_)), peak(light);
    const auto t_row = Clock::now();
    const double own_before = t.march + t.veil;
    for (int x = 0; x < w_; ++x) {
      const std::size_t px = std::size_t(y) * w_ + x;
      float* out = f_.radiance.data() + px * nb_;
      if (blur_) {
        light_at(x, y, light.data(), peak.data(), t);
        float* pk = peak_.get() + px * st_;
        for (int k = 0; k < nb_; ++k) {
          out[k] += light[k] - peak[k];
          pk[k] += peak[k];
        }
      } else {
        light_at(x, y, light.data(), nullptr, t);
        for (int k = 0; k < nb_; ++k) out[k] += light[k];
      }
    }
    t.interpolation += since(t_row) - (t.march + t.veil - own_before);
  });
}

}  // namespace murk::render::detail
