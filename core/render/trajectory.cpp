#include "murk/core/render/trajectory.h"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "murk/core/scene/cable_route.h"
#include "murk/core/scene/geometry.h"

namespace murk::render {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

double seabed_z(const scene::SceneDesc& s) { return s.domain.min.z(); }

// A pose heading along `dir` (horizontal), level.
Pose level_pose(double t, const Eigen::Vector3d& p, const Eigen::Vector2d& dir, double extra_yaw_deg = 0.0) {
  Pose pose;
  pose.t = t;
  pose.position = p;
  pose.world_from_vehicle = attitude_from_ypr(std::atan2(dir.y(), dir.x()) / kDeg + extra_yaw_deg, 0.0, 0.0);
  return pose;
}
// The cable with this id ("": the first), or an error naming the generator.
const scene::CableDesc* find(const scene::SceneDesc& s, const std::string& id, const char* who) {
  const int o = scene::find_cable(s, id);
  if (o < 0)
    throw std::invalid_argument(std::string(who) + ": the scene has no cable" + (id.empty() ? "" : " \"" + id + "\""));
  return &std::get<scene::CableDesc>(s.objects[std::size_t(o)].shape);
}
}  // namespace

Eigen::Quaterniond attitude_from_ypr(double yaw_deg, double pitch_deg, double roll_deg) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw_deg * kDeg, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(pitch_deg * kDeg, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll_deg * kDeg, Eigen::Vector3d::UnitX()))
      .normalized();
}

Trajectory::Trajectory(std::vector<Pose> w) : w_(std::move(w)) {
  if (w_.empty()) throw std::invalid_argument("trajectory: needs at least one waypoint");
  for (std::size_t i = 1; i < w_.size(); ++i)
    if (!(w_[i].t > w_[i - 1].t))
      throw std::invalid_argument("trajectory: waypoint times must increase (waypoint " + std::to_string(i) + ")");
  // Keep consecutive quaternions in one hemisphere so slerp takes the short way.
  for (std::size_t i = 1; i < w_.size(); ++i)
    if (w_[i].world_from_vehicle.dot(w_[i - 1].world_from_vehicle) < 0.0)
      w_[i].world_from_vehicle.coeffs() = -w_[i].world_from_vehicle.coeffs();
}

Pose Trajectory::at(double t) const {
  if (w_.size() == 1 || t <= w_.front().t) {
    Pose p = w_.front();
    p.t = t;
    return p;
  }
  if (t >= w_.back().t) {
    Pose p = w_.back();
    p.t = t;
    return p;
  }
  std::size_t i = 0;
  while (w_[i + 1].t < t) ++i;
  const Pose& a = w_[i];
  const Pose& b = w_[i + 1];
  const double h = b.t - a.t, s = (t - a.t) / h;
  // Catmull-Rom tangents in time (one-sided at the ends).
  auto tangent = [&](std::size_t k) -> Eigen::Vector3d {
    const std::size_t lo = k == 0 ? 0 : k - 1, hi = std::min(k + 1, w_.size() - 1);
    return (w_[hi].position - w_[lo].position) / (w_[hi].t - w_[lo].t);
  };
  const Eigen::Vector3d ma = tangent(i) * h, mb = tangent(i + 1) * h;
  const double s2 = s * s, s3 = s2 * s;
  Pose p;
  p.t = t;
  p.position = (2 * s3 - 3 * s2 + 1) * a.position + (s3 - 2 * s2 + s) * ma + (-2 * s3 + 3 * s2) * b.position +
               (s3 - s2) * mb;
  p.world_from_vehicle = a.world_from_vehicle.slerp(s, b.world_from_vehicle).normalized();
  return p;
}

std::vector<Pose> Trajectory::sample(double rate) const {
  if (!(rate > 0.0)) throw std::invalid_argument("trajectory: frame rate must be > 0");
  std::vector<Pose> out;
  const auto n = static_cast<long long>(std::floor((end() - start()) * rate + 1e-9));
  for (long long k = 0; k <= n; ++k) out.push_back(at(start() + double(k) / rate));
  return out;
}

