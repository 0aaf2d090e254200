#pragma once
// The ground truth of one frame, exactly as `murk render` writes it
// (truth_NNNNN.json, docs/render-format.md): time, poses, intrinsics, whether
// the cable is visible and its centreline in runs of distorted pixel points.

#include <array>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "murk/client/tracker/camera_intrinsics.h"

namespace murk::evaluation {

struct FrameTruth {
  int index = 0;
  double t = 0.0;  // seconds
  std::array<double, 3> vehicle_position{}, camera_position{};  // world, m
  std::array<double, 4> world_from_vehicle_wxyz{1, 0, 0, 0}, world_from_camera_wxyz{1, 0, 0, 0};
  tracker::CameraIntrinsics intrinsics;
  bool cable_visible = false;
  // Runs of the visible centreline, distorted murk pixel coordinates; broken
  // where the cable is hidden, buried or leaves the frame.
  std::vector<std::vector<cv::Point2d>> centreline;
};

// Throws std::runtime_error naming `source` and the key ("truth_00003.json: intrinsics.fx: missing").
FrameTruth parse_frame_truth(const std::string& json_text, const std::string& source = "<truth>");
FrameTruth read_frame_truth(const std::string& path);

}  // namespace murk::evaluation
