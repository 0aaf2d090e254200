#include "synthetic_frames.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

namespace murk::synthetic {

tracker::CameraIntrinsics intrinsics_of(const SceneLook& s) {
  tracker::CameraIntrinsics k;
  k.width = s.width;
  k.height = s.height;
  k.fx = k.fy = 0.5 * s.width / std::tan(0.5 * s.fov_deg * std::numbers::pi / 180.0);
  k.cx = 0.5 * s.width;
  k.cy = 0.5 * s.height;
  k.distortion = s.distortion;
  return k;
}

std::vector<cv::Point2d> truth_centreline(const tracker::CameraIntrinsics& k, const tracker::CableCurve& curve) {
  const tracker::CableLine& line = curve.line;
  // Sample generously in undistorted pixels, keep what lands in the frame.
  const double reach = 2.0 * (k.width + k.height);
  const auto span = line.clip(k.cx - reach, k.cy - reach, k.cx + reach, k.cy + reach);
  if (!span) return {};
  std::vector<cv::Point2d> run;
  const auto und = curve.sample(span->first, span->second, 4000);
  const auto dense = tracker::distort_pixels(k, und);
  for (std::size_t i = 0; i < dense.size(); ++i) {
    const auto& p = dense[i];
    // Far outside the frame a strongly distorted lens folds back; keep to the
    // undistorted region the frame can see.
    if (std::abs(und[i].x - k.cx) > k.width || std::abs(und[i].y - k.cy) > k.height) continue;
    if (p.x >= 0 && p.y >= 0 && p.x < k.width && p.y < k.height) run.push_back(p);
  }
  // Thin to every 10th point, keeping the ends (murk's truth is a coarse polyline too).
  std::vector<cv::Point2d> thin;
  for (std::size_t i = 0; i < run.size(); i += 10) thin.push_back(run[i]);
  if (!run.empty() && !(thin.back() == run.back())) thin.push_back(run.back());
  return thin;
}

SyntheticFrame draw_frame(const SceneLook& s, const std::optional<CableLook>& cable, int index, double t) {
  const tracker::CameraIntrinsics k = intrinsics_of(s);
  std::vector<cv::Point2d> pixels;
  pixels.reserve(std::size_t(s.width) * s.height);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) pixels.emplace_back(x + 0.5, y + 0.5);
  const auto und = tracker::undistort_pixels(k, pixels);
  cv::Mat img(s.height, s.width, CV_32FC3);
  const double half_diag = 0.5 * std::hypot(s.width, s.height);
  const cv::Point2d ripple_dir(std::cos(s.ripple_direction), std::sin(s.ripple_direction));
  const double ripple_k = 2 * std::numbers::pi / (s.ripple_wavelength * s.width);
  // Blue-green water: red absorbed, green strongest (B, G, R).
  const cv::Vec3f tint(0.75f, 1.0f, 0.3f);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const cv::Point2d u = und[std::size_t(y) * s.width + x];
      const double r = std::hypot(x + 0.5 - k.cx, y + 0.5 - k.cy) / half_diag;
      const double c4 = std::pow(std::cos(std::atan(0.9 * r)), 4);
      double v = s.brightness * ((1 - s.vignetting) + s.vignetting * c4);
      v *= 1.0 + s.ripple_amplitude * std::sin(ripple_k * u.dot(ripple_dir) + 0.3 * std::sin(0.02 * u.y));
      if (cable) {
        // Distance to the bent centreline: the offset from the curve along
        // the line's normal, foreshortened by the curve's slope.
        const double t_along = cable->line.along(u), slope = 2.0 * cable->bend * t_along;
        const double d = std::abs(cable->line.signed_distance(u) - cable->bend * t_along * t_along) / std::sqrt(1 + slope * slope);
        const double cover = std::clamp(0.5 * cable->width_px - d + 0.5, 0.0, 1.0);  // 1 px anti-aliasing
        v *= 1.0 - cable->contrast * cover;
      }
      img.at<cv::Vec3f>(y, x) = tint * float(v * 255.0);
    }
  cv::RNG rng(s.seed * 7919 + std::uint64_t(index));
  cv::Mat noise(img.size(), CV_32FC3);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, s.noise);
  img += noise;
  SyntheticFrame f;
  img.convertTo(f.image, CV_8UC3);
  f.truth.index = index;
  f.truth.t = t;
  f.truth.intrinsics = k;
  if (cable) {
    auto run = truth_centreline(k, {cable->line, cable->bend});
    if (run.size() >= 2) f.truth.centreline.push_back(std::move(run));
  }
  f.truth.cable_visible = !f.truth.centreline.empty();
  return f;
}

}  // namespace murk::synthetic
