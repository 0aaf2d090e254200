#pragma once
// The cable tracker: per frame, undistort and equalise, find edges and
// segments, pair them into cable hypotheses, and keep a Kalman track on the
// centreline that predicts the next region of interest and holds the cable
// through short gaps (occlusion, burial, a bad frame).

#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "murk/client/tracker/cable_hypothesis.h"
#include "murk/client/tracker/camera_intrinsics.h"
#include "murk/client/tracker/image_preprocess.h"
#include "murk/client/tracker/line_segments.h"
#include "murk/client/tracker/track_filter.h"
#include "murk/client/tracker/tracker_params.h"

namespace murk::tracker {

struct Detection {
  bool detected = false;  // the image supports a cable in this frame
  bool held = false;      // no support in this frame: the track's prediction
  bool has_centreline() const { return detected || held; }
  // In DISTORTED murk pixel coordinates of the original frame (as the ground
  // truth states its centreline); empty without a centreline.
  std::vector<cv::Point2d> centreline;
  CableCurve curve;            // the same centreline, undistorted pixels (its line: the filtered track)
  double width_px = 0.0;       // band width, undistorted pixels (0 when held)
  double confidence = 0.0;     // in [0, 1]
  double support = 0.0, contrast = 0.0;  // the measurement's evidence (cable_hypothesis.h)
};

class CableTracker {
 public:
  explicit CableTracker(const TrackerParams& p = {});

  // One frame (8/16-bit, gray or BGR) with its intrinsics, at time t seconds.
  Detection process(const cv::Mat& image, const CameraIntrinsics& k, double t);
  // Forget the track (a new sequence).
  void reset();
  bool tracking() const { return filter_.has_value(); }
  const TrackerParams& params() const { return p_; }

 private:
  cv::Mat region_of_interest(const CameraIntrinsics& k) const;
  std::vector<cv::Point2d> distorted_centreline(const CableCurve& c, const CameraIntrinsics& k);

  TrackerParams p_;
  Preprocessor preprocessor_;
  SegmentFinder segments_;
  std::optional<TrackFilter> filter_;
  double last_measured_t_ = 0.0;
  double last_confidence_ = 0.0;
  double last_bend_ = 0.0;
  // The undistorted bounding box of the frame's border, for the intrinsics in use.
  CameraIntrinsics bounds_for_;
  cv::Rect2d bounds_;
};

}  // namespace murk::tracker
