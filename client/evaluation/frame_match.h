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

}  // namespace murk::evaluation
