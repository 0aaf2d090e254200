#pragma once
// Is a frame's detected centreline the true one? (docs/evaluation.md)
//
// Both polylines are taken to undistorted pixels. The truth's principal axis
// (the main direction of all its points) parametrises both; the axis range
// where both exist is the overlap. The offset is the mean distance from the
// detected line to the true polyline over the overlap, the angle is between
// the two chords across the overlap. A detection is correct when the overlap
// covers enough of the truth and both errors are within tolerance.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "murk/client/evaluation/frame_truth.h"

namespace murk::evaluation {

struct MatchTolerance {
  double offset_fraction = 0.05;      // of the image width
  double angle_deg = 5.0;
  double min_overlap = 0.5;           // fraction of the truth's extent the detection must cover
  double min_visible_fraction = 0.05; // a visible centreline shorter than this (of the width) is marginal
};

enum class TruthKind { visible, absent, marginal };

struct FrameMatch {
  TruthKind truth = TruthKind::absent;
  bool overlaps = false;      // the detection overlaps the truth: the errors below are defined
  double overlap = 0.0;       // fraction of the truth's extent covered
  double offset_px = 0.0;     // mean distance, undistorted pixels
  double angle_deg = 0.0;     // in [0, 90]
  bool correct = false;
};

// Both arguments in undistorted pixels. truth: the runs; detection: a polyline (may be empty).
FrameMatch match_undistorted(const std::vector<std::vector<cv::Point2d>>& truth,
                             const std::vector<cv::Point2d>& detection, double image_width, const MatchTolerance& tol);

// Distorted pixels, as the truth and the tracker state them, undistorted with the frame's intrinsics.
FrameMatch match_frame(const FrameTruth& truth, const std::vector<cv::Point2d>& detection_distorted,
                       const MatchTolerance& tol);
// The same against other runs of the frame (another cable's, a buried stretch's), distorted pixels.
FrameMatch match_runs(const FrameTruth& truth, const std::vector<std::vector<cv::Point2d>>& runs_distorted,
                      const std::vector<cv::Point2d>& detection_distorted, const MatchTolerance& tol);

// What else a frame's centreline may be (docs/evaluation.md; version-2 truth only).
struct OtherMatch {
  bool other_cable_visible = false;  // another cable is seen in the frame
  std::string confused_with;         // the other cable the detection matches instead (its id, or "label k")
  bool burial = false;               // the followed cable is absent, its buried line in view
  bool on_buried_line = false;       // ... and the centreline is within tolerance of that line
};
OtherMatch match_others(const FrameTruth& truth, const FrameMatch& followed,
                        const std::vector<cv::Point2d>& detection_distorted, const MatchTolerance& tol);

}  // namespace murk::evaluation