Trajectory follow_cable(const scene::SceneDesc& s, const FollowCable& o) {
  const scene::CableDesc* cable = find(s, o.cable, "follow_cable");
  if (!(o.speed > 0.0)) throw std::invalid_argument("follow_cable: speed must be > 0");
  const auto line = scene::cable_centreline(*cable, 16);
  // Arc length along the centreline (horizontal).
  std::vector<double> arc{0.0};
  for (std::size_t k = 1; k < line.size(); ++k) arc.push_back(arc.back() + (line[k] - line[k - 1]).head<2>().norm());
  std::mt19937 rng(o.seed);
  std::normal_distribution<double> noise(0.0, o.heading_noise_deg);
  std::vector<Pose> w;
  const double spacing = std::max(0.05, o.waypoint_spacing);
  for (double d = 0.0; d <= arc.back() + 1e-9; d += spacing) {
    std::size_t k = 1;
    while (k + 1 < arc.size() && arc[k] < d) ++k;
    const double f = arc[k] > arc[k - 1] ? std::clamp((d - arc[k - 1]) / (arc[k] - arc[k - 1]), 0.0, 1.0) : 0.0;
    const Eigen::Vector3d on = line[k - 1] + f * (line[k] - line[k - 1]);
    const Eigen::Vector2d dir = (line[k] - line[k - 1]).head<2>().normalized();
    const Eigen::Vector2d port(-dir.y(), dir.x());
    Eigen::Vector3d p(on.x() + o.lateral_offset * port.x(), on.y() + o.lateral_offset * port.y(),
                      seabed_z(s) + o.altitude);
    w.push_back(level_pose(d / o.speed, p, dir, o.heading_noise_deg > 0.0 ? noise(rng) : 0.0));
  }
  if (w.size() < 2) throw std::invalid_argument("follow_cable: the cable is shorter than one waypoint spacing");
  return Trajectory(std::move(w));
}

Trajectory lawnmower(const scene::SceneDesc& s, const Lawnmower& o) {
  if (!(o.spacing > 0.0) || !(o.speed > 0.0)) throw std::invalid_argument("lawnmower: spacing and speed must be > 0");
  std::vector<Pose> w;
  double t = 0.0;
  bool forward = true;
  Eigen::Vector3d last = Eigen::Vector3d::Zero();
  for (double y = o.min.y(); y <= o.max.y() + 1e-9; y += o.spacing) {
    const Eigen::Vector3d a(forward ? o.min.x() : o.max.x(), y, seabed_z(s) + o.altitude);
    const Eigen::Vector3d b(forward ? o.max.x() : o.min.x(), y, seabed_z(s) + o.altitude);
    const Eigen::Vector2d dir = (b - a).head<2>().normalized();
    if (!w.empty()) t += (a - last).norm() / o.speed;
    w.push_back(level_pose(t, a, dir));
    t += (b - a).norm() / o.speed;
    w.push_back(level_pose(t, b, dir));
    last = b;
    forward = !forward;
  }
  return Trajectory(std::move(w));
}

Trajectory straight_pass(const scene::SceneDesc& s, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                         double altitude, double speed) {
  const double len = (to - from).norm();
  if (!(len > 0.0) || !(speed > 0.0)) throw std::invalid_argument("straight_pass: needs a length and a speed");
  const Eigen::Vector2d dir = (to - from) / len;
  return Trajectory({level_pose(0.0, Eigen::Vector3d(from.x(), from.y(), seabed_z(s) + altitude), dir),
                     level_pose(len / speed, Eigen::Vector3d(to.x(), to.y(), seabed_z(s) + altitude), dir)});
}

Trajectory crossing_pass(const scene::SceneDesc& s, const CrossingPass& o) {
  const scene::CableDesc* cable = find(s, o.cable, "crossing_pass");
  if (!(o.length > 0.0)) throw std::invalid_argument("crossing_pass: length must be > 0");
  const scene::CableRoute route = scene::cable_route(*cable, 16);
  Eigen::Vector2d along;
  const Eigen::Vector3d at = route.at(o.at_m.value_or(0.5 * route.length_m()), &along);
  const double a = o.angle_deg * kDeg;
  const Eigen::Vector2d dir = std::cos(a) * along + std::sin(a) * Eigen::Vector2d(-along.y(), along.x());
  const Eigen::Vector2d centre = at.head<2>();
  return straight_pass(s, centre - 0.5 * o.length * dir, centre + 0.5 * o.length * dir, o.altitude, o.speed);
}

}  // namespace murk::render
