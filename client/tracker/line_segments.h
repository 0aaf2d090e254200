#pragma once
// Straight edge segments of the working image: the line segment detector
// (LSD, von Gioi et al. 2012, IPOL; OpenCV's implementation), which grows
// regions of aligned gradient and keeps those unlikely to arise by chance,
// then collinear fragments of one edge merged. Each segment carries its mean
// intensity gradient, which tells the two sides of a band apart.
// Coordinates are murk pixel coordinates (centres at i + 0.5) of the
// undistorted image.

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "murk/client/tracker/image_preprocess.h"
#include "murk/client/tracker/tracker_params.h"

namespace murk::tracker {

struct Segment {
  cv::Point2d a, b;
  cv::Point2d gradient;  // mean intensity gradient along the segment (grey levels per pixel)

  double length() const { return cv::norm(b - a); }
  cv::Point2d direction() const { return (b - a) / std::max(length(), 1e-12); }
};

class SegmentFinder {
 public:
  explicit SegmentFinder(const SegmentParams& p);
  // Segments of at least p.min_length, longest first, at most p.max_segments;
  // with a region of interest (CV_8U, 255 = search), only those whose middle lies in it.
  std::vector<Segment> find(const WorkingImage& w, const cv::Mat& roi = cv::Mat());

 private:
  SegmentParams p_;
  cv::Ptr<cv::LineSegmentDetector> lsd_;
};

// Collinear fragments of one edge joined (exposed for tests).
std::vector<Segment> merge_collinear(std::vector<Segment> s, double max_angle_rad, double max_distance, double max_gap);

}  // namespace murk::tracker
