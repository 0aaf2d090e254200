// The match of a detected centreline against the truth on hand-made cases
// with exact answers (docs/evaluation.md).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "murk/client/evaluation/frame_match.h"

using namespace murk::evaluation;
using Runs = std::vector<std::vector<cv::Point2d>>;

namespace {
constexpr double width = 320;  // tolerance 16 px

std::vector<cv::Point2d> vertical(double x, double y0, double y1, int n = 11) {
  std::vector<cv::Point2d> v;
  for (int i = 0; i < n; ++i) v.emplace_back(x, y0 + (y1 - y0) * i / (n - 1));
  return v;
}
}  // namespace

TEST(FrameMatch, ParallelOffsetIsTheDistance) {
  const FrameMatch m = match_undistorted({vertical(100, 0, 200)}, vertical(103, -50, 250, 2), width, {});
  EXPECT_EQ(m.truth, TruthKind::visible);
  ASSERT_TRUE(m.overlaps);
  EXPECT_DOUBLE_EQ(m.overlap, 1.0);
  EXPECT_NEAR(m.offset_px, 3.0, 1e-9);
  EXPECT_NEAR(m.angle_deg, 0.0, 1e-6);
  EXPECT_TRUE(m.correct);
}

TEST(FrameMatch, TiltedLineGivesItsMeanDistanceAndAngle) {
  // Through (100, 0) at 3 degrees: distance y tan 3deg, mean over y in (0, 200) = 100 tan 3deg.
  const double tan3 = std::tan(3.0 * std::numbers::pi / 180);
  const FrameMatch m = match_undistorted({vertical(100, 0, 200)}, {{100, 0}, {100 + 200 * tan3, 200}}, width, {});
  EXPECT_NEAR(m.offset_px, 100 * tan3, 1e-6);
  EXPECT_NEAR(m.angle_deg, 3.0, 1e-6);
  EXPECT_TRUE(m.correct);
  const double tan6 = std::tan(6.0 * std::numbers::pi / 180);
  const FrameMatch steep = match_undistorted({vertical(100, 0, 200)}, {{90, 0}, {90 + 200 * tan6, 200}}, width, {});
  EXPECT_NEAR(steep.angle_deg, 6.0, 1e-6);
  EXPECT_FALSE(steep.correct) << "beyond 5 degrees";
}

TEST(FrameMatch, OffsetBeyondFivePercentOfTheWidthIsWrong) {
  EXPECT_TRUE(match_undistorted({vertical(100, 0, 200)}, vertical(115.9, 0, 200, 2), width, {}).correct);
  const FrameMatch m = match_undistorted({vertical(100, 0, 200)}, vertical(116.1, 0, 200, 2), width, {});
  EXPECT_NEAR(m.offset_px, 16.1, 1e-9);
  EXPECT_FALSE(m.correct);
}

TEST(FrameMatch, ShortDetectionCoversTooLittle) {
  // Covers y in [0, 80] of [0, 200]: 102 of the 256 samples.
  const FrameMatch m = match_undistorted({vertical(100, 0, 200)}, vertical(100, 0, 80, 2), width, {});
  EXPECT_NEAR(m.overlap, 102.0 / 256.0, 1e-12);
  EXPECT_NEAR(m.offset_px, 0.0, 1e-9);
  EXPECT_FALSE(m.correct);
}

TEST(FrameMatch, GapsBetweenRunsDoNotCount) {
  const FrameMatch m = match_undistorted({vertical(100, 0, 80), vertical(100, 120, 200)}, vertical(102, 0, 200, 2),
                                         width, {});
  EXPECT_DOUBLE_EQ(m.overlap, 1.0);
  EXPECT_NEAR(m.offset_px, 2.0, 1e-9);
  EXPECT_TRUE(m.correct);
}

TEST(FrameMatch, CrossingDetectionDoesNotOverlap) {
  const FrameMatch m = match_undistorted({vertical(100, 0, 200)}, {{0, 100}, {320, 100}}, width, {});
  EXPECT_FALSE(m.correct);
  EXPECT_LT(m.overlap, 0.01);
}

