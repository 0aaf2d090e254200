#include "murk/client/tracker/cable_tracker.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "murk/client/tracker/line_segments.h"

namespace murk::tracker {

CableTracker::CableTracker(const TrackerParams& p) : p_(p), preprocessor_(p.preprocess), segments_(p.segments) {}

void CableTracker::reset() {
  filter_.reset();
  last_confidence_ = 0.0;
  last_bend_ = 0.0;
}

cv::Mat CableTracker::region_of_interest(const CameraIntrinsics& k) const {
  // A band around the predicted centreline: the margin, three standard
  // deviations of the offset and of the angle (over half the frame
  // diagonal), and half the widest cable.
  const double w = k.width, half_diagonal = 0.5 * std::hypot(k.width, k.height);
  const double half = p_.track.roi_margin * w + 3.0 * filter_->offset_sigma() +
                      3.0 * filter_->angle_sigma() * half_diagonal + 0.5 * p_.cable.max_width * w;
  const CableLine l = filter_->line();
  cv::Mat roi = cv::Mat::zeros(k.height, k.width, CV_8U);
  if (const auto span = l.clip(-w, -w, 2 * w, k.height + w)) {
    const cv::Point2d a = l.at(span->first) - cv::Point2d(0.5, 0.5), b = l.at(span->second) - cv::Point2d(0.5, 0.5);
    const int thickness = std::clamp(int(std::ceil(2 * half)), 1, 32767);
    cv::line(roi, cv::Point(int(std::lround(a.x)), int(std::lround(a.y))),
             cv::Point(int(std::lround(b.x)), int(std::lround(b.y))), cv::Scalar(255), thickness);
  }
  return roi;
}

std::vector<cv::Point2d> CableTracker::distorted_centreline(const CableCurve& c, const CameraIntrinsics& k) {
  const CableLine& l = c.line;
  if (!(bounds_for_ == k)) {
    std::vector<cv::Point2d> border;
    for (int i = 0; i <= 20; ++i) {
      const double u = k.width * i / 20.0, v = k.height * i / 20.0;
      border.insert(border.end(), {{u, 0.0}, {u, double(k.height)}, {0.0, v}, {double(k.width), v}});
    }
    const auto und = undistort_pixels(k, border);
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (const auto& p : und) {
      x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
    }
    bounds_ = cv::Rect2d(x0, y0, x1 - x0, y1 - y0);
    bounds_for_ = k;
  }
  const auto span = l.clip(bounds_.x, bounds_.y, bounds_.x + bounds_.width, bounds_.y + bounds_.height);
  if (!span) return {};
  const int n = p_.track.polyline_points;
  const auto dense = distort_pixels(k, c.sample(span->first, span->second, 8 * n));
  int first = -1, last = -1;
  for (int i = 0; i < int(dense.size()); ++i) {
    const auto& p = dense[std::size_t(i)];
    if (p.x >= 0 && p.y >= 0 && p.x <= k.width && p.y <= k.height) {
      if (first < 0) first = i;
      last = i;
    }
  }
  if (first < 0 || last == first) return {};
  // n points evenly over the part inside the frame, distorted.
  const double t0 = span->first + (span->second - span->first) * first / (8.0 * n - 1);
  const double t1 = span->first + (span->second - span->first) * last / (8.0 * n - 1);
  return distort_pixels(k, c.sample(t0, t1, n));
}

Detection CableTracker::process(const cv::Mat& image, const CameraIntrinsics& k, double t) {
  const WorkingImage w = preprocessor_.run(image, k);
  const cv::Point2d origin(k.cx, k.cy);
  if (filter_ && t < filter_->time()) reset();  // time went backwards: a new sequence
  if (filter_) filter_->predict(t);

  const cv::Mat roi = filter_ ? region_of_interest(k) : cv::Mat();
  auto search = [&](const cv::Mat& area) {
    return find_hypotheses(segments_.find(w, area), w, origin, p_.cable);
  };
  auto stands_out = [&](const CableHypothesis& h) {
    return h.evidence.contrast >= p_.cable.min_contrast || (p_.cable.min_weber > 0 && h.evidence.weber >= p_.cable.min_weber);
  };
  std::optional<CableHypothesis> measured;
  if (filter_) {
    for (const auto& h : search(roi)) {
      if (h.evidence.support < p_.cable.track_support || !stands_out(h)) continue;
      if (filter_->distance2(h.line) > p_.track.gate) continue;
      measured = h;  // best score first
      break;
    }
    if (!measured && t - last_measured_t_ > p_.track.max_coast_s) reset();
  }
  if (!filter_) {
    for (const auto& h : search(cv::Mat())) {
      if (h.evidence.support < p_.cable.acquire_support || !stands_out(h)) continue;
      measured = h;
      break;
    }
    if (measured) filter_.emplace(p_.track, double(k.width)), filter_->start(measured->line, t);
  }

  Detection d;
  if (!filter_) return d;
  if (measured) {
    filter_->correct(measured->line);
    last_measured_t_ = t;
    d.detected = true;
    d.width_px = measured->width;
    d.support = measured->evidence.support;
    d.contrast = measured->evidence.contrast;
    d.confidence = d.support * (1.0 - std::exp(-d.contrast / p_.cable.min_contrast));
    last_confidence_ = d.confidence;
    // The bend is along its line's normal; the filter may hold the same line
    // the other way round (theta + pi, normal reversed).
    last_bend_ = measured->line.normal().dot(filter_->line().normal()) < 0 ? -measured->bend : measured->bend;
  } else {
    d.held = true;
    d.confidence = last_confidence_ * std::exp(-(t - last_measured_t_) / std::max(p_.track.max_coast_s, 1e-6));
  }
  d.curve = CableCurve{filter_->line(), last_bend_};
  d.centreline = distorted_centreline(d.curve, k);
  return d;
}

}  // namespace murk::tracker
