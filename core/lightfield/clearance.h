#pragma once
// Where the light field's rays that end on the seabed can skip the objects'
// intersection test (LightField::trace, the direct beams). Part of the light
// field's implementation: not for use outside core/lightfield.

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "murk/core/scene/scene_desc.h"

namespace murk::lightfield::detail {

using Vec3 = Eigen::Vector3d;

// Horizontal clearance around the objects, for rays that end on the seabed
// (or start there toward a lamp): the part of such a ray below the objects'
// tops stays within a short horizontal distance of its seabed end, so where
// every object is further away than that, the ray cannot touch one and needs
// no intersection test.
struct Clearance {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  double cell = 1.0, per_cell = 1.0;  // and its inverse (clear() runs per pixel)
  int nx = 0, ny = 0;
  double top = -std::numeric_limits<double>::infinity();  // the highest point of any object
  std::vector<float>
      distance;  // per cell: a lower bound of the horizontal distance to every object

  explicit Clearance(const scene::SceneDesc& sc);

  // A lower bound of the horizontal distance from q to every object (0 outside
  // the domain's lattice).
  double horizontal(const Vec3& q) const {
    if (distance.empty()) return std::numeric_limits<double>::infinity();
    const double fx = (q.x() - origin.x()) * per_cell, fy = (q.y() - origin.y()) * per_cell;
    if (!(fx >= 0.0 && fy >= 0.0 && fx < nx && fy < ny)) return 0.0;
    return std::max(0.0, double(distance[std::size_t(fy) * nx + std::size_t(fx)]));
  }

  // True when the ray from q along u (unit) cannot touch an object before it
  // rises above them all.
  bool clear(const Vec3& q, const Vec3& u) const {
    if (distance.empty()) return true;
    if (q.z() > top) return u.z() >= 0.0;
    if (u.z() <= 1e-9) return false;
    const double fx = (q.x() - origin.x()) * per_cell, fy = (q.y() - origin.y()) * per_cell;
    if (!(fx >= 0.0 && fy >= 0.0 && fx < nx && fy < ny)) return false;
    // The horizontal reach before it rises above the objects, (top - z) |u_xy| / u_z,
    // compared without dividing.
    return double(distance[std::size_t(fy) * nx + std::size_t(fx)]) * u.z() >
           (top - q.z()) * std::sqrt(u.x() * u.x() + u.y() * u.y());
  }
};

}  // namespace murk::lightfield::detail
