#pragma once
// A frame's camera intrinsics as murk's ground truth states them, and the
// undistortion the tracker works in.
//
// Pixel coordinates follow murk's truth: the pixel in column i spans [i, i+1)
// and its centre is at i + 0.5. OpenCV's arrays put pixel centres at integer
// coordinates, so an OpenCV array coordinate is a murk coordinate minus 0.5;
// the functions here do that shift, callers never do.

#include <array>
#include <opencv2/core.hpp>
#include <vector>

namespace murk::tracker {

struct CameraIntrinsics {
  int width = 0, height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  std::array<double, 5> distortion{};  // k1, k2, p1, p2, k3 (OpenCV's order)

  bool operator==(const CameraIntrinsics&) const = default;
  bool distorted() const;
  // The camera matrix in OpenCV array coordinates (principal point shifted by -0.5).
  cv::Matx33d opencv_camera_matrix() const;
  cv::Vec<double, 5> opencv_distortion() const;
};

// Undistorted pixel coordinates keep the same camera matrix: a point's
// undistorted coordinate is where an ideal pinhole camera with (fx, fy, cx, cy)
// would see it. Both take and return murk pixel coordinates.
std::vector<cv::Point2d> distort_pixels(const CameraIntrinsics& k, const std::vector<cv::Point2d>& undistorted);
std::vector<cv::Point2d> undistort_pixels(const CameraIntrinsics& k, const std::vector<cv::Point2d>& distorted);

// Remaps frames to undistorted pixels, keeping the maps while the intrinsics
// stay the same (they do along a sequence).
class Undistorter {
 public:
  // image: any type cv::remap takes. Returns the image unchanged when the lens has no distortion.
  cv::Mat apply(const cv::Mat& image, const CameraIntrinsics& k);
  // 255 where the undistorted image has data from inside the original frame
  // (for the intrinsics of the last apply()), shrunk by `margin` pixels.
  const cv::Mat& valid_mask() const { return valid_; }
  void set_margin(int margin) { margin_ = margin; }

 private:
  void build(const CameraIntrinsics& k);
  CameraIntrinsics k_;
  bool built_ = false;
  int margin_ = 2;
  cv::Mat map_x_, map_y_, valid_;
};

}  // namespace murk::tracker
