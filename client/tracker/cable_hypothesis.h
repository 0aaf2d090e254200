#pragma once
// Cable hypotheses: a cable seen from above is a band, darker or brighter
// than the seabed, between two long, near-parallel edges of opposite sense.
// Each pair of segments that could be such a band is checked against the
// image along the whole line: the fraction of the line where the band stands
// out from both sides is its support.

#include <opencv2/core.hpp>
#include <vector>

#include "murk/client/tracker/cable_line.h"
#include "murk/client/tracker/image_preprocess.h"
#include "murk/client/tracker/line_segments.h"
#include "murk/client/tracker/tracker_params.h"

namespace murk::tracker {

struct BandEvidence {
  double support = 0.0;   // fraction of the centreline's in-frame samples where the band is seen
  double contrast = 0.0;  // median Weber contrast of those samples, in units of the seabed's texture at the band's scale
  double weber = 0.0;     // ... the same, as a Weber contrast
  double t0 = 0.0, t1 = 0.0;  // the line's in-frame extent (CableLine::at)
};

struct CableHypothesis {
  // The centreline's tangent where it passes the origin (CableLine::at(0)),
  // undistorted murk pixels: what the track filter follows.
  CableLine line;
  double bend = 0.0;      // CableCurve::bend
  double width = 0.0;     // between the edges, pixels
  bool dark = true;       // darker than the seabed
  BandEvidence evidence;
  CableCurve curve() const { return {line, bend}; }
  double score() const { return evidence.support * evidence.contrast; }
};

// Samples the band of `width` along the centreline in the working image;
// contrasts relative to the texture at texture_scale x width.
BandEvidence measure_band(const WorkingImage& w, const CableCurve& centreline, double width, bool dark,
                          double band_contrast, double texture_scale);

// Every plausible band from pairs of segments, best score first, near-duplicates removed.
std::vector<CableHypothesis> find_hypotheses(const std::vector<Segment>& segments, const WorkingImage& w,
                                             const cv::Point2d& origin, const CableParams& p);

}  // namespace murk::tracker
