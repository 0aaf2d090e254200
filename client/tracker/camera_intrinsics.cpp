#include "murk/client/tracker/camera_intrinsics.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace murk::tracker {

bool CameraIntrinsics::distorted() const {
  for (double d : distortion)
    if (d != 0.0) return true;
  return false;
}

cv::Matx33d CameraIntrinsics::opencv_camera_matrix() const {
  return {fx, 0, cx - 0.5, 0, fy, cy - 0.5, 0, 0, 1};
}

cv::Vec<double, 5> CameraIntrinsics::opencv_distortion() const {
  return {distortion[0], distortion[1], distortion[2], distortion[3], distortion[4]};
}

std::vector<cv::Point2d> distort_pixels(const CameraIntrinsics& k, const std::vector<cv::Point2d>& undistorted) {
  const auto [k1, k2, p1, p2, k3] = k.distortion;
  std::vector<cv::Point2d> out;
  out.reserve(undistorted.size());
  // Brown-Conrady as in cv::projectPoints.
  for (const auto& p : undistorted) {
    const double x = (p.x - k.cx) / k.fx, y = (p.y - k.cy) / k.fy;
    const double r2 = x * x + y * y;
    const double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double xd = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x);
    const double yd = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y;
    out.emplace_back(k.cx + k.fx * xd, k.cy + k.fy * yd);
  }
  return out;
}

std::vector<cv::Point2d> undistort_pixels(const CameraIntrinsics& k, const std::vector<cv::Point2d>& distorted) {
  if (distorted.empty() || !k.distorted()) return distorted;
  const cv::Matx33d K(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  std::vector<cv::Point2d> out;
  cv::undistortPoints(distorted, out, K, k.opencv_distortion(), cv::noArray(), K,
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-10));
  return out;
}

void Undistorter::build(const CameraIntrinsics& k) {
  if (k.width <= 0 || k.height <= 0) throw std::invalid_argument("intrinsics without an image size");
  const cv::Size size(k.width, k.height);
  if (k.distorted()) {
    const cv::Matx33d K = k.opencv_camera_matrix();
    cv::initUndistortRectifyMap(K, k.opencv_distortion(), cv::noArray(), K, size, CV_32FC1, map_x_, map_y_);
    const cv::Mat ones(size, CV_8U, cv::Scalar(255));
    cv::remap(ones, valid_, map_x_, map_y_, cv::INTER_NEAREST, cv::BORDER_CONSTANT, cv::Scalar(0));
  } else {
    map_x_.release();
    map_y_.release();
    valid_ = cv::Mat(size, CV_8U, cv::Scalar(255));
  }
  // The frame's own border is an edge too; keep clear of it.
  cv::Mat border(size, CV_8U, cv::Scalar(0));
  if (k.width > 2 * margin_ && k.height > 2 * margin_)
    border(cv::Rect(margin_, margin_, k.width - 2 * margin_, k.height - 2 * margin_)).setTo(255);
  if (margin_ > 0) cv::erode(valid_, valid_, cv::getStructuringElement(cv::MORPH_RECT, {2 * margin_ + 1, 2 * margin_ + 1}));
  cv::bitwise_and(valid_, border, valid_);
  k_ = k;
  built_ = true;
}

cv::Mat Undistorter::apply(const cv::Mat& image, const CameraIntrinsics& k) {
  if (image.cols != k.width || image.rows != k.height)
    throw std::invalid_argument("image is " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                                " but the intrinsics say " + std::to_string(k.width) + "x" + std::to_string(k.height));
  if (!built_ || !(k == k_)) build(k);
  if (map_x_.empty()) return image;
  cv::Mat out;
  cv::remap(image, out, map_x_, map_y_, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return out;
}

}  // namespace murk::tracker
