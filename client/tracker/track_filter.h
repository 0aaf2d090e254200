#pragma once
// A constant-velocity Kalman filter (cv::KalmanFilter) on the centreline's
// normal-form parameters (rho, theta) and their rates. It predicts where the
// cable will be in the next frame (the region of interest and the gate) and
// carries the track through frames without a measurement.

#include <opencv2/video/tracking.hpp>

#include "murk/client/tracker/cable_line.h"
#include "murk/client/tracker/tracker_params.h"

namespace murk::tracker {

class TrackFilter {
 public:
  TrackFilter(const TrackParams& p, double image_width);

  // A new track at a first measurement, time t in seconds.
  void start(const CableLine& measured, double t);
  // Advances the state to time t (no-op for t <= the state's time).
  void predict(double t);
  // Squared Mahalanobis distance of a measurement from the predicted state.
  double distance2(const CableLine& measured) const;
  void correct(const CableLine& measured);

  CableLine line() const;  // the current estimate (predicted or corrected)
  double offset_sigma() const;  // standard deviation of the estimate's rho, pixels
  double angle_sigma() const;   // ... of theta, radians
  double time() const { return t_; }

 private:
  cv::Point2d origin_;
  cv::KalmanFilter kf_;
  double t_ = 0.0;
  double offset_accel_, angle_accel_;  // pixels / s^2, rad / s^2
  double offset_rate0_, angle_rate0_;
};

}  // namespace murk::tracker
