// The sequence figures on a hand-made sequence with exact answers.
#include <gtest/gtest.h>

#include "murk/client/evaluation/sequence_metrics.h"

using namespace murk::evaluation;

namespace {
enum Out { none, measured, held };

FrameResult frame(int i, TruthKind truth, Out out, bool correct = false, double offset = 0, double angle = 0) {
  FrameResult f;
  f.index = i;
  f.t = 0.5 * i;
  f.detected = out == measured;
  f.held = out == held;
  f.match.truth = truth;
  f.match.overlaps = out != none && truth == TruthKind::visible;
  f.match.offset_px = offset;
  f.match.angle_deg = angle;
  f.match.overlap = 1.0;
  f.match.correct = correct;
  return f;
}
}  // namespace

TEST(SequenceMetrics, HandMadeSequence) {
  using enum TruthKind;
  const std::vector<FrameResult> frames = {
      frame(0, visible, none),                       // not yet acquired
      frame(1, visible, measured, true, 1, 0.5),     // acquired after 1 frame, 0.5 s
      frame(2, visible, measured, true, 2, 1.0),
      frame(3, visible, measured, false, 20, 2.0),   // lost
      frame(4, absent, measured),                    // a false alarm
      frame(5, absent, none),
      frame(6, visible, held, true, 3, 1.5),         // re-acquired (held counts): 3 frames, 1.5 s
      frame(7, visible, measured, true, 4, 2.0),
      frame(8, marginal, measured),                  // counts nowhere
      frame(9, visible, none),                       // lost again
      frame(10, absent, held),                       // held, not a false alarm
      frame(11, visible, none),                      // never re-acquired
  };
  const SequenceMetrics m = compute_metrics(frames);
  EXPECT_EQ(m.frames, 12);
  EXPECT_EQ(m.visible, 8);
  EXPECT_EQ(m.absent, 3);
  EXPECT_EQ(m.marginal, 1);
  EXPECT_EQ(m.correct, 4);
  EXPECT_EQ(m.correct_held, 1);
  ASSERT_TRUE(m.detection_rate.has_value());
  EXPECT_DOUBLE_EQ(*m.detection_rate, 0.5);
  EXPECT_EQ(m.false_alarms, 1);
  EXPECT_EQ(m.held_on_absent, 1);
  EXPECT_DOUBLE_EQ(*m.false_alarm_rate, 1.0 / 3.0);
  // Offsets 1, 2, 20, 3, 4: mean 6; p95 at rank 3.8 of [1 2 3 4 20] = 4 + 0.8 * 16.
  EXPECT_EQ(m.error_frames, 5);
  EXPECT_DOUBLE_EQ(m.offset_mean_px, 6.0);
  EXPECT_DOUBLE_EQ(m.offset_p95_px, 16.8);
  EXPECT_DOUBLE_EQ(m.angle_mean_deg, 1.4);
  EXPECT_DOUBLE_EQ(m.angle_p95_deg, 2.0);
  EXPECT_EQ(m.acquisition_frames, 1);
  EXPECT_DOUBLE_EQ(*m.acquisition_s, 0.5);
  ASSERT_EQ(m.losses.size(), 2u);
  EXPECT_EQ(m.losses[0].lost_index, 3);
  EXPECT_EQ(m.losses[0].found_index, 6);
  EXPECT_EQ(m.losses[0].frames, 3);
  EXPECT_DOUBLE_EQ(m.losses[0].seconds, 1.5);
  EXPECT_EQ(m.losses[1].lost_index, 9);
  EXPECT_EQ(m.losses[1].found_index, -1);
  EXPECT_EQ(m.reacquired, 1);
  EXPECT_DOUBLE_EQ(m.reacquire_mean_frames, 3.0);
  EXPECT_DOUBLE_EQ(m.reacquire_max_s, 1.5);
}

TEST(SequenceMetrics, NoCableMeansNoDetectionRate) {
  const SequenceMetrics m = compute_metrics({frame(0, TruthKind::absent, none), frame(1, TruthKind::absent, none)});
  EXPECT_FALSE(m.detection_rate.has_value());
  EXPECT_DOUBLE_EQ(*m.false_alarm_rate, 0.0);
  EXPECT_FALSE(m.acquisition_frames.has_value());
  EXPECT_TRUE(m.losses.empty());
}

TEST(SequenceMetrics, PercentileInterpolatesBetweenOrderStatistics) {
  EXPECT_DOUBLE_EQ(percentile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(percentile({4, 1, 3, 2}, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(percentile({4, 1, 3, 2}, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(percentile({10, 20}, 0.95), 19.5);
  EXPECT_DOUBLE_EQ(percentile({7}, 0.95), 7.0);
  EXPECT_DOUBLE_EQ(percentile({}, 0.95), 0.0);
}

TEST(SequenceMetrics, ConfusionsAndBurialAreNotFalseAlarms) {
  using enum TruthKind;
  auto confused = [](FrameResult f) {
    f.other.other_cable_visible = true;
    f.other.confused_with = "telecom";
    return f;
  };
  auto buried = [](FrameResult f, bool on_line) {
    f.other.burial = true;
    f.other.on_buried_line = on_line;
    return f;
  };
  auto crossing = [](FrameResult f) {
    f.other.other_cable_visible = true;
    return f;
  };
  const std::vector<FrameResult> frames = {
      frame(0, visible, measured, true),             // correct
      crossing(frame(1, visible, measured, true)),   // correct with the other cable in view: no confusion
      confused(frame(2, visible, measured, false)),  // on the other cable: a miss and a confusion
      confused(frame(3, absent, measured)),          // on the other cable with ours absent: a confusion
      buried(frame(4, absent, held), true),          // held along the buried line
      buried(frame(5, absent, measured), true),      // measured along it (a faint trace): still held through burial
      buried(frame(6, absent, measured), false),     // off the line: a false alarm
      buried(frame(7, absent, held), false),         // held off the line: held on absent
      buried(frame(8, absent, none), true),          // nothing reported: a burial frame, not held
      frame(9, absent, measured),                    // a plain false alarm
  };
  const SequenceMetrics m = compute_metrics(frames);
  EXPECT_EQ(m.visible, 3);
  EXPECT_EQ(m.correct, 2);
  EXPECT_EQ(m.confusions, 2);
  EXPECT_EQ(m.other_cable_frames, 3);
  EXPECT_DOUBLE_EQ(*m.confusion_rate, 2.0 / 3.0);
  EXPECT_EQ(m.absent, 7);
  EXPECT_EQ(m.burial_frames, 5);
  EXPECT_EQ(m.held_through_burial, 2) << "frame 8 reports nothing, so holds nothing";
  EXPECT_DOUBLE_EQ(*m.held_through_burial_rate, 2.0 / 5.0);
  EXPECT_EQ(m.false_alarms, 2) << "frames 6 and 9 only";
  EXPECT_EQ(m.held_on_absent, 1);
  EXPECT_DOUBLE_EQ(*m.false_alarm_rate, 2.0 / 7.0);
}
