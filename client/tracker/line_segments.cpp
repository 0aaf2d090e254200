#include "murk/client/tracker/line_segments.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

namespace murk::tracker {

std::vector<Segment> merge_collinear(std::vector<Segment> s, double max_angle_rad, double max_distance,
                                     double max_gap) {
  std::sort(s.begin(), s.end(), [](const Segment& a, const Segment& b) { return a.length() > b.length(); });
  std::vector<Segment> out;
  for (const Segment& c : s) {
    bool merged = false;
    for (Segment& m : out) {
      const cv::Point2d d = m.direction(), n(-d.y, d.x);
      if (std::abs(d.dot(c.direction())) < std::cos(max_angle_rad)) continue;
      if (std::abs((c.a - m.a).dot(n)) > max_distance || std::abs((c.b - m.a).dot(n)) > max_distance) continue;
      if (c.gradient.dot(n) * m.gradient.dot(n) < 0) continue;  // opposite edges of a thin band
      double lo = 0, hi = m.length();
      const double ta = (c.a - m.a).dot(d), tb = (c.b - m.a).dot(d);
      const double c_lo = std::min(ta, tb), c_hi = std::max(ta, tb);
      if (c_lo > hi + max_gap || c_hi < lo - max_gap) continue;
      const double lm = m.length(), lc = c.length();
      m.gradient = (m.gradient * lm + c.gradient * lc) / (lm + lc);
      lo = std::min(lo, c_lo);
      hi = std::max(hi, c_hi);
      const cv::Point2d origin = m.a;
      m.a = origin + lo * d;
      m.b = origin + hi * d;
      merged = true;
      break;
    }
    if (!merged) out.push_back(c);
  }
  std::sort(out.begin(), out.end(), [](const Segment& a, const Segment& b) { return a.length() > b.length(); });
  return out;
}

SegmentFinder::SegmentFinder(const SegmentParams& p)
    : p_(p), lsd_(cv::createLineSegmentDetector(cv::LSD_REFINE_NONE, p.lsd_scale)) {}

std::vector<Segment> SegmentFinder::find(const WorkingImage& w, const cv::Mat& roi) {
  const double width = w.gray.cols;
  std::vector<cv::Vec4f> lines;
  lsd_->detect(w.gray, lines);
  cv::Mat dx, dy;
  cv::Sobel(w.gray, dx, CV_16S, 1, 0, 3);
  cv::Sobel(w.gray, dy, CV_16S, 0, 1, 3);
  auto inside = [&](const cv::Mat& mask, const cv::Point2d& q) {
    const int x = int(q.x), y = int(q.y);  // murk coordinate -> the pixel it lies in
    return x >= 0 && y >= 0 && x < mask.cols && y < mask.rows && mask.at<std::uint8_t>(y, x) != 0;
  };
  std::vector<Segment> segs;
  segs.reserve(lines.size());
  for (const auto& l : lines) {
    Segment s{{double(l[0]) + 0.5, double(l[1]) + 0.5}, {double(l[2]) + 0.5, double(l[3]) + 0.5}, {}};
    // Short fragments still matter: a ragged edge comes in pieces that merge below.
    if (s.length() < 0.25 * p_.min_length * width) continue;
    const cv::Point2d mid = 0.5 * (s.a + s.b);
    if (!inside(w.valid, mid) || (!roi.empty() && !inside(roi, mid))) continue;
    // Mean gradient over the segment's pixels.
    const int n = std::max(2, int(std::ceil(s.length())));
    cv::Point2d g(0, 0);
    for (int i = 0; i < n; ++i) {
      const cv::Point2d q = s.a + (s.b - s.a) * (double(i) / (n - 1));
      const int x = std::clamp(int(q.x), 0, dx.cols - 1), y = std::clamp(int(q.y), 0, dx.rows - 1);
      g += cv::Point2d(dx.at<std::int16_t>(y, x), dy.at<std::int16_t>(y, x));
    }
    s.gradient = g / (4.0 * n);  // Sobel's factor 4: grey levels per pixel
    segs.push_back(s);
  }
  segs = merge_collinear(std::move(segs), p_.merge_angle_deg * std::numbers::pi / 180.0,
                         std::max(1.0, p_.merge_distance * width), p_.merge_gap * width);
  std::erase_if(segs, [&](const Segment& s) { return s.length() < p_.min_length * width; });
  if (int(segs.size()) > p_.max_segments) segs.resize(std::size_t(p_.max_segments));
  return segs;
}

}  // namespace murk::tracker
