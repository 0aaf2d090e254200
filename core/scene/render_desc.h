#pragma once
// How to film a scene: the camera and the trajectory, as a render file states
// them (docs/render-format.md). Typed and validated by load_render; the
// renderer builds its camera and trajectory from this.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "murk/core/scene/diagnostics.h"
#include "murk/core/scene/node.h"

namespace murk::scene {

struct CameraDesc {
  int width = 640, height = 480;
  std::optional<double> fov_deg;             // horizontal; or the four below
  std::optional<double> fx, fy, cx, cy;
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;  // OpenCV's Brown-Conrady
  bool flat_port = true;
  double vignetting = 0.0;                   // 0: none, 1: full cos^4
  Eigen::Vector3d offset = Eigen::Vector3d(0.3, 0.0, -0.1);  // vehicle frame
  double tilt_deg = 90.0;                    // 0 forward, 90 straight down
  std::string sensor = "cie_srgb";           // or mono_machine_vision
  double exposure_s = 0.01, gain = 1.0;
  bool auto_exposure = true;
  bool white_balance = true;                 // for the scene's first lamp's spectrum
  // Sensor noise (electrons): off when full_well_e is 0.
  double full_well_e = 0.0, read_noise_e = 0.0;
  int bits = 8;                              // 8 or 16 for PNG output
  unsigned seed = 1;
  bool peak_blur = true;                     // the delta-M forward peak's distance blur
  int motion_blur_samples = 0;               // poses averaged over the exposure; 0: no motion blur
};

struct WaypointDesc {
  double t = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw_deg = 0, pitch_deg = 0, roll_deg = 0;
};

enum class TrajectoryKind { waypoints, follow_cable, lawnmower, straight_pass, crossing_pass };

struct TrajectoryDesc {
  TrajectoryKind kind = TrajectoryKind::waypoints;
  double frame_rate = 10.0;
  std::optional<double> duration_s;  // cut the trajectory after this long
  std::vector<WaypointDesc> waypoints;
  double altitude = 2.0, lateral_offset = 0.0, speed = 0.5, heading_noise_deg = 0.0, spacing = 2.0;
  unsigned seed = 1;
  Eigen::Vector2d from = Eigen::Vector2d::Zero(), to = Eigen::Vector2d::Zero();  // straight_pass, lawnmower area
  // The cable followed or crossed, by id ("": the scene's first); the truth's
  // version-1 fields describe it whatever the trajectory.
  std::string cable;
  // crossing_pass: where along the cable (arc length; default its middle), at
  // what angle to it (90: square across), and how long a pass.
  std::optional<double> at_m;
  double angle_deg = 90.0, length = 8.0;
};

struct RenderDesc {
  CameraDesc camera;
  TrajectoryDesc trajectory;
};

// Throws SceneError with every error (key paths as in scene files).
RenderDesc load_render_file(const std::string& path);
RenderDesc load_render_string(const std::string& yaml, const std::string& source = "<render>");
// The same rules on a tree from any reader.
RenderDesc load_render(const Node& root, const std::string& source);

}  // namespace murk::scene
