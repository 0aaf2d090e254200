// The truth file is a contract between murk (core/render/truth_file.h writes
// it) and every user's evaluation code (the client's parser reads it): what
// one writes, the other reads, field for field, and version-1 files still read.
#include <gtest/gtest.h>

#include "murk/client/evaluation/frame_truth.h"
#include "murk/core/render/truth_file.h"

using namespace murk;

TEST(TruthContract, TheClientReadsWhatMurkWrites) {
  render::GroundTruth t;
  t.index = 7;
  t.pose.t = 3.5;
  t.intrinsics = render::Intrinsics::from_fov(64, 48, 70.0);
  t.followed_label = 2;
  t.cable_visible = true;
  t.centreline = {{{1.5, 2.5}, {3.5, 4.5}}};
  render::CableTruth a;
  a.id = "telecom \"B\"";  // quoted in the file
  a.label = 1;
  render::CableTruth b;
  b.id = "export";
  b.label = 2;
  b.visible = true;
  b.runs.push_back({scene::CableCover::exposed, true, 0.0, 1.25, {{1.5, 2.5}, {3.5, 4.5}}});
  b.runs.push_back({scene::CableCover::partly_covered, true, 1.25, 2.0, {{3.5, 4.5}, {5.5, 6.5}}});
  b.runs.push_back({scene::CableCover::buried, false, 2.0, 3.0, {{5.5, 6.5}, {7.5, 8.5}}});
  b.contrast = render::CableContrast{0.1, 0.4, 0.01, 30.0, 12, 200};
  t.cables = {a, b};
  const evaluation::FrameTruth r = evaluation::parse_frame_truth(render::truth_json(t), "truth.json");
  EXPECT_EQ(r.version, render::kTruthVersion);
  EXPECT_EQ(r.version, evaluation::kNewestTruthVersion) << "the client reads the version murk writes";
  EXPECT_EQ(r.index, 7);
  EXPECT_EQ(r.t, 3.5);
  EXPECT_EQ(r.intrinsics.width, 64);
  EXPECT_TRUE(r.cable_visible);
  ASSERT_EQ(r.centreline.size(), 1u);
  ASSERT_EQ(r.cables.size(), 2u);
  EXPECT_EQ(r.cables[0].id, "telecom \"B\"");
  EXPECT_FALSE(r.cables[0].contrast_to_noise.has_value());
  ASSERT_NE(r.followed(), nullptr);
  EXPECT_EQ(r.followed()->id, "export");
  EXPECT_EQ(*r.followed()->contrast_to_noise, 30.0);
  ASSERT_EQ(r.followed()->runs.size(), 3u);
  EXPECT_EQ(r.followed()->runs[1].cover, evaluation::CableCover::partly_covered);
  EXPECT_EQ(r.followed()->runs[2].cover, evaluation::CableCover::buried);
  EXPECT_FALSE(r.followed()->runs[2].seen);
  EXPECT_EQ(r.followed()->runs[2].s_end_m, 3.0);
  EXPECT_EQ(r.followed()->runs[2].points[1], cv::Point2d(7.5, 8.5));
}

TEST(TruthContract, AFrameWithoutCablesHasNoFollowedCable) {
  render::GroundTruth t;
  const evaluation::FrameTruth r = evaluation::parse_frame_truth(render::truth_json(t), "truth.json");
  EXPECT_EQ(r.followed(), nullptr);
  EXPECT_TRUE(r.cables.empty());
  EXPECT_FALSE(r.cable_visible);
}
