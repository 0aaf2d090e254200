#pragma once
// The ground truth of one frame, exactly as `murk render` writes it
// (truth_NNNNN.json, docs/render-format.md): time, poses, intrinsics, whether
// the cable is visible and its centreline in runs of distorted pixel points;
// from version 2, every cable's runs, classed, and its contrast to noise.

#include <array>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "murk/client/tracker/camera_intrinsics.h"

namespace murk::evaluation {

// The truth files' versions this client reads: 1 (one cable) and 2 (every
// cable: docs/render-format.md, truth files).
inline constexpr int kNewestTruthVersion = 2;

enum class CableCover { exposed, partly_covered, buried };

// A stretch of one cable's centreline in the image (version 2).
struct CableRunTruth {
  CableCover cover = CableCover::exposed;
  bool seen = false;  // the rays there end on the cable (false: buried or hidden behind something)
  double s_begin_m = 0.0, s_end_m = 0.0;
  std::vector<cv::Point2d> points;  // distorted pixels
};

// One cable's truth in a frame (version 2).
struct CableTruth {
  std::string id;
  int label = 0;
  bool visible = false;
  std::vector<CableRunTruth> runs;
  std::optional<double> contrast_to_noise;  // when the cable and the seabed beside it are in the frame
};

struct FrameTruth {
  int version = 1;  // the file's truth_version (1 when it has none)
  int index = 0;
  double t = 0.0;  // seconds
  std::array<double, 3> vehicle_position{}, camera_position{};  // world, m
  std::array<double, 4> world_from_vehicle_wxyz{1, 0, 0, 0}, world_from_camera_wxyz{1, 0, 0, 0};
  tracker::CameraIntrinsics intrinsics;
  bool cable_visible = false;
  // Runs of the visible centreline, distorted murk pixel coordinates; broken
  // where the cable is hidden, buried or leaves the frame.
  std::vector<std::vector<cv::Point2d>> centreline;
  // Version 2: every cable, and which of them the fields above describe
  // (followed_label 0 and no cables in a version-1 file).
  int followed_label = 0;
  std::vector<CableTruth> cables;
  const CableTruth* followed() const;
};

// Throws std::runtime_error naming `source` and the key ("truth_00003.json: intrinsics.fx: missing").
FrameTruth parse_frame_truth(const std::string& json_text, const std::string& source = "<truth>");
FrameTruth read_frame_truth(const std::string& path);
// The truth in the file format (the newest version; a version-1 truth is
// written as one with no cables), so frames kept by a campaign read back.
std::string frame_truth_json(const FrameTruth& truth);

}  // namespace murk::evaluation
