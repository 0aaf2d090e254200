#pragma once
// A frame drawn for a person: the true centreline in green, the detected one
// in red (dashed when held, not measured), and a caption with the verdict.

#include <opencv2/core.hpp>
#include <vector>

#include "murk/client/evaluation/frame_truth.h"
#include "murk/client/evaluation/sequence_metrics.h"

namespace murk::evaluation {

// image: the frame as read (8/16-bit, gray or BGR); detection in distorted
// pixels. Small frames are enlarged so that the drawing stays legible.
cv::Mat annotate_frame(const cv::Mat& image, const FrameTruth& truth, const std::vector<cv::Point2d>& detection,
                       const FrameResult& result);

}  // namespace murk::evaluation
