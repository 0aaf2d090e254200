#include "murk/bench/frame_comparison.h"

#include "murk/core/render/frame_maker.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>

namespace murk::bench {

namespace {

template <class T>
void put(std::ostream& out, const T& v) {
  out.write(reinterpret_cast<const char*>(&v), sizeof v);
}
template <class T>
void get(std::istream& in, T& v) {
  in.read(reinterpret_cast<char*>(&v), sizeof v);
}
template <class T>
void put_vector(std::ostream& out, const std::vector<T>& v) {
  put(out, v.size());
  out.write(reinterpret_cast<const char*>(v.data()), std::streamsize(v.size() * sizeof(T)));
}
template <class T>
void get_vector(std::istream& in, std::vector<T>& v) {
  std::size_t n = 0;
  get(in, n);
  if (!in || n > (std::size_t(1) << 32)) {
    in.setstate(std::ios::failbit);
    return;
  }
  v.resize(n);
  in.read(reinterpret_cast<char*>(v.data()), std::streamsize(n * sizeof(T)));
}

// The reference's bands (a subset of the scene's) as their own Wavelengths:
// rebin() reads only centres and widths.
std::vector<double> on_reference_bands(const spectral::Wavelengths& dom_wl, const std::vector<double>& v,
                                       const spectral::Wavelengths& ref_wl, const std::vector<int>& bands) {
  const std::vector<double> all = rebin(dom_wl, v, ref_wl);
  std::vector<double> out;
  for (int b : bands) out.push_back(all[std::size_t(b)]);
  return out;
}

// Point values (per point, `per_point` blocks of the DOM's bands) against the
// reference's (the same blocks on the reference's bands).
ErrorSum point_errors(const std::vector<double>& dom, const std::vector<double>& ref, const std::vector<double>& se,
                      std::size_t points, std::size_t per_point, const spectral::Wavelengths& dom_wl,
                      const spectral::Wavelengths& ref_wl) {
  ErrorSum sum;
  const std::size_t dnb = std::size_t(dom_wl.size()), rnb = std::size_t(ref_wl.size());
  for (std::size_t p = 0; p < points * per_point; ++p) {
    const std::vector<double> v(dom.begin() + std::ptrdiff_t(p * dnb), dom.begin() + std::ptrdiff_t((p + 1) * dnb));
    const auto vr = rebin(dom_wl, v, ref_wl);
    for (std::size_t k = 0; k < rnb; ++k) sum.add(vr[k], ref[p * rnb + k], se[p * rnb + k]);
  }
  return sum;
}

}  // namespace

double ErrorSum::corrected() const { return r2 > 0 ? std::sqrt(std::max(0.0, d2 - s2) / r2) : 0.0; }
double ErrorSum::raw() const { return r2 > 0 ? std::sqrt(d2 / r2) : 0.0; }
// An all-dark reference says nothing of the DOM's error: NaN, never sharp.
double ErrorSum::relative_stderr() const {
  return r2 > 0 ? std::sqrt(s2 / r2) : std::numeric_limits<double>::quiet_NaN();
}

bool load_cache(const std::string& path, Reference& r) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  auto& f = r.frame;
  get(in, f.width), get(in, f.height), get(in, f.bands), get(in, f.paths_per_pixel), get(in, f.seconds);
  get(in, r.lattice_pixels), get(in, r.probe_seconds);
  get_vector(in, f.band_index), get_vector(in, f.pixels), get_vector(in, f.radiance), get_vector(in, f.stderr_);
  get_vector(in, f.object), get_vector(in, r.seabed_e), get_vector(in, r.seabed_se);
  get_vector(in, r.probe_e), get_vector(in, r.probe_se);
  return bool(in);
}

void save_cache(const std::string& path, const Reference& r) {
  std::ofstream out(path, std::ios::binary);
  const auto& f = r.frame;
  put(out, f.width), put(out, f.height), put(out, f.bands), put(out, f.paths_per_pixel), put(out, f.seconds);
  put(out, r.lattice_pixels), put(out, r.probe_seconds);
  put_vector(out, f.band_index), put_vector(out, f.pixels), put_vector(out, f.radiance), put_vector(out, f.stderr_);
  put_vector(out, f.object), put_vector(out, r.seabed_e), put_vector(out, r.seabed_se);
  put_vector(out, r.probe_e), put_vector(out, r.probe_se);
}

