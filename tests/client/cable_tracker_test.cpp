// The tracker on synthetic frames with a known cable: found within the
// evaluation's tolerances over seeded random cases (with and without lens
// distortion, dark and bright, dim and low-contrast), held through a short
// gap, and not reported on frames without a cable.
#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "murk/client/evaluation/frame_match.h"
#include "murk/client/tracker/cable_tracker.h"
#include "synthetic_frames.h"

using namespace murk;
using murk::synthetic::CableLook;
using murk::synthetic::SceneLook;

namespace {

struct Case {
  SceneLook scene;
  CableLook cable;
};

Case random_case(std::uint64_t seed, bool distorted) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Case c;
  c.scene.seed = seed;
  c.scene.brightness = 0.2 + 0.4 * u(rng);  // dim to mid
  c.scene.noise = 2.0 + 4.0 * u(rng);
  c.scene.ripple_amplitude = 0.1 * u(rng);
  c.scene.ripple_direction = std::numbers::pi * u(rng);
  c.scene.vignetting = 0.5 * u(rng);
  if (distorted) c.scene.distortion = {-0.25 * u(rng), 0.05 * u(rng), 0.002 * (u(rng) - 0.5), 0.002 * (u(rng) - 0.5), 0};
  const auto k = synthetic::intrinsics_of(c.scene);
  c.cable.line = {{k.cx, k.cy}, (u(rng) - 0.5) * 0.5 * c.scene.height, std::numbers::pi * u(rng)};
  c.cable.width_px = (0.02 + 0.06 * u(rng)) * c.scene.width;
  c.cable.contrast = 0.3 + 0.4 * u(rng);
  return c;
}

std::string describe(const Case& c) {
  char s[200];
  std::snprintf(s, sizeof s, "seed %llu: rho %.1f theta %.1f deg width %.1f px contrast %.2f noise %.1f k1 %.3f",
                static_cast<unsigned long long>(c.scene.seed), c.cable.line.rho, c.cable.line.theta * 180 / std::numbers::pi,
                c.cable.width_px, c.cable.contrast, c.scene.noise, c.scene.distortion[0]);
  return s;
}

void expect_found(const Case& c) {
  const auto f = synthetic::draw_frame(c.scene, c.cable, 0, 0.0);
  tracker::CableTracker tracker;
  const auto d = tracker.process(f.image, f.truth.intrinsics, 0.0);
  ASSERT_TRUE(d.detected) << describe(c);
  const auto m = evaluation::match_frame(f.truth, d.centreline, {});
  EXPECT_TRUE(m.correct) << describe(c) << ": offset " << m.offset_px << " px, angle " << m.angle_deg
                         << " deg, overlap " << m.overlap;
  // Well inside the tolerance on clean synthetic edges.
  EXPECT_LT(m.offset_px, 0.02 * c.scene.width) << describe(c);
  EXPECT_LT(m.angle_deg, 2.0) << describe(c);
  EXPECT_NEAR(d.width_px, c.cable.width_px, 0.25 * c.cable.width_px + 2.0) << describe(c);
  EXPECT_GT(d.confidence, 0.3) << describe(c);
}

}  // namespace

TEST(CableTracker, FindsADarkCableInSeededFramesWithoutDistortion) {
  for (std::uint64_t seed = 1; seed <= 8; ++seed) expect_found(random_case(seed, false));
}

TEST(CableTracker, FindsADarkCableThroughLensDistortion) {
  for (std::uint64_t seed = 11; seed <= 18; ++seed) expect_found(random_case(seed, true));
}

TEST(CableTracker, FindsABrightCable) {
  for (std::uint64_t seed = 21; seed <= 24; ++seed) {
    Case c = random_case(seed, seed % 2 == 0);
    c.cable.contrast = -0.6;  // a bright band (a white-sheathed cable)
    expect_found(c);
  }
}

TEST(CableTracker, FindsALowContrastCableInDimWater) {
  // Turbid water: a dim frame where the cable is only 20 % darker than the
  // sand. The veil that lowers the cable's contrast lowers the ripples' too.
  for (std::uint64_t seed = 31; seed <= 34; ++seed) {
    Case c = random_case(seed, true);
    c.scene.brightness = 0.12;
    c.scene.noise = 1.5;
    c.scene.ripple_amplitude *= 0.2 / c.cable.contrast;
    c.cable.contrast = 0.2;
    expect_found(c);
  }
}

