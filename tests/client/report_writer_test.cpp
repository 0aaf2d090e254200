// The report over hand-made sequences: pooled rates by water and altitude,
// every file written and parseable.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "murk/client/evaluation/report_writer.h"

using namespace murk::evaluation;
namespace fs = std::filesystem;

namespace {
// A sequence with `visible` frames of which `correct` are found, and `absent` frames with `alarms` false alarms.
EvaluatedSequence sequence(const std::string& name, const std::string& water, double altitude, int visible, int correct,
                           int absent, int alarms) {
  EvaluatedSequence s;
  s.name = name;
  s.labels.scene = "test";
  s.labels.water = water;
  s.labels.altitude_m = altitude;
  s.image_width = 320;
  s.image_height = 240;
  int i = 0;
  for (int k = 0; k < visible; ++k, ++i) {
    FrameResult f;
    f.index = i;
    f.t = 0.5 * i;
    f.match.truth = TruthKind::visible;
    f.detected = k < correct;
    f.match.overlaps = f.detected;
    f.match.correct = f.detected;
    f.match.offset_px = 2.0;
    s.frames.push_back(f);
  }
  for (int k = 0; k < absent; ++k, ++i) {
    FrameResult f;
    f.index = i;
    f.t = 0.5 * i;
    f.detected = k < alarms;
    s.frames.push_back(f);
  }
  s.metrics = compute_metrics(s.frames);
  AnnotatedFrame a;
  a.index = 0;
  a.badness = 3;
  a.image = cv::Mat(48, 64, CV_8UC3, cv::Scalar(10, 20, 30));
  s.worst_frames.push_back(a);
  return s;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

TEST(ReportWriter, PoolsRatesByGroup) {
  const std::vector<EvaluatedSequence> seqs = {sequence("a", "coastal", 3, 10, 8, 0, 0),
                                               sequence("b", "coastal", 1.5, 30, 15, 10, 1),
                                               sequence("c", "clear_ocean", 3, 10, 10, 10, 0)};
  const auto water = rates_by_water(seqs);
  ASSERT_EQ(water.size(), 2u);
  EXPECT_EQ(water[0].label, "coastal");
  EXPECT_EQ(water[0].sequences, 2);
  EXPECT_DOUBLE_EQ(*water[0].detection_rate, 23.0 / 40.0) << "pooled over frames, not a mean of rates";
  EXPECT_DOUBLE_EQ(*water[0].false_alarm_rate, 0.1);
  const auto altitude = rates_by_altitude(seqs);
  ASSERT_EQ(altitude.size(), 2u);
  EXPECT_EQ(altitude[0].label, "1.5 m") << "by increasing altitude";
  EXPECT_DOUBLE_EQ(*altitude[1].detection_rate, 18.0 / 20.0);
  EXPECT_DOUBLE_EQ(*overall_rate(seqs).detection_rate, 33.0 / 50.0);
}

TEST(ReportWriter, WritesEveryFile) {
  const fs::path dir = fs::temp_directory_path() / ("murk_report_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::vector<EvaluatedSequence> seqs = {sequence("clear run", "clear_ocean", 2, 4, 4, 2, 0),
                                               sequence("clear run", "turbid_harbor", 5, 4, 1, 2, 1)};
  ReportOptions options;
  options.worst_sequences = 1;
  const auto files = write_report(seqs, dir.string(), options);
  for (const auto& f : files) EXPECT_TRUE(fs::exists(dir / f)) << f;
  for (const char* f : {"summary.md", "summary.json", "sequences.csv", "sequences/clear_run.json",
                        "sequences/clear_run-2.csv", "plots/detection_vs_water.png", "plots/detection_vs_altitude.png"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  EXPECT_TRUE(fs::exists(dir / "worst/clear_run-2/frame_00000.png")) << "the worst sequence's frames";
  EXPECT_FALSE(fs::exists(dir / "worst/clear_run")) << "only one sequence asked for";
  const auto summary = nlohmann::json::parse(read(dir / "summary.json"));
  EXPECT_DOUBLE_EQ(summary["overall"]["detection_rate"].get<double>(), 5.0 / 8.0);
  EXPECT_EQ(summary["sequences"].size(), 2u);
  EXPECT_DOUBLE_EQ(summary["sequences"][1]["metrics"]["false_alarm_rate"].get<double>(), 0.5);
  const auto one = nlohmann::json::parse(read(dir / "sequences/clear_run-2.json"));
  EXPECT_EQ(one["frames"].size(), 6u);
  EXPECT_EQ(one["labels"]["water"], "turbid_harbor");
  const std::string csv = read(dir / "sequences.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  EXPECT_NE(read(dir / "summary.md").find("detection rate 0.625"), std::string::npos);
  const cv::Mat plot = cv::imread((dir / "plots/detection_vs_water.png").string());
  EXPECT_FALSE(plot.empty());
  fs::remove_all(dir);
}
