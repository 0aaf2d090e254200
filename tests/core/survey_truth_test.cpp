// Issue 18's acceptance: a cable of three sections (exposed, buried, exposed)
// and a second cable crossing it, filmed along a follow_cable pass. The
// truth is checked against the scene's own geometry projected with the camera
// model, not against the renderer's mask.

#include <gtest/gtest.h>

#include "murk/core/render/frame_maker.h"
#include "murk/core/render/truth_file.h"
#include "murk/core/scene/scene_loader.h"
#include "murk/core/solver/solver.h"

using namespace murk;

namespace {

// The export cable runs along y = 0: exposed for x in [-7, -2], buried 10 cm
// deep for x in [-2, 2], exposed for x in [2, 7]. The telecom cable crosses it
// square at x = 4.5.
const char* kScene = R"(
domain: {size: [16, 8, 4], origin: [-8, -4, 0]}
water: {preset: coastal}
seabed: {albedo: sand}
objects:
  - type: cable
    id: export
    radius: 0.06
    albedo: 0.05
    curve: polyline
    sections:
      - {points: [[-7, 0, 0.06], [-2, 0, 0.06]]}
      - {points: [[2, 0, 0.06]], burial: 0.1}
      - {points: [[7, 0, 0.06]]}
  - {type: cable, id: telecom, points: [[4.5, -3.5, 0.04], [4.5, 3.5, 0.04]], curve: polyline, radius: 0.04, albedo: 0.08}
vehicle: {position: [0, 0, 1.5]}
lights:
  - {type: spot, mount: vehicle, offset: [0.4, 0, -0.15], aim: [0.2, 0, -1], inner_deg: 40, outer_deg: 60, power_w: 30, spectrum: white_led}
solver: {quality: fast, grid: [16, 8, 8]}
)";

const char* kRender = R"(
camera: {width: 80, height: 60, fov_deg: 70, tilt_deg: 90, noise: {full_well_e: 10000, read_noise_e: 5, seed: 2}}
trajectory:
  frame_rate: 2
  generator: {type: follow_cable, cable: export, altitude: 1.5, speed: 1.0}
)";

struct Projector {
  render::Camera camera;
  Eigen::Vector3d position;
  Eigen::Matrix3d camera_from_world;
  // The pixel of a world point, if it lands in the image at least `margin` pixels in.
  std::optional<Eigen::Vector2d> pixel(const Eigen::Vector3d& p, double margin = 2.0) const {
    const auto px = camera.project(camera_from_world * (p - position));
    const auto& k = camera.intrinsics();
    if (!px || px->x() < margin || px->y() < margin || px->x() > k.width - margin || px->y() > k.height - margin)
      return std::nullopt;
    return px;
  }
};

// The camera of frame i from the trajectory's pose and the render file's mount (not from the truth).
Projector projector(const render::FrameMaker& maker, const scene::RenderDesc& desc, int i) {
  const render::Pose& pose = maker.pose(i);
  const render::CameraMount mount = render::mount_of(desc.camera);
  const Eigen::Matrix3d wv = pose.world_from_vehicle.toRotationMatrix();
  return {maker.camera(), pose.position + wv * mount.offset, (wv * render::vehicle_from_camera(mount)).transpose()};
}

const render::CableTruth* cable_with_id(const render::GroundTruth& t, const std::string& id) {
  for (const auto& c : t.cables)
    if (c.id == id) return &c;
  return nullptr;
}

// Points of the scene's lines, every 5 cm: the export cable's on [x0, x1], the telecom's on y in [y0, y1].
std::vector<Eigen::Vector3d> along_x(double x0, double x1, double z) {
  std::vector<Eigen::Vector3d> out;
  for (double x = x0; x <= x1 + 1e-9; x += 0.05) out.emplace_back(x, 0.0, z);
  return out;
}
std::vector<Eigen::Vector3d> along_y(double y0, double y1) {
  std::vector<Eigen::Vector3d> out;
  for (double y = y0; y <= y1 + 1e-9; y += 0.05) out.emplace_back(4.5, y, 0.04 + 0.04);  // its top
  return out;
}

int label_near(const render::GroundTruth& t, const Eigen::Vector2d& px, int label) {
  const int w = t.intrinsics.width, h = t.intrinsics.height;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int x = int(px.x()) + dx, y = int(px.y()) + dy;
      if (x >= 0 && y >= 0 && x < w && y < h && t.cable_mask[std::size_t(y) * w + x] == label) return label;
    }
  return 0;
}

}  // namespace

