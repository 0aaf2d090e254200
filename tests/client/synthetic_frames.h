#pragma once
// Synthetic underwater frames for the tracker's tests, drawn with OpenCV: a
// dim blue-green seabed with sand ripples, vignetting and sensor noise, and
// optionally a cable (a dark or bright band along a known line), seen through
// a lens with Brown-Conrady distortion. The truth is stated as `murk render`
// states it: the centreline in distorted pixels.

#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>

#include "murk/client/evaluation/frame_truth.h"
#include "murk/client/tracker/cable_line.h"

namespace murk::synthetic {

struct SceneLook {
  int width = 320, height = 240;
  double fov_deg = 70.0;
  std::array<double, 5> distortion{};  // k1, k2, p1, p2, k3
  double brightness = 0.5;      // mean seabed level, 0..1 of full scale
  double ripple_amplitude = 0.08;  // relative
  double ripple_wavelength = 0.12;  // of the width
  double ripple_direction = 0.5;    // radians
  double vignetting = 0.4;      // 0 none .. 1 cos^4
  double noise = 4.0;           // Gaussian noise, 8-bit grey levels
  std::uint64_t seed = 1;
};

struct CableLook {
  tracker::CableLine line;      // undistorted pixels, origin at the principal point
  double bend = 0.0;            // tracker::CableCurve::bend: a gently bent cable
  double width_px = 12.0;
  double contrast = 0.5;        // the band is (1 - contrast) x the seabed; negative: brighter
};

struct SyntheticFrame {
  cv::Mat image;                // 8-bit BGR
  evaluation::FrameTruth truth;
};

tracker::CameraIntrinsics intrinsics_of(const SceneLook& s);

// cable: nullopt for a cable-free frame (or a buried cable: drawn nowhere).
SyntheticFrame draw_frame(const SceneLook& s, const std::optional<CableLook>& cable, int index, double t);

// The truth a frame would state for the centreline if the cable were visible.
std::vector<cv::Point2d> truth_centreline(const tracker::CameraIntrinsics& k, const tracker::CableCurve& centreline);

}  // namespace murk::synthetic
