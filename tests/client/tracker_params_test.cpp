#include <gtest/gtest.h>

#include "murk/client/tracker/tracker_params.h"
#include "murk/core/scene/diagnostics.h"

using namespace murk::tracker;

namespace {
std::string errors_of(const std::string& yaml) {
  try {
    load_tracker_params_string(yaml, "p.yaml");
  } catch (const murk::scene::SceneError& e) {
    return e.report();
  }
  return "";
}
}  // namespace

TEST(TrackerParams, DefaultFileStatesTheBuiltInDefaults) {
  const TrackerParams f = load_tracker_params_file(std::string(MURK_SOURCE_DIR) + "/client/tracker/default.yaml");
  const TrackerParams d;
  EXPECT_EQ(f.preprocess.channel, d.preprocess.channel);
  EXPECT_EQ(f.preprocess.clahe_clip, d.preprocess.clahe_clip);
  EXPECT_EQ(f.preprocess.clahe_tiles, d.preprocess.clahe_tiles);
  EXPECT_EQ(f.preprocess.blur_sigma, d.preprocess.blur_sigma);
  EXPECT_EQ(f.cable.texture_scale, d.cable.texture_scale);
  EXPECT_EQ(f.segments.lsd_scale, d.segments.lsd_scale);
  EXPECT_EQ(f.segments.min_length, d.segments.min_length);
  EXPECT_EQ(f.segments.max_segments, d.segments.max_segments);
  EXPECT_EQ(f.segments.merge_angle_deg, d.segments.merge_angle_deg);
  EXPECT_EQ(f.segments.merge_distance, d.segments.merge_distance);
  EXPECT_EQ(f.segments.merge_gap, d.segments.merge_gap);
  EXPECT_EQ(f.cable.min_width, d.cable.min_width);
  EXPECT_EQ(f.cable.max_width, d.cable.max_width);
  EXPECT_EQ(f.cable.parallel_deg, d.cable.parallel_deg);
  EXPECT_EQ(f.cable.max_bend, d.cable.max_bend);
  EXPECT_EQ(f.cable.pair_overlap, d.cable.pair_overlap);
  EXPECT_EQ(f.cable.polarity, d.cable.polarity);
  EXPECT_EQ(f.cable.band_contrast, d.cable.band_contrast);
  EXPECT_EQ(f.cable.acquire_support, d.cable.acquire_support);
  EXPECT_EQ(f.cable.min_contrast, d.cable.min_contrast);
  EXPECT_EQ(f.cable.min_weber, d.cable.min_weber);
  EXPECT_EQ(f.cable.track_support, d.cable.track_support);
  EXPECT_EQ(f.track.offset_noise, d.track.offset_noise);
  EXPECT_EQ(f.track.angle_noise_deg, d.track.angle_noise_deg);
  EXPECT_EQ(f.track.offset_accel, d.track.offset_accel);
  EXPECT_EQ(f.track.angle_accel_deg, d.track.angle_accel_deg);
  EXPECT_EQ(f.track.initial_offset_rate, d.track.initial_offset_rate);
  EXPECT_EQ(f.track.initial_angle_rate_deg, d.track.initial_angle_rate_deg);
  EXPECT_EQ(f.track.gate, d.track.gate);
  EXPECT_EQ(f.track.max_coast_s, d.track.max_coast_s);
  EXPECT_EQ(f.track.roi_margin, d.track.roi_margin);
  EXPECT_EQ(f.track.polyline_points, d.track.polyline_points);
}

TEST(TrackerParams, ReadsValuesAndKeepsDefaultsForTheRest) {
  const TrackerParams p = load_tracker_params_string("preprocess: {channel: luma}\ncable: {polarity: dark, max_width: 0.3}\n");
  EXPECT_EQ(p.preprocess.channel, Channel::luma);
  EXPECT_EQ(p.cable.polarity, Polarity::dark);
  EXPECT_EQ(p.cable.max_width, 0.3);
  EXPECT_EQ(p.track.gate, TrackerParams{}.track.gate);
  EXPECT_NO_THROW(load_tracker_params_string(""));
}

TEST(TrackerParams, NamesEveryBadKey) {
  const std::string r = errors_of(
      "cable:\n  max_widht: 0.3\n  polarity: darker\ntrack:\n  gate: -1\npreprocess:\n  clahe_tiles: 0.5\nsegment: {}\n");
  EXPECT_NE(r.find("p.yaml:2: cable.max_widht: unknown key (did you mean \"max_width\"?)"), std::string::npos) << r;
  EXPECT_NE(r.find("p.yaml:3: cable.polarity: must be one of dark, bright, either, got \"darker\""), std::string::npos) << r;
  EXPECT_NE(r.find("track.gate: must be in (0"), std::string::npos) << r;
  EXPECT_NE(r.find("preprocess.clahe_tiles: must be"), std::string::npos) << r;
  EXPECT_NE(r.find("segment: unknown key (did you mean \"segments\"?)"), std::string::npos) << r;
  EXPECT_NE(errors_of("cable: {min_width: 0.3, max_width: 0.2}").find("cable.max_width: must exceed min_width"),
            std::string::npos);
}
