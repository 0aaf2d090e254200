#pragma once
// Per-frame results of a sequence and the figures over it (docs/evaluation.md):
// detection rate over frames with a visible cable, false-alarm rate over
// frames without one, offset and angle errors (mean, 95th percentile), track
// losses and the time to re-acquire.

#include <optional>
#include <vector>

#include "murk/client/evaluation/frame_match.h"

namespace murk::evaluation {

struct FrameResult {
  int index = 0;
  double t = 0.0;
  bool detected = false;  // the tracker measured a centreline in this frame
  bool held = false;      // it reported its track's prediction
  double confidence = 0.0;
  FrameMatch match;  // against the followed cable's seen centreline
  OtherMatch other;  // other cables and the followed cable's buried line (version-2 truth)
  std::optional<double> contrast_to_noise;  // the followed cable's, when it is in the frame
  bool has_centreline() const { return detected || held; }
  // The centreline is another cable's (with one, measured or held).
  bool confusion() const { return has_centreline() && !other.confused_with.empty(); }
  // The centreline stays on the followed cable's buried line.
  bool held_through_burial() const { return has_centreline() && other.on_buried_line; }
};

struct Reacquisition {
  int lost_index = 0;        // the first frame (visible cable) no longer found correctly
  int found_index = -1;      // the next frame found correctly; -1: never
  int frames = 0;            // found_index - lost_index
  double seconds = 0.0;      // t(found) - t(lost)
};

struct SequenceMetrics {
  int frames = 0, visible = 0, absent = 0, marginal = 0;
  int correct = 0;                  // visible frames with a correct centreline (measured or held)
  int correct_held = 0;             // ... of them held, not measured
  int false_alarms = 0;             // absent frames with a measured centreline on no cable's line
  int held_on_absent = 0;           // absent frames with a held prediction on no cable's line (not a false alarm)
  // Confusions: visible or absent frames whose centreline is another cable's
  // (not a false alarm; a miss when the followed cable is visible).
  int confusions = 0, other_cable_frames = 0;   // ... and frames with another cable seen
  // Absent frames with the followed cable's buried line in view, and those
  // whose centreline stays within tolerance of it (not a false alarm).
  int burial_frames = 0, held_through_burial = 0;
  std::optional<double> confusion_rate;            // confusions / other_cable_frames
  std::optional<double> held_through_burial_rate;  // held_through_burial / burial_frames
  std::optional<double> detection_rate;    // correct / visible
  std::optional<double> false_alarm_rate;  // false_alarms / absent
  // Errors over visible frames whose centreline overlaps the truth.
  int error_frames = 0;
  double offset_mean_px = 0, offset_p95_px = 0, angle_mean_deg = 0, angle_p95_deg = 0;
  // From the first visible frame to the first correct one; empty if never found.
  std::optional<int> acquisition_frames;
  std::optional<double> acquisition_s;
  std::vector<Reacquisition> losses;
  int reacquired = 0;
  double reacquire_mean_frames = 0, reacquire_max_frames = 0, reacquire_mean_s = 0, reacquire_max_s = 0;
};

// Frames in sequence order.
SequenceMetrics compute_metrics(const std::vector<FrameResult>& frames);

// The p-quantile (p in [0, 1]) with linear interpolation between order
// statistics at rank p (n - 1), as numpy's default; 0 for no values.
double percentile(std::vector<double> values, double p);

}  // namespace murk::evaluation