TEST(CableTracker, FollowsABentCable) {
  // Seen from high up, a snaking cable bows across the frame: here by 8 % of
  // the width over half of it, either way, at any heading. A straight line
  // through it is 5 degrees or more off at the ends.
  for (std::uint64_t seed = 71; seed <= 76; ++seed) {
    Case c = random_case(seed, seed % 2 == 0);
    c.cable.line.rho *= 0.3;  // the bow stays in the frame
    c.cable.bend = (seed % 3 == 0 ? -1.0 : 1.0) * 4.0 * 0.08 / c.scene.width;
    tracker::CableTracker tracker;
    for (int i = 0; i < 3; ++i) {  // a few frames: the bend must survive the track's filtering
      const auto f = synthetic::draw_frame(c.scene, c.cable, i, 0.1 * i);
      const auto d = tracker.process(f.image, f.truth.intrinsics, 0.1 * i);
      ASSERT_TRUE(d.detected) << describe(c) << " frame " << i;
      const auto m = evaluation::match_frame(f.truth, d.centreline, {});
      EXPECT_TRUE(m.correct) << describe(c) << " frame " << i << ": offset " << m.offset_px << " angle " << m.angle_deg;
      EXPECT_LT(m.offset_px, 0.02 * c.scene.width) << describe(c) << " frame " << i;
    }
  }
}

TEST(CableTracker, ReadsSixteenBitGrayFrames) {
  Case c = random_case(41, true);
  auto f = synthetic::draw_frame(c.scene, c.cable, 0, 0.0);
  cv::Mat gray, gray16;
  cv::cvtColor(f.image, gray, cv::COLOR_BGR2GRAY);
  gray.convertTo(gray16, CV_16U, 257.0);
  tracker::CableTracker tracker;
  const auto d = tracker.process(gray16, f.truth.intrinsics, 0.0);
  ASSERT_TRUE(d.detected);
  EXPECT_TRUE(evaluation::match_frame(f.truth, d.centreline, {}).correct);
}

TEST(CableTracker, HoldsTheTrackThroughAShortGap) {
  // 10 frames/s; the cable drifts across the frame and turns slowly, and is
  // buried (not drawn) for 0.5 s.
  Case c = random_case(51, true);
  c.cable.line.theta = 0.2;
  tracker::CableTracker tracker;
  int held = 0, detected_after = 0;
  for (int i = 0; i < 40; ++i) {
    const double t = 0.1 * i;
    CableLook cable = c.cable;
    cable.line.rho = -40.0 + 12.0 * t;
    cable.line.theta = 0.2 + 0.03 * t;
    const bool buried = i >= 15 && i < 20;
    const auto f = synthetic::draw_frame(c.scene, buried ? std::nullopt : std::optional(cable), i, t);
    const auto d = tracker.process(f.image, f.truth.intrinsics, t);
    if (buried) {
      EXPECT_FALSE(d.detected) << "frame " << i;
      ASSERT_TRUE(d.held) << "frame " << i << ": the track must be held through the gap";
      ++held;
      // The prediction stays on the hidden cable.
      evaluation::FrameTruth hidden = f.truth;
      hidden.centreline = {synthetic::truth_centreline(f.truth.intrinsics, {cable.line, 0.0})};
      hidden.cable_visible = true;
      const auto m = evaluation::match_frame(hidden, d.centreline, {});
      EXPECT_TRUE(m.correct) << "frame " << i << ": offset " << m.offset_px << " angle " << m.angle_deg;
      EXPECT_LT(d.confidence, 1.0);
    } else {
      ASSERT_TRUE(d.detected) << "frame " << i;
      EXPECT_TRUE(evaluation::match_frame(f.truth, d.centreline, {}).correct) << "frame " << i;
      if (i >= 20) ++detected_after;
    }
  }
  EXPECT_EQ(held, 5);
  EXPECT_EQ(detected_after, 20);
}

TEST(CableTracker, DropsTheTrackAfterALongGap) {
  Case c = random_case(52, false);
  tracker::CableTracker tracker;
  const double max_coast = tracker.params().track.max_coast_s;
  auto f = synthetic::draw_frame(c.scene, c.cable, 0, 0.0);
  ASSERT_TRUE(tracker.process(f.image, f.truth.intrinsics, 0.0).detected);
  f = synthetic::draw_frame(c.scene, std::nullopt, 1, 0.1);
  EXPECT_TRUE(tracker.process(f.image, f.truth.intrinsics, 0.1).held);
  f = synthetic::draw_frame(c.scene, std::nullopt, 2, max_coast + 0.2);
  const auto d = tracker.process(f.image, f.truth.intrinsics, max_coast + 0.2);
  EXPECT_FALSE(d.has_centreline()) << "held for longer than max_coast_s";
  EXPECT_FALSE(tracker.tracking());
}

TEST(CableTracker, ReportsNoCableOnCableFreeFrames) {
  // Rippled, noisy, vignetted seabeds without a cable: the ripples are long
  // parallel bands too, but faint and soft-edged. At most 1 false alarm in 40.
  int false_alarms = 0;
  for (std::uint64_t seed = 61; seed <= 100; ++seed) {
    Case c = random_case(seed, seed % 2 == 0);
    c.scene.ripple_amplitude = 0.15;
    const auto f = synthetic::draw_frame(c.scene, std::nullopt, 0, 0.0);
    tracker::CableTracker tracker;
    const auto d = tracker.process(f.image, f.truth.intrinsics, 0.0);
    if (d.detected) ++false_alarms;
  }
  EXPECT_LE(false_alarms, 1);
}
