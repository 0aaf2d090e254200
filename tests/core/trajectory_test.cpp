#include "murk/core/render/trajectory.h"

#include <gtest/gtest.h>

#include "murk/core/scene/geometry.h"
#include "murk/core/scene/scene_loader.h"

using namespace murk;
using render::Pose;

TEST(Trajectory, PassesThroughItsWaypointsSmoothly) {
  std::vector<Pose> w(4);
  for (int i = 0; i < 4; ++i) {
    w[i].t = 2.0 * i;
    w[i].position = Eigen::Vector3d(i, i * i, 1.0);
    w[i].world_from_vehicle = render::attitude_from_ypr(30.0 * i, 0, 0);
  }
  const render::Trajectory tr(w);
  for (const auto& p : w) {
    EXPECT_NEAR((tr.at(p.t).position - p.position).norm(), 0.0, 1e-12);
    EXPECT_NEAR(tr.at(p.t).world_from_vehicle.angularDistance(p.world_from_vehicle), 0.0, 1e-12);
  }
  // Halfway between waypoints 1 and 2 the heading is halfway (slerp).
  const double yaw = tr.at(3.0).world_from_vehicle.toRotationMatrix().eulerAngles(2, 1, 0)[0];
  EXPECT_NEAR(yaw, 45.0 * M_PI / 180, 1e-9);
  // Position is continuous with a continuous velocity across a waypoint.
  const double h = 1e-6;
  const Eigen::Vector3d v_minus = (tr.at(4.0).position - tr.at(4.0 - h).position) / h;
  const Eigen::Vector3d v_plus = (tr.at(4.0 + h).position - tr.at(4.0).position) / h;
  EXPECT_NEAR((v_minus - v_plus).norm(), 0.0, 1e-4);
  EXPECT_EQ(tr.sample(10.0).size(), 61u);
  EXPECT_THROW(render::Trajectory({w[1], w[0]}), std::invalid_argument);
}

TEST(Trajectory, AttitudeMatchesTheScenesVehicleFrame) {
  scene::VehicleDesc v;
  v.yaw_deg = 30;
  v.pitch_deg = -10;
  v.roll_deg = 5;
  const Eigen::Matrix3d a = scene::world_from_vehicle(v);
  const Eigen::Matrix3d b = render::attitude_from_ypr(30, -10, 5).toRotationMatrix();
  EXPECT_NEAR((a - b).norm(), 0.0, 1e-12);
}

TEST(Trajectory, FollowCableStaysOverTheCable) {
  const auto s = scene::load_scene_file(MURK_SOURCE_DIR "/scenes/auv_survey.yaml");
  render::FollowCable o;
  o.altitude = 2.0;
  o.lateral_offset = 0.3;
  o.speed = 0.5;
  o.heading_noise_deg = 2.0;
  const render::Trajectory tr = render::follow_cable(s, o);
  const auto& cable = std::get<scene::CableDesc>(s.objects[0].shape);
  const auto line = scene::cable_centreline(cable, 16);
  for (const Pose& p : tr.sample(2.0)) {
    EXPECT_NEAR(p.position.z(), s.domain.min.z() + 2.0, 1e-6);
    double best = 1e9;
    for (std::size_t k = 0; k + 1 < line.size(); ++k) {
      const Eigen::Vector2d a = line[k].head<2>(), b = line[k + 1].head<2>(), q = p.position.head<2>();
      const double f = std::clamp((q - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      best = std::min(best, (q - (a + f * (b - a))).norm());
    }
    EXPECT_LT(best, 0.35) << "at t=" << p.t;  // the offset, plus what smoothing adds
  }
  // Same seed, same trajectory.
  const render::Trajectory again = render::follow_cable(s, o);
  EXPECT_EQ(again.at(3.3).position, tr.at(3.3).position);
}

TEST(Trajectory, LawnmowerAndStraightPass) {
  const auto s = scene::load_scene_file(MURK_SOURCE_DIR "/scenes/auv_survey.yaml");
  render::Lawnmower o;
  o.min = Eigen::Vector2d(-4, -3);
  o.max = Eigen::Vector2d(4, 3);
  o.spacing = 2.0;
  o.speed = 1.0;
  const render::Trajectory lm = render::lawnmower(s, o);
  EXPECT_EQ(lm.waypoints().size(), 8u);  // 4 lines
  const render::Trajectory sp = render::straight_pass(s, {-5, 2}, {5, -2}, 1.5, 0.5);
  EXPECT_NEAR(sp.end(), std::hypot(10.0, 4.0) / 0.5, 1e-12);
  EXPECT_NEAR(sp.at(sp.end() / 2).position.head<2>().norm(), 0.0, 1e-9);
}

TEST(Trajectory, FollowCableFollowsTheCableItIsGivenByIdBuriedStretchesIncluded) {
  const auto s = scene::load_scene_string(R"(
domain: {size: [20, 10, 4], origin: [-10, -5, 0]}
water: {preset: coastal}
objects:
  - {type: cable, id: power, points: [[-8, -2, 0.05], [8, -2, 0.05]], curve: polyline, radius: 0.05, albedo: 0.1}
  - {type: cable, id: telecom, points: [[-8, 2, 0.05], [8, 2, 0.05]], curve: polyline, radius: 0.05, albedo: 0.1,
     burial: [[4, 0], [5, 0.3], [11, 0.3], [12, 0]]}
)");
  render::FollowCable o;
  o.speed = 1.0;
  o.cable = "telecom";
  const render::Trajectory tr = render::follow_cable(s, o);
  EXPECT_NEAR(tr.end() - tr.start(), 16.0, 1e-9) << "end to end, the buried 6 m too";
  for (const Pose& p : tr.sample(2.0)) EXPECT_NEAR(p.position.y(), 2.0, 1e-9) << "at t=" << p.t;
  o.cable = "";
  EXPECT_NEAR(render::follow_cable(s, o).at(3.0).position.y(), -2.0, 1e-9) << "no id: the first cable";
  o.cable = "gas";
  try {
    render::follow_cable(s, o);
    ADD_FAILURE() << "followed a cable the scene does not have";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no cable \"gas\""), std::string::npos) << e.what();
  }
}