bool load_points_cache(const std::string& path, Reference& r) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  get(in, r.probe_seconds);
  get_vector(in, r.seabed_e), get_vector(in, r.seabed_se), get_vector(in, r.probe_e), get_vector(in, r.probe_se);
  return bool(in);
}

void save_points_cache(const std::string& path, const Reference& r) {
  std::ofstream out(path, std::ios::binary);
  put(out, r.probe_seconds);
  put_vector(out, r.seabed_e), put_vector(out, r.seabed_se), put_vector(out, r.probe_e), put_vector(out, r.probe_se);
}

std::vector<std::array<int, 2>> reference_pixels(const View& view, const scene::ObjectSet& objects, int cable,
                                                 int step, int& lattice_pixels) {
  const int w = view.camera.intrinsics().width, h = view.camera.intrinsics().height;
  std::vector<std::array<int, 2>> pixels;
  for (int y = step / 2; y < h; y += step)
    for (int x = step / 2; x < w; x += step) pixels.push_back({x, y});
  lattice_pixels = static_cast<int>(pixels.size());
  if (cable < 0) return pixels;
  const Eigen::Matrix3d wv = view.pose.world_from_vehicle.toRotationMatrix();
  const Eigen::Matrix3d wc = wv * render::vehicle_from_camera(view.mount);
  const Eigen::Vector3d origin = view.pose.position + wv * view.mount.offset;
  for (int y = 4; y < h; y += 8)
    for (int x = 4; x < w; x += 8) {
      const auto hit = objects.intersect(origin, wc * view.camera.ray(x + 0.5, y + 0.5), 1e-9, 1e3);
      if (hit && int(hit->object) == cable) pixels.push_back({x, y});
    }
  return pixels;
}

Eigen::Vector3d clear_seabed_point(const scene::ObjectSet& objects, double x, double y, double z0) {
  Eigen::Vector3d p(x, y, z0 + 0.02);
  for (int attempt = 0; attempt < 16; ++attempt) {
    bool clear = true;
    for (int i = -1; i <= 1 && clear; ++i)
      for (int j = -1; j <= 1 && clear; ++j)
        for (int k = 0; k <= 1 && clear; ++k) {
          if (!i && !j && !k) continue;
          const Eigen::Vector3d d = Eigen::Vector3d(i, j, k).normalized();
          clear = !objects.intersect(p, d, 0.0, 0.15).has_value();
        }
    if (clear) return p;
    p.y() += 0.1;
  }
  return p;
}

reference::ReferenceFrame budgeted_reference_frame(const scene::SceneDesc& scene, const View& view,
                                                   reference::FrameOptions fo, double budget) {
  const std::uint64_t seed = fo.seed;
  fo.seed = 99;
  fo.paths_per_pixel = 1;
  reference::reference_frame(scene, view.pose, view.camera, view.mount, fo);  // first touches
  fo.paths_per_pixel = 4;
  const double t4 = reference::reference_frame(scene, view.pose, view.camera, view.mount, fo).seconds;
  fo.paths_per_pixel = 20;
  const double t20 = reference::reference_frame(scene, view.pose, view.camera, view.mount, fo).seconds;
  // Less the set-up, which both pilots pay.
  const double per_path = std::max(1e-6 * budget, (t20 - t4) / 16.0);
  long long n = 16;
  while (t4 + per_path * double(2 * n) <= budget && n < (1 << 24)) n *= 2;
  fo.paths_per_pixel = int(n);
  fo.seed = seed;
  return reference::reference_frame(scene, view.pose, view.camera, view.mount, fo);
}

render::RenderOptions murk_render_options(scene::Quality quality, const render::PeakBlur& blur) {
  const render::RenderQuality q = render::render_quality(quality);
  render::RenderOptions options;
  options.lattice_across = q.lattice_across;
  options.surface_step = q.surface_step;
  options.peak_blur = q.peak_blur ? &blur : nullptr;
  return options;
}