TEST(FrameMatch, ShortTruthIsMarginalAndNoTruthAbsent) {
  EXPECT_EQ(match_undistorted({vertical(100, 0, 10)}, vertical(100, 0, 10, 2), width, {}).truth, TruthKind::marginal);
  EXPECT_FALSE(match_undistorted({vertical(100, 0, 10)}, vertical(100, 0, 10, 2), width, {}).correct);
  EXPECT_EQ(match_undistorted({}, vertical(100, 0, 10, 2), width, {}).truth, TruthKind::absent);
  EXPECT_FALSE(match_undistorted({vertical(100, 0, 200)}, {}, width, {}).overlaps);
}

TEST(FrameMatch, MeasuresInUndistortedPixels) {
  // A straight line in undistorted pixels bends in the frame; undistorted
  // again, a parallel detection 4 px away measures 4 px.
  FrameTruth t;
  t.intrinsics = {320, 240, 230, 230, 160, 120, {-0.25, 0.06, 0, 0, 0}};
  t.cable_visible = true;
  t.centreline = {murk::tracker::distort_pixels(t.intrinsics, vertical(60, 10, 230, 23))};
  const auto detection = murk::tracker::distort_pixels(t.intrinsics, vertical(64, 0, 240, 25));
  const FrameMatch m = match_frame(t, detection, {});
  EXPECT_NEAR(m.offset_px, 4.0, 1e-3);
  EXPECT_NEAR(m.angle_deg, 0.0, 1e-3);
  EXPECT_TRUE(m.correct);
}

namespace {
// A version-2 truth: the followed cable (label 1) down x = 100, the other (label 2) down x = 250;
// no lens distortion, so pixels are as given.
FrameTruth two_cables(bool followed_seen) {
  FrameTruth t;
  t.version = 2;
  t.intrinsics.width = 320;
  t.intrinsics.height = 240;
  t.intrinsics.fx = t.intrinsics.fy = 200;
  t.intrinsics.cx = 160;
  t.intrinsics.cy = 120;
  t.followed_label = 1;
  CableTruth ours{"export", 1, followed_seen, {}, std::nullopt};
  ours.runs.push_back({followed_seen ? CableCover::exposed : CableCover::buried, followed_seen, 0.0, 2.0, vertical(100, 0, 200)});
  CableTruth other{"telecom", 2, true, {}, std::nullopt};
  other.runs.push_back({CableCover::exposed, true, 0.0, 2.0, vertical(250, 0, 200)});
  t.cables = {ours, other};
  if (followed_seen) t.centreline = {vertical(100, 0, 200)};
  t.cable_visible = followed_seen;
  return t;
}
}  // namespace

TEST(FrameMatch, ADetectionOfAnotherCableIsAConfusion) {
  const FrameTruth t = two_cables(true);
  const auto on_other = vertical(252, 0, 200, 2);
  const FrameMatch m = match_frame(t, on_other, {});
  EXPECT_FALSE(m.correct);
  const OtherMatch o = match_others(t, m, on_other, {});
  EXPECT_TRUE(o.other_cable_visible);
  EXPECT_EQ(o.confused_with, "telecom");
  const auto on_ours = vertical(101, 0, 200, 2);
  EXPECT_EQ(match_others(t, match_frame(t, on_ours, {}), on_ours, {}).confused_with, "") << "the followed cable found";
}

TEST(FrameMatch, AHeldTrackOnTheBuriedLineIsHeldThroughBurial) {
  const FrameTruth t = two_cables(false);
  const auto along = vertical(104, 0, 200, 2);
  const FrameMatch m = match_frame(t, along, {});
  EXPECT_EQ(m.truth, TruthKind::absent) << "nothing of the followed cable is seen";
  const OtherMatch o = match_others(t, m, along, {});
  EXPECT_TRUE(o.burial);
  EXPECT_TRUE(o.on_buried_line);
  const auto off = vertical(140, 0, 200, 2);  // 40 px off: beyond 5 % of 320
  EXPECT_FALSE(match_others(t, match_frame(t, off, {}), off, {}).on_buried_line);
  EXPECT_TRUE(match_others(t, m, {}, {}).burial) << "a burial frame whether or not anything is reported";
}