TEST(SurveyTruth, EveryCableAlongAFollowCablePassAgreesWithTheScenesGeometry) {
  const scene::SceneDesc s = scene::load_scene_string(kScene);
  const solver::SolvedVolume vol = solver::solve(s, solver::resolve_settings(s));
  const scene::RenderDesc desc = scene::load_render_string(kRender);
  const render::FrameMaker maker(vol, desc);
  ASSERT_GE(maker.frames(), 25) << "14 m at 1 m/s, two frames a second";
  // Exposed stretches, kept 0.2 m from the joins (the cable goes under over one diameter there)
  // and from the crossing (where either cable may be on top).
  std::vector<Eigen::Vector3d> exposed = along_x(-7.0, -2.2, 0.12);
  for (const auto& p : along_x(2.2, 4.2, 0.12)) exposed.push_back(p);
  for (const auto& p : along_x(4.8, 7.0, 0.12)) exposed.push_back(p);
  const std::vector<Eigen::Vector3d> buried = along_x(-1.8, 1.8, 0.06);
  // Everything not wholly buried (the ramps at the joins included).
  std::vector<Eigen::Vector3d> showing = along_x(-7.0, -1.95, 0.12);
  for (const auto& p : along_x(1.95, 7.0, 0.12)) showing.push_back(p);
  std::vector<Eigen::Vector3d> telecom = along_y(-3.5, -0.3);
  for (const auto& p : along_y(0.3, 3.5)) telecom.push_back(p);

  int frames_exposed = 0, frames_buried_only = 0, frames_telecom = 0;
  for (int i = 0; i < maker.frames(); ++i) {
    const render::Frame f = maker.render(i);
    const render::GroundTruth& t = f.truth;
    const Projector cam = projector(maker, desc, i);
    const render::CableTruth* ex = cable_with_id(t, "export");
    const render::CableTruth* tc = cable_with_id(t, "telecom");
    ASSERT_TRUE(ex && tc) << "frame " << i << ": every cable is in the truth";
    EXPECT_EQ(t.followed_label, ex->label) << "the truth follows the cable the trajectory follows";
    EXPECT_NE(ex->label, tc->label);

    // Every frame whose image shows an exposed stretch has that cable in its truth, seen and exposed.
    int exposed_in_view = 0;
    for (const auto& p : exposed) exposed_in_view += cam.pixel(p).has_value();
    if (exposed_in_view >= 4) {  // 20 cm of cable: several pixels, not a corner's sliver
      ++frames_exposed;
      EXPECT_TRUE(ex->visible) << "frame " << i;
      EXPECT_TRUE(t.cable_visible) << "frame " << i << ": version 1's field, for the followed cable";
      const bool seen_exposed = std::any_of(ex->runs.begin(), ex->runs.end(), [](const render::CableRun& r) {
        return r.seen && r.cover == scene::CableCover::exposed;
      });
      EXPECT_TRUE(seen_exposed) << "frame " << i;
      ASSERT_TRUE(ex->contrast) << "frame " << i;
      EXPECT_GT(ex->contrast->contrast_to_noise, 3.0) << "frame " << i << ": a dark cable on lit sand stands out";
    }
    // The buried stretch is absent from the labels and marked buried in the runs.
    int buried_in_view = 0;
    for (const auto& p : buried)
      if (const auto px = cam.pixel(p)) {
        ++buried_in_view;
        EXPECT_EQ(label_near(t, *px, ex->label), 0) << "frame " << i << ": buried at x = " << p.x();
      }
    for (const auto& r : ex->runs)
      if (r.s_begin_m > 5.2 && r.s_end_m < 8.8) {  // inside the buried section, past its ramps
        EXPECT_EQ(r.cover, scene::CableCover::buried) << "frame " << i;
        EXPECT_FALSE(r.seen) << "frame " << i;
      }
    const bool only_buried = std::none_of(showing.begin(), showing.end(), [&](const Eigen::Vector3d& p) {
      return cam.pixel(p, -1.0).has_value();  // a pixel's width beyond the image's edge, to be sure
    });
    if (buried_in_view > 0 && only_buried) {
      ++frames_buried_only;
      EXPECT_FALSE(t.cable_visible) << "frame " << i << ": only the buried stretch is in view";
      EXPECT_FALSE(ex->runs.empty()) << "frame " << i << ": the buried line is still stated, for held tracks";
    }
    // The crossing cable carries its own id and label.
    std::vector<Eigen::Vector2d> tc_pixels;
    for (const auto& p : telecom)
      if (const auto px = cam.pixel(p)) tc_pixels.push_back(*px);
    if (tc_pixels.size() >= 4) {
      ++frames_telecom;
      EXPECT_TRUE(tc->visible) << "frame " << i;
      int labelled = 0;
      for (const auto& px : tc_pixels) labelled += label_near(t, px, tc->label) == tc->label;
      EXPECT_GE(labelled, int(0.9 * double(tc_pixels.size()))) << "frame " << i << ": the crossing cable's pixels carry its label";
      for (const auto& px : tc_pixels) EXPECT_NE(label_near(t, px, ex->label), ex->label) << "frame " << i;
    }
  }
  // The pass covers each case, so the checks above are not vacuous.
  EXPECT_GE(frames_exposed, 10);
  EXPECT_GE(frames_buried_only, 2);
  EXPECT_GE(frames_telecom, 2);
}

TEST(SurveyTruth, ACrossingPassCrossesTheChosenCable) {
  const scene::SceneDesc s = scene::load_scene_string(kScene);
  scene::RenderDesc desc = scene::load_render_string(kRender);
  desc.trajectory.kind = scene::TrajectoryKind::crossing_pass;
  desc.trajectory.cable = "telecom";
  desc.trajectory.angle_deg = 60.0;
  desc.trajectory.length = 4.0;
  const auto poses = render::frame_poses(s, desc.trajectory);
  ASSERT_GE(poses.size(), 2u);
  const Eigen::Vector2d a = poses.front().position.head<2>(), b = poses.back().position.head<2>();
  EXPECT_NEAR((0.5 * (a + b) - Eigen::Vector2d(4.5, 0.0)).norm(), 0.0, 1e-9) << "centred on the cable's middle";
  const Eigen::Vector2d d = (b - a).normalized();
  EXPECT_NEAR(std::acos(d.dot(Eigen::Vector2d(0, 1))) * 180.0 / M_PI, 60.0, 1e-9) << "at 60 degrees to the cable";
  EXPECT_NEAR((b - a).norm(), 4.0, 1e-9);
  desc.trajectory.cable = "gas";
  EXPECT_THROW(render::frame_poses(s, desc.trajectory), std::invalid_argument);
}
