#pragma once
// A straight cable centreline in undistorted pixels, in normal form about an
// origin (the principal point): the points p with (p - origin) . n = rho,
// n = (cos theta, sin theta). The Kalman filter tracks (rho, theta); the
// origin at the principal point keeps their errors nearly independent.

#include <opencv2/core.hpp>
#include <optional>
#include <utility>
#include <vector>

namespace murk::tracker {

struct CableLine {
  cv::Point2d origin;
  double rho = 0.0;    // pixels
  double theta = 0.0;  // radians; any value (the filter unwraps it)

  static CableLine through(const cv::Point2d& a, const cv::Point2d& b, const cv::Point2d& origin);

  cv::Point2d normal() const { return {std::cos(theta), std::sin(theta)}; }
  cv::Point2d direction() const { return {-std::sin(theta), std::cos(theta)}; }
  // The foot of the origin's perpendicular plus t along the direction.
  cv::Point2d at(double t) const { return origin + rho * normal() + t * direction(); }
  double signed_distance(const cv::Point2d& p) const { return (p - origin).dot(normal()) - rho; }
  double along(const cv::Point2d& p) const { return (p - origin).dot(direction()); }
  // The same line with theta within pi/2 of `reference` (rho changes sign on a half turn).
  CableLine wrapped_near(double reference) const;
  // The t-range of the line inside the rectangle [x0, x1] x [y0, y1], if it crosses it.
  std::optional<std::pair<double, double>> clip(double x0, double y0, double x1, double y1) const;
  // `n` points evenly spaced over [t0, t1] (n >= 2).
  std::vector<cv::Point2d> sample(double t0, double t1, int n) const;
};

// A gently bent centreline: the line plus bend * t^2 along its normal (a
// cable on the seabed snakes; seen from high up, a frame holds a bend).
struct CableCurve {
  CableLine line;
  double bend = 0.0;  // 1 / pixels

  cv::Point2d at(double t) const { return line.at(t) + bend * t * t * line.normal(); }
  // The unit normal of the curve at t.
  cv::Point2d normal(double t) const;
  std::vector<cv::Point2d> sample(double t0, double t1, int n) const;
};

// The angle between two undirected lines' directions, in [0, pi/2].
double line_angle_between(double theta_a, double theta_b);

}  // namespace murk::tracker