std::vector<double> rebin(const spectral::Wavelengths& from, const std::vector<double>& v,
                          const spectral::Wavelengths& to) {
  std::vector<double> out(static_cast<std::size_t>(to.size()));
  for (int k = 0; k < to.size(); ++k) {
    const double x = to[k];
    int i = 0;
    while (i + 2 < from.size() && from[i + 1] < x) ++i;
    const double d0 = v[std::size_t(i)] / from.width(i);
    double d = d0;
    if (from.size() > 1) {
      const double d1 = v[std::size_t(i + 1)] / from.width(i + 1);
      const double f = std::clamp((x - from[i]) / (from[i + 1] - from[i]), 0.0, 1.0);
      d = d0 + f * (d1 - d0);
    }
    out[std::size_t(k)] = d * to.width(k);
  }
  return out;
}

Errors compare(const Reference& ref, const spectral::Wavelengths& ref_wl, const DomValues& values,
               const spectral::Wavelengths& dom_wl, int cable) {
  Errors e;
  const render::BandFrame& dom = values.frame;
  const auto& f = ref.frame;
  const std::size_t nb = std::size_t(f.bands);
  ErrorSum frame;
  double bias_dom = 0.0, bias_ref = 0.0;
  double cable_sum[2] = {0, 0}, bed_sum[2] = {0, 0}, cable_var = 0, bed_var = 0;
  int cable_n = 0, bed_n = 0;
  std::vector<double> l(static_cast<std::size_t>(dom.bands));
  for (std::size_t i = 0; i < f.pixels.size(); ++i) {
    const std::size_t px = std::size_t(f.pixels[i][1]) * std::size_t(dom.width) + std::size_t(f.pixels[i][0]);
    for (std::size_t k = 0; k < l.size(); ++k) l[k] = dom.radiance[px * l.size() + k];
    const auto lr = on_reference_bands(dom_wl, l, ref_wl, f.band_index);
    double sd = 0, sr = 0, sv = 0;
    for (std::size_t k = 0; k < nb; ++k) {
      const double r = f.radiance[i * nb + k], se = f.stderr_[i * nb + k];
      if (int(i) < ref.lattice_pixels) {
        frame.add(lr[k], r, se);
        bias_dom += lr[k];
        bias_ref += r;
      }
      sd += lr[k];
      sr += r;
      sv += se * se;
    }
    if (f.object[i] == cable) {
      cable_sum[0] += sd, cable_sum[1] += sr, cable_var += sv, ++cable_n;
    } else if (f.object[i] < 0 && int(i) < ref.lattice_pixels) {
      bed_sum[0] += sd, bed_sum[1] += sr, bed_var += sv, ++bed_n;
    }
  }
  e.frame = frame.corrected();
  e.frame_raw = frame.raw();
  if (f.pixels.empty()) e.frame = e.frame_raw = e.contrast = std::numeric_limits<double>::quiet_NaN();
  e.frame_bias = bias_ref > 0 ? bias_dom / bias_ref - 1.0 : 0.0;
  // Cable-to-seabed contrast (band sums): 1 - L_cable / L_seabed, what a tracker sees.
  if (cable_n > 0 && bed_n > 0) {
    const double c_dom = 1.0 - (cable_sum[0] / cable_n) / (bed_sum[0] / bed_n);
    const double lc = cable_sum[1] / cable_n, lb = bed_sum[1] / bed_n;
    const double c_ref = 1.0 - lc / lb;
    e.contrast_ref = c_ref;
    e.contrast = std::abs(c_dom - c_ref) / std::abs(c_ref);
    // The reference contrast's own standard error (first order), relative to it.
    const double se_c = (lc / lb) * std::sqrt(cable_var / (cable_n * cable_n) / (lc * lc) +
                                              bed_var / (bed_n * bed_n) / (lb * lb));
    e.contrast_se = se_c / std::abs(c_ref);
  }
  const ErrorSum bed = point_errors(values.seabed, ref.seabed_e, ref.seabed_se, ref.seabed_points.size(), 1,
                                    dom_wl, ref_wl);
  e.seabed = bed.corrected();
  e.seabed_raw = bed.raw();
  e.seabed_se = bed.relative_stderr();
  if (ref.probe_points.empty()) {
    e.probe = e.probe_raw = std::numeric_limits<double>::quiet_NaN();
  } else {
    const ErrorSum probe = point_errors(values.probe, ref.probe_e, ref.probe_se, ref.probe_points.size(), 2,
                                        dom_wl, ref_wl);
    e.probe = probe.corrected();
    e.probe_raw = probe.raw();
    e.probe_se = probe.relative_stderr();
  }
  return e;
}

}  // namespace murk::bench
