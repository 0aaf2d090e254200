#include "murk/client/tracker/track_filter.h"

#include <cmath>
#include <numbers>

namespace murk::tracker {

namespace {
constexpr double deg = std::numbers::pi / 180.0;
}

TrackFilter::TrackFilter(const TrackParams& p, double image_width)
    : kf_(4, 2, 0, CV_64F),
      offset_accel_(p.offset_accel * image_width),
      angle_accel_(p.angle_accel_deg * deg),
      offset_rate0_(p.initial_offset_rate * image_width),
      angle_rate0_(p.initial_angle_rate_deg * deg) {
  kf_.measurementMatrix = (cv::Mat_<double>(2, 4) << 1, 0, 0, 0, 0, 1, 0, 0);
  const double r = p.offset_noise * image_width, a = p.angle_noise_deg * deg;
  kf_.measurementNoiseCov = (cv::Mat_<double>(2, 2) << r * r, 0, 0, a * a);
}

void TrackFilter::start(const CableLine& m, double t) {
  origin_ = m.origin;
  t_ = t;
  kf_.statePost = (cv::Mat_<double>(4, 1) << m.rho, m.theta, 0.0, 0.0);
  const double r2 = kf_.measurementNoiseCov.at<double>(0, 0), a2 = kf_.measurementNoiseCov.at<double>(1, 1);
  kf_.errorCovPost = cv::Mat::diag((cv::Mat_<double>(4, 1) << r2, a2, offset_rate0_ * offset_rate0_,
                                    angle_rate0_ * angle_rate0_));
  kf_.statePre = kf_.statePost.clone();
  kf_.errorCovPre = kf_.errorCovPost.clone();
}

void TrackFilter::predict(double t) {
  const double dt = t - t_;
  if (dt <= 0) return;
  kf_.transitionMatrix = (cv::Mat_<double>(4, 4) << 1, 0, dt, 0, 0, 1, 0, dt, 0, 0, 1, 0, 0, 0, 0, 1);
  // Piecewise-constant white acceleration over the step.
  const double q11 = dt * dt * dt * dt / 4, q12 = dt * dt * dt / 2, q22 = dt * dt;
  const double so = offset_accel_ * offset_accel_, sa = angle_accel_ * angle_accel_;
  kf_.processNoiseCov = (cv::Mat_<double>(4, 4) << q11 * so, 0, q12 * so, 0,  //
                         0, q11 * sa, 0, q12 * sa,                             //
                         q12 * so, 0, q22 * so, 0,                             //
                         0, q12 * sa, 0, q22 * sa);
  kf_.predict();  // also copies the prediction into statePost / errorCovPost (a frame without measurement)
  t_ = t;
}

double TrackFilter::distance2(const CableLine& measured) const {
  const CableLine m = measured.wrapped_near(kf_.statePre.at<double>(1));
  const cv::Mat y = (cv::Mat_<double>(2, 1) << m.rho - kf_.statePre.at<double>(0), m.theta - kf_.statePre.at<double>(1));
  const cv::Mat s = kf_.measurementMatrix * kf_.errorCovPre * kf_.measurementMatrix.t() + kf_.measurementNoiseCov;
  return cv::Mat(y.t() * s.inv() * y).at<double>(0);
}

void TrackFilter::correct(const CableLine& measured) {
  const CableLine m = measured.wrapped_near(kf_.statePre.at<double>(1));
  kf_.correct((cv::Mat_<double>(2, 1) << m.rho, m.theta));
  // Later predictions start from the corrected state.
  kf_.statePost.copyTo(kf_.statePre);
  kf_.errorCovPost.copyTo(kf_.errorCovPre);
}

CableLine TrackFilter::line() const {
  return CableLine{origin_, kf_.statePost.at<double>(0), kf_.statePost.at<double>(1)};
}

double TrackFilter::offset_sigma() const { return std::sqrt(kf_.errorCovPost.at<double>(0, 0)); }
double TrackFilter::angle_sigma() const { return std::sqrt(kf_.errorCovPost.at<double>(1, 1)); }

}  // namespace murk::tracker
