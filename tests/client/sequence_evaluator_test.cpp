// The evaluator keeps the worst frames of a sequence, annotated: truth in
// green, detection in red.
#include <gtest/gtest.h>

#include "murk/client/evaluation/sequence_evaluator.h"
#include "synthetic_frames.h"

using namespace murk;

namespace {
tracker::Detection detection_at(const tracker::CameraIntrinsics& k, const tracker::CableLine& line, bool found) {
  tracker::Detection d;
  d.detected = found;
  if (found) d.centreline = synthetic::truth_centreline(k, {line, 0.0});
  return d;
}

int count_colour(const cv::Mat& bgr, const cv::Vec3b& lo, const cv::Vec3b& hi) {
  cv::Mat mask;
  cv::inRange(bgr, lo, hi, mask);
  return cv::countNonZero(mask);
}
}  // namespace

TEST(SequenceEvaluator, KeepsTheWorstFramesAnnotated) {
  synthetic::SceneLook look;
  const auto k = synthetic::intrinsics_of(look);
  synthetic::CableLook cable;
  cable.line = {{k.cx, k.cy}, 0.0, 0.1};
  evaluation::SequenceEvaluator eval("seq", {}, {}, 2);
  // Detections 0, 3, 30 px off and one missing; the 30 px one is wrong.
  const double offsets[] = {0.0, 3.0, 30.0, 0.0};
  for (int i = 0; i < 4; ++i) {
    const auto f = synthetic::draw_frame(look, cable, i, 0.1 * i);
    tracker::CableLine shifted = cable.line;
    shifted.rho += offsets[i];
    const auto& r = eval.add(f.image, f.truth, detection_at(k, shifted, i != 3));
    EXPECT_EQ(r.match.correct, i < 2) << "frame " << i;
  }
  const auto s = eval.finish();
  EXPECT_EQ(s.frames.size(), 4u);
  EXPECT_EQ(s.metrics.correct, 2);
  ASSERT_EQ(s.worst_frames.size(), 2u);
  EXPECT_EQ(s.worst_frames[0].index, 3) << "a miss is the worst";
  EXPECT_EQ(s.worst_frames[1].index, 2);
  const cv::Mat& img = s.worst_frames[1].image;
  EXPECT_EQ(img.type(), CV_8UC3);
  EXPECT_GE(img.cols, 480) << "small frames are enlarged";
  EXPECT_GT(count_colour(img, {0, 200, 0}, {60, 255, 60}), 200) << "the truth in green";
  EXPECT_GT(count_colour(img, {0, 0, 200}, {60, 60, 255}), 200) << "the detection in red";
}

TEST(SequenceEvaluator, BadnessOrdersMissesThenWrongThenCorrect) {
  const evaluation::MatchTolerance tol;
  evaluation::FrameResult miss, wrong, good, absent, alarm;
  miss.match.truth = wrong.match.truth = good.match.truth = evaluation::TruthKind::visible;
  wrong.detected = good.detected = alarm.detected = true;
  wrong.match.offset_px = 40;
  good.match.correct = true;
  good.match.offset_px = 8;
  alarm.match.truth = absent.match.truth = evaluation::TruthKind::absent;
  const int w = 320;
  EXPECT_GT(evaluation::frame_badness(miss, tol, w), evaluation::frame_badness(wrong, tol, w));
  EXPECT_GT(evaluation::frame_badness(wrong, tol, w), evaluation::frame_badness(good, tol, w));
  EXPECT_GT(evaluation::frame_badness(alarm, tol, w), evaluation::frame_badness(good, tol, w));
  EXPECT_EQ(evaluation::frame_badness(absent, tol, w), 0.0);
  EXPECT_DOUBLE_EQ(evaluation::frame_badness(good, tol, w), 0.5);
}
