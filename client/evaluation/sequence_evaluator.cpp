#include "murk/client/evaluation/sequence_evaluator.h"

#include <algorithm>

#include "murk/client/evaluation/frame_annotation.h"

namespace murk::evaluation {

SequenceEvaluator::SequenceEvaluator(std::string name, SequenceLabels labels, MatchTolerance tolerance, int keep_worst)
    : keep_worst_(keep_worst) {
  s_.name = std::move(name);
  s_.labels = std::move(labels);
  s_.tolerance = tolerance;
}

double frame_badness(const FrameResult& r, const MatchTolerance& tol, int image_width) {
  switch (r.match.truth) {
    case TruthKind::absent: return r.detected && !r.held_through_burial() ? 2.0 : 0.0;
    case TruthKind::marginal: return 0.0;
    case TruthKind::visible: break;
  }
  if (!r.has_centreline()) return 3.0;
  const double errors = r.match.offset_px / (tol.offset_fraction * image_width) + r.match.angle_deg / tol.angle_deg;
  if (!r.match.correct) return 2.0 + std::min(errors, 1.0) * 0.5;
  return std::min(errors, 2.0);
}

const FrameResult& SequenceEvaluator::add(const cv::Mat& image, const FrameTruth& truth,
                                          const tracker::Detection& detection, double tracker_ms) {
  FrameResult r;
  r.index = truth.index;
  r.t = truth.t;
  r.detected = detection.detected;
  r.held = detection.held;
  r.confidence = detection.confidence;
  const std::vector<cv::Point2d> line = detection.has_centreline() ? detection.centreline : std::vector<cv::Point2d>{};
  r.match = match_frame(truth, line, s_.tolerance);
  r.other = match_others(truth, r.match, line, s_.tolerance);
  if (const CableTruth* f = truth.followed()) r.contrast_to_noise = f->contrast_to_noise;
  s_.image_width = truth.intrinsics.width;
  s_.image_height = truth.intrinsics.height;
  tracker_ms_total_ += tracker_ms;
  s_.frames.push_back(r);
  const double badness = frame_badness(r, s_.tolerance, truth.intrinsics.width);
  auto& worst = s_.worst_frames;
  const bool room = int(worst.size()) < keep_worst_;
  if (keep_worst_ > 0 && badness > 0 && (room || badness > worst.back().badness)) {
    if (!room) worst.pop_back();
    AnnotatedFrame a{r.index, badness, annotate_frame(image, truth, detection.centreline, r)};
    worst.insert(std::upper_bound(worst.begin(), worst.end(), badness,
                                  [](double b, const AnnotatedFrame& f) { return b > f.badness; }),
                 std::move(a));
  }
  return s_.frames.back();
}

EvaluatedSequence SequenceEvaluator::finish() {
  s_.metrics = compute_metrics(s_.frames);
  s_.tracker_ms_per_frame = s_.frames.empty() ? 0.0 : tracker_ms_total_ / double(s_.frames.size());
  return std::move(s_);
}

}  // namespace murk::evaluation
