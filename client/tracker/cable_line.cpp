#include "murk/client/tracker/cable_line.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace murk::tracker {

CableLine CableLine::through(const cv::Point2d& a, const cv::Point2d& b, const cv::Point2d& origin) {
  const cv::Point2d d = b - a;
  const double theta = std::atan2(d.y, d.x) - std::numbers::pi / 2;  // direction() = normal turned +90 deg = b - a
  CableLine l{origin, 0.0, theta};
  l.rho = (a - origin).dot(l.normal());
  return l;
}

CableLine CableLine::wrapped_near(double reference) const {
  const double turns = std::round((theta - reference) / std::numbers::pi);
  CableLine l = *this;
  l.theta = theta - turns * std::numbers::pi;
  if (static_cast<long long>(turns) % 2 != 0) l.rho = -rho;
  return l;
}

std::optional<std::pair<double, double>> CableLine::clip(double x0, double y0, double x1, double y1) const {
  // Liang-Barsky on the parametric line p(t) = at(0) + t d.
  const cv::Point2d p = at(0.0), d = direction();
  double lo = -1e300, hi = 1e300;
  const double starts[2] = {p.x, p.y}, steps[2] = {d.x, d.y}, mins[2] = {x0, y0}, maxs[2] = {x1, y1};
  for (int i = 0; i < 2; ++i) {
    if (std::abs(steps[i]) < 1e-12) {
      if (starts[i] < mins[i] || starts[i] > maxs[i]) return std::nullopt;
      continue;
    }
    double a = (mins[i] - starts[i]) / steps[i], b = (maxs[i] - starts[i]) / steps[i];
    if (a > b) std::swap(a, b);
    lo = std::max(lo, a);
    hi = std::min(hi, b);
  }
  if (hi <= lo) return std::nullopt;
  return std::pair{lo, hi};
}

std::vector<cv::Point2d> CableLine::sample(double t0, double t1, int n) const {
  std::vector<cv::Point2d> out;
  out.reserve(n);
  for (int i = 0; i < n; ++i) out.push_back(at(t0 + (t1 - t0) * i / (n - 1)));
  return out;
}

cv::Point2d CableCurve::normal(double t) const {
  const cv::Point2d tangent = line.direction() + 2.0 * bend * t * line.normal();
  return cv::Point2d(tangent.y, -tangent.x) / cv::norm(tangent);  // turned -90 deg, as CableLine's normal
}

std::vector<cv::Point2d> CableCurve::sample(double t0, double t1, int n) const {
  std::vector<cv::Point2d> out;
  out.reserve(n);
  for (int i = 0; i < n; ++i) out.push_back(at(t0 + (t1 - t0) * i / (n - 1)));
  return out;
}

double line_angle_between(double theta_a, double theta_b) {
  double d = std::fmod(std::abs(theta_a - theta_b), std::numbers::pi);
  return std::min(d, std::numbers::pi - d);
}

}  // namespace murk::tracker
