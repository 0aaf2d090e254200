#pragma once
// Evaluates a sequence frame by frame as the frames arrive (from a folder or
// streamed from the server): each frame's result, and the annotated images
// of its few worst frames, so memory stays bounded however long it runs.

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "murk/client/evaluation/frame_match.h"
#include "murk/client/evaluation/frame_truth.h"
#include "murk/client/evaluation/sequence_metrics.h"
#include "murk/client/tracker/cable_tracker.h"

namespace murk::evaluation {

// What a sequence is, for grouping in the report. Empty strings and an empty
// altitude are "unlabelled".
struct SequenceLabels {
  std::string scene, water, trajectory, lights, noise;
  std::optional<double> altitude_m;
};

struct AnnotatedFrame {
  int index = 0;
  double badness = 0.0;  // larger is worse
  cv::Mat image;         // 8-bit BGR
};

struct EvaluatedSequence {
  std::string name;
  SequenceLabels labels;
  MatchTolerance tolerance;
  int image_width = 0, image_height = 0;
  std::vector<FrameResult> frames;
  SequenceMetrics metrics;
  std::vector<AnnotatedFrame> worst_frames;  // worst first
  double tracker_ms_per_frame = 0.0;
};

class SequenceEvaluator {
 public:
  SequenceEvaluator(std::string name, SequenceLabels labels, MatchTolerance tolerance = {}, int keep_worst = 4);

  // One frame in order: the image as the tracker saw it, its truth and the tracker's answer.
  const FrameResult& add(const cv::Mat& image, const FrameTruth& truth, const tracker::Detection& detection,
                         double tracker_ms = 0.0);
  EvaluatedSequence finish();

 private:
  EvaluatedSequence s_;
  int keep_worst_;
  double tracker_ms_total_ = 0.0;
};

// How bad a frame is, for picking frames to show: misses and false alarms
// first (>= 2), then correct frames by their errors relative to the tolerances.
double frame_badness(const FrameResult& r, const MatchTolerance& tol, int image_width);

}  // namespace murk::evaluation
