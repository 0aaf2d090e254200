// The tracker's lens model is OpenCV's, in murk's pixel convention (centres
// at i + 0.5): points distort as cv::projectPoints does, undistort back, and
// the undistorted image puts a feature where undistort_pixels says.
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "murk/client/tracker/camera_intrinsics.h"

using namespace murk::tracker;

namespace {
CameraIntrinsics lens() {
  CameraIntrinsics k;
  k.width = 320;
  k.height = 240;
  k.fx = 228.5;
  k.fy = 230.0;
  k.cx = 161.0;
  k.cy = 119.5;
  k.distortion = {-0.22, 0.05, 0.0015, -0.001, -0.005};
  return k;
}
}  // namespace

TEST(CameraIntrinsics, DistortsAsOpenCvProjects) {
  const CameraIntrinsics k = lens();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  std::vector<cv::Point3d> rays;
  std::vector<cv::Point2d> pinhole;
  for (int i = 0; i < 100; ++i) {
    const cv::Point3d r(u(rng), u(rng) * 0.75, 1.0);
    rays.push_back(r);
    pinhole.emplace_back(k.cx + k.fx * r.x, k.cy + k.fy * r.y);
  }
  std::vector<cv::Point2d> projected;
  const cv::Matx33d K(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  cv::projectPoints(rays, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, k.opencv_distortion(), projected);
  const auto ours = distort_pixels(k, pinhole);
  for (std::size_t i = 0; i < ours.size(); ++i) {
    EXPECT_NEAR(ours[i].x, projected[i].x, 1e-9) << "point " << i;
    EXPECT_NEAR(ours[i].y, projected[i].y, 1e-9) << "point " << i;
  }
  const auto back = undistort_pixels(k, ours);
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_NEAR(back[i].x, pinhole[i].x, 1e-6) << "point " << i;
    EXPECT_NEAR(back[i].y, pinhole[i].y, 1e-6) << "point " << i;
  }
}

TEST(CameraIntrinsics, UndistortedImageShowsFeaturesWhereTheMappingSays) {
  // A bright dot at a distorted position lands, after the remap, at its
  // undistorted coordinate (in murk coordinates: array index + 0.5).
  const CameraIntrinsics k = lens();
  for (const cv::Point2d dot : {cv::Point2d(40.5, 30.5), cv::Point2d(280.0, 200.25), cv::Point2d(161.0, 60.0)}) {
    // A Gaussian blob (sigma 1.5 px) centred on the dot in murk coordinates.
    cv::Mat img(k.height, k.width, CV_32F);
    for (int y = 0; y < k.height; ++y)
      for (int x = 0; x < k.width; ++x)
        img.at<float>(y, x) = float(std::exp(-(std::pow(x + 0.5 - dot.x, 2) + std::pow(y + 0.5 - dot.y, 2)) / 4.5));
    Undistorter u;
    const cv::Mat und = u.apply(img, k);
    const cv::Moments m = cv::moments(und);
    const cv::Point2d centroid(m.m10 / m.m00 + 0.5, m.m01 / m.m00 + 0.5);
    const cv::Point2d expected = undistort_pixels(k, {dot})[0];
    EXPECT_NEAR(centroid.x, expected.x, 0.15) << "dot at " << dot;
    EXPECT_NEAR(centroid.y, expected.y, 0.15) << "dot at " << dot;
  }
}

TEST(CameraIntrinsics, ValidMaskExcludesWhatTheFrameDoesNotSee) {
  CameraIntrinsics k = lens();
  k.distortion = {0.2, 0, 0, 0, 0};  // pincushion: the undistorted corners lie outside the frame
  Undistorter u;
  u.apply(cv::Mat::zeros(k.height, k.width, CV_8U), k);
  const cv::Mat& valid = u.valid_mask();
  EXPECT_EQ(valid.at<std::uint8_t>(120, 160), 255);
  EXPECT_EQ(valid.at<std::uint8_t>(0, 0), 0);
  EXPECT_EQ(valid.at<std::uint8_t>(239, 319), 0);
  EXPECT_THROW(u.apply(cv::Mat::zeros(10, 10, CV_8U), k), std::invalid_argument);
}
