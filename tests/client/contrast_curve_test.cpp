// The detection-rate curve against contrast to noise on hand-made frames.
#include "murk/client/evaluation/contrast_curve.h"

#include <gtest/gtest.h>

using namespace murk::evaluation;

TEST(ContrastCurve, PoolsVisibleFramesIntoOctaves) {
  EvaluatedSequence a, b;
  auto frame = [](TruthKind kind, std::optional<double> cnr, bool correct) {
    FrameResult f;
    f.match.truth = kind;
    f.match.correct = correct;
    f.detected = correct;
    f.contrast_to_noise = cnr;
    return f;
  };
  a.frames = {frame(TruthKind::visible, 0.5, false), frame(TruthKind::visible, 3.0, true),
              frame(TruthKind::visible, 3.9, false), frame(TruthKind::absent, 3.0, true)};
  b.frames = {frame(TruthKind::visible, 2.0, true), frame(TruthKind::visible, 100.0, true),
              frame(TruthKind::visible, std::nullopt, true), frame(TruthKind::marginal, 5.0, true)};
  int unmeasured = 0;
  const auto bins = rates_by_contrast({a, b}, &unmeasured);
  ASSERT_EQ(bins.size(), 8u) << "0-1, 1-2, ... 32-64, 64+";
  EXPECT_EQ(bins[0].visible, 1);
  EXPECT_EQ(*bins[0].detection_rate, 0.0);
  EXPECT_EQ(bins[2].label, "2-4");
  EXPECT_EQ(bins[2].visible, 3) << "2.0 (both sequences pooled), 3.0 and 3.9; not the absent frame";
  EXPECT_DOUBLE_EQ(*bins[2].detection_rate, 2.0 / 3.0);
  EXPECT_FALSE(bins[3].detection_rate.has_value()) << "the marginal frame counts nowhere";
  EXPECT_EQ(bins[7].label, "64+");
  EXPECT_EQ(bins[7].visible, 1);
  EXPECT_EQ(unmeasured, 1);
}
