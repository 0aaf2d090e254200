#include "murk/client/evaluation/frame_match.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace murk::evaluation {

namespace {

// The point of a polyline at axis coordinate s (the first segment spanning it).
std::optional<cv::Point2d> at_axis(const std::vector<cv::Point2d>& line, const cv::Point2d& o, const cv::Point2d& a,
                                   double s) {
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const double s0 = (line[i] - o).dot(a), s1 = (line[i + 1] - o).dot(a);
    if (s < std::min(s0, s1) || s > std::max(s0, s1)) continue;
    if (s1 == s0) return line[i];
    return line[i] + (line[i + 1] - line[i]) * ((s - s0) / (s1 - s0));
  }
  return std::nullopt;
}

double distance_to_segment(const cv::Point2d& p, const cv::Point2d& a, const cv::Point2d& b) {
  const cv::Point2d ab = b - a;
  const double len2 = ab.dot(ab);
  const double u = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return cv::norm(p - (a + u * ab));
}

double distance_to_runs(const cv::Point2d& p, const std::vector<std::vector<cv::Point2d>>& runs) {
  double best = 1e300;
  for (const auto& r : runs) {
    if (r.size() == 1) best = std::min(best, cv::norm(p - r[0]));
    for (std::size_t i = 0; i + 1 < r.size(); ++i) best = std::min(best, distance_to_segment(p, r[i], r[i + 1]));
  }
  return best;
}

}  // namespace

FrameMatch match_undistorted(const std::vector<std::vector<cv::Point2d>>& truth,
                             const std::vector<cv::Point2d>& detection, double image_width, const MatchTolerance& tol) {
  FrameMatch m;
  std::vector<cv::Point2d> all;
  for (const auto& r : truth) all.insert(all.end(), r.begin(), r.end());
  if (all.empty()) return m;  // absent
  // Principal axis of the truth's points.
  cv::Point2d o(0, 0);
  for (const auto& p : all) o += p;
  o /= double(all.size());
  double sxx = 0, sxy = 0, syy = 0;
  for (const auto& p : all) {
    const cv::Point2d d = p - o;
    sxx += d.x * d.x, sxy += d.x * d.y, syy += d.y * d.y;
  }
  const double phi = 0.5 * std::atan2(2 * sxy, sxx - syy);
  const cv::Point2d a(std::cos(phi), std::sin(phi));
  double s_min = 1e300, s_max = -1e300;
  for (const auto& p : all) s_min = std::min(s_min, (p - o).dot(a)), s_max = std::max(s_max, (p - o).dot(a));
  m.truth = s_max - s_min < tol.min_visible_fraction * image_width ? TruthKind::marginal : TruthKind::visible;
  if (detection.size() < 2) return m;

  // Uniform samples over the truth's extent along the axis.
  constexpr int samples = 256;
  int covered = 0;
  std::vector<cv::Point2d> det_points, truth_points;
  for (int i = 0; i < samples; ++i) {
    const double s = s_min + (s_max - s_min) * (i + 0.5) / samples;
    std::optional<cv::Point2d> t;
    for (const auto& r : truth)
      if ((t = at_axis(r, o, a, s))) break;
    if (!t) continue;  // between runs
    ++covered;
    if (const auto d = at_axis(detection, o, a, s)) {
      det_points.push_back(*d);
      truth_points.push_back(*t);
    }
  }
  if (covered == 0 || det_points.size() < 2) return m;
  m.overlaps = true;
  m.overlap = double(det_points.size()) / covered;
  double sum = 0;
  for (const auto& p : det_points) sum += distance_to_runs(p, truth);
  m.offset_px = sum / double(det_points.size());
  const cv::Point2d dc = det_points.back() - det_points.front(), tc = truth_points.back() - truth_points.front();
  const double cosine = std::abs(dc.dot(tc)) / std::max(cv::norm(dc) * cv::norm(tc), 1e-300);
  m.angle_deg = std::acos(std::min(1.0, cosine)) * 180.0 / std::numbers::pi;
  m.correct = m.truth == TruthKind::visible && m.overlap >= tol.min_overlap &&
              m.offset_px <= tol.offset_fraction * image_width && m.angle_deg <= tol.angle_deg;
  return m;
}

FrameMatch match_runs(const FrameTruth& truth, const std::vector<std::vector<cv::Point2d>>& runs_distorted,
                      const std::vector<cv::Point2d>& detection_distorted, const MatchTolerance& tol) {
  std::vector<std::vector<cv::Point2d>> runs;
  for (const auto& r : runs_distorted) runs.push_back(tracker::undistort_pixels(truth.intrinsics, r));
  return match_undistorted(runs, tracker::undistort_pixels(truth.intrinsics, detection_distorted),
                           truth.intrinsics.width, tol);
}

FrameMatch match_frame(const FrameTruth& truth, const std::vector<cv::Point2d>& detection_distorted,
                       const MatchTolerance& tol) {
  return match_runs(truth, truth.centreline, detection_distorted, tol);
}

OtherMatch match_others(const FrameTruth& truth, const FrameMatch& followed,
                        const std::vector<cv::Point2d>& detection, const MatchTolerance& tol) {
  OtherMatch out;
  for (const auto& c : truth.cables) {
    if (c.label == truth.followed_label) continue;
    std::vector<std::vector<cv::Point2d>> seen;
    for (const auto& r : c.runs)
      if (r.seen) seen.push_back(r.points);
    if (seen.empty()) continue;
    const FrameMatch m = match_runs(truth, seen, detection, tol);
    if (m.truth != TruthKind::visible) continue;
    out.other_cable_visible = true;
    // A confusion: this cable's line, not the followed one's.
    if (out.confused_with.empty() && m.correct && !followed.correct)
      out.confused_with = c.id.empty() ? "label " + std::to_string(c.label) : c.id;
  }
  const CableTruth* f = truth.followed();
  if (f && followed.truth == TruthKind::absent) {
    std::vector<std::vector<cv::Point2d>> buried;
    for (const auto& r : f->runs)
      if (r.cover == CableCover::buried) buried.push_back(r.points);
    const FrameMatch m = match_runs(truth, buried, detection, tol);
    out.burial = m.truth == TruthKind::visible;
    out.on_buried_line = out.burial && m.correct;
  }
  return out;
}

}  // namespace murk::evaluation
