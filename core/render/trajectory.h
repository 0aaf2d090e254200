#pragma once
// AUV trajectories: timestamped poses, interpolated smoothly (cubic Hermite
// with Catmull-Rom tangents in time for position, slerp for attitude) and
// sampled at a frame rate; plus generators for common surveys.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "murk/core/scene/scene_desc.h"

namespace murk::render {

struct Pose {
  double t = 0.0;  // s
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond world_from_vehicle = Eigen::Quaterniond::Identity();  // vehicle: x forward, y port, z up
};

// The same rotation as scene::world_from_vehicle: yaw about z, then pitch about y, then roll about x.
Eigen::Quaterniond attitude_from_ypr(double yaw_deg, double pitch_deg, double roll_deg);

class Trajectory {
 public:
  // At least one waypoint, strictly increasing times. Throws std::invalid_argument.
  explicit Trajectory(std::vector<Pose> waypoints);

  double start() const { return w_.front().t; }
  double end() const { return w_.back().t; }
  const std::vector<Pose>& waypoints() const { return w_; }
  // The pose at time t (clamped to [start, end]).
  Pose at(double t) const;
  // Poses at start, start + 1/rate, ... up to end.
  std::vector<Pose> sample(double frame_rate) const;

 private:
  std::vector<Pose> w_;
};

// Follow a cable (by id; "" the scene's first) from end to end, buried
// stretches included, as a survey does: at `altitude` above the seabed,
// `lateral_offset` to its left (metres, positive to port), at `speed` m/s,
// with seeded heading noise of standard deviation heading_noise_deg (smooth:
// one random value per waypoint). Throws std::invalid_argument for an id the
// scene has no cable of.
struct FollowCable {
  double altitude = 2.0, lateral_offset = 0.0, speed = 0.5, heading_noise_deg = 0.0;
  double waypoint_spacing = 1.0;  // m along the cable
  unsigned seed = 1;
  std::string cable;
};
Trajectory follow_cable(const scene::SceneDesc& scene, const FollowCable& options);

// A straight pass across a cable: centred on the point at arc length at_m
// along it (default: its middle), heading at angle_deg to the cable's
// direction there (90: square across, towards its port side; 0: along it),
// `length` m long, at altitude, heading along the pass.
struct CrossingPass {
  std::string cable;  // "": the scene's first
  std::optional<double> at_m;
  double angle_deg = 90.0, length = 8.0, altitude = 2.0, speed = 0.5;
};
Trajectory crossing_pass(const scene::SceneDesc& scene, const CrossingPass& options);

// Back-and-forth lines over a rectangle, spacing apart, at altitude, heading along x.
struct Lawnmower {
  Eigen::Vector2d min = Eigen::Vector2d::Zero(), max = Eigen::Vector2d::Ones();
  double altitude = 2.0, spacing = 2.0, speed = 0.5;
};
Trajectory lawnmower(const scene::SceneDesc& scene, const Lawnmower& options);

// A straight pass from `from` to `to` (x, y) at altitude, heading along the pass.
Trajectory straight_pass(const scene::SceneDesc& scene, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                         double altitude, double speed);

}  // namespace murk::render
