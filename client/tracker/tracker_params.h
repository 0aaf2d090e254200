#pragma once
// The cable tracker's parameters (defaults documented in client/tracker/default.yaml).
// Lengths are fractions of the image width, so one parameter set serves every
// resolution; nothing here refers to particular frames.

#include <string>

namespace murk::tracker {

enum class Channel { luma, red, green, blue };
enum class Polarity { dark, bright, either };

struct PreprocessParams {
  Channel channel = Channel::green;  // blue-green water: green carries the most contrast
  double clahe_clip = 2.5;           // CLAHE clip limit
  int clahe_tiles = 6;               // tiles across the width (and as many as fit down)
  double blur_sigma = 0.004;         // Gaussian blur of the frame, of width
};

struct SegmentParams {
  double lsd_scale = 0.8;        // LSD works on the image scaled by this (its own default)
  double min_length = 0.08;      // shortest segment after merging, of width
  int max_segments = 80;         // the longest ones are kept
  double merge_angle_deg = 2.0;  // collinear fragments closer than this merge
  double merge_distance = 0.006; // ... and nearer each other's line than this, of width
  double merge_gap = 0.3;        // ... across gaps up to this, of width (a ragged edge breaks into fragments)
};

struct CableParams {
  double min_width = 0.01, max_width = 0.2;  // band width between the two edges, of width
  double parallel_deg = 6.0;                 // the two edges' largest angle
  double max_bend = 0.1;                     // the centreline may bow this far over half the frame, of width (0: straight)
  double pair_overlap = 0.25;                // the edges overlap by this much of the shorter one
  Polarity polarity = Polarity::either;      // dark or bright band
  // A point along a candidate supports it when the band's Weber contrast
  // with both sides exceeds band_contrast times the seabed's texture at
  // texture_scale times the band's width (WorkingImage::texture: the 10-90 %
  // spread of the seabed's relative brightness).
  double band_contrast = 0.5;
  double texture_scale = 2.0;
  // A cable stands out: its median contrast over the supporting points
  // reaches min_contrast (texture units), or its median Weber contrast
  // reaches min_weber, whatever the texture (where uneven lamp light
  // inflates it): murk's rippled sand shades bands of at most 0.12, ripples
  // of +-15 % reach 0.26, a dark cable on sand in clear water 0.3-0.8.
  // 0 turns the second test off.
  double min_contrast = 1.0;
  double min_weber = 0.3;
  double acquire_support = 0.5;   // supported fraction of the centreline to start a track
  double track_support = 0.3;     // ... and to update a running one (partly hidden cables)
};

struct TrackParams {
  double offset_noise = 0.006;         // measurement standard deviation, of width
  double angle_noise_deg = 1.5;
  double offset_accel = 0.1;           // process noise: acceleration of the offset, of width per s^2
  double angle_accel_deg = 10.0;       // ... and of the angle, deg per s^2
  double initial_offset_rate = 0.3;    // a new track's rate uncertainty, of width per s
  double initial_angle_rate_deg = 30.0;
  double gate = 13.8;                  // Mahalanobis gate (chi-square, 2 dof: 99.9 %)
  double max_coast_s = 1.5;            // hold a track this long without a measurement
  double roi_margin = 0.04;            // region of interest around the prediction, of width, plus 3 sigma
  int polyline_points = 17;            // points of the reported centreline
};

struct TrackerParams {
  PreprocessParams preprocess;
  SegmentParams segments;
  CableParams cable;
  TrackParams track;
};

// Throw murk::scene::SceneError naming each bad key ("cable.max_width: must be ...").
TrackerParams load_tracker_params_file(const std::string& path);
TrackerParams load_tracker_params_string(const std::string& yaml, const std::string& source = "<tracker params>");

}  // namespace murk::tracker
