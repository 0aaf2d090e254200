// The ground-truth parser on files `murk render` wrote (tests/client/data:
// survey_follow_cable.yaml over scenes/auv_survey.yaml, and a straight pass
// across its cable), and its errors.
#include <gtest/gtest.h>

#include "murk/client/evaluation/frame_truth.h"

using namespace murk::evaluation;

namespace {
const std::string data = std::string(MURK_SOURCE_DIR) + "/tests/client/data/";

std::string error_of(const std::string& json) {
  try {
    parse_frame_truth(json, "t.json");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

const char* valid =
    R"({"index": 3, "t": 1.5, "vehicle": {"position": [0, 0, 2], "world_from_vehicle_wxyz": [1, 0, 0, 0]},
        "camera": {"position": [0.3, 0, 1.9], "world_from_camera_wxyz": [0, 1, 0, 0]},
        "intrinsics": {"width": 64, "height": 48, "fx": 40, "fy": 40, "cx": 32, "cy": 24, "distortion": [0, 0, 0, 0, 0]},
        "cable_visible": true, "centreline": [[[1, 2], [3, 4]], [[5, 6], [7, 8], [9, 10]]]})";
}  // namespace

TEST(FrameTruth, ReadsAFrameWithTheCable) {
  const FrameTruth t = read_frame_truth(data + "follow_cable_truth_00000.json");
  EXPECT_EQ(t.index, 0);
  EXPECT_EQ(t.t, 0.0);
  EXPECT_EQ(t.intrinsics.width, 320);
  EXPECT_EQ(t.intrinsics.height, 240);
  EXPECT_DOUBLE_EQ(t.intrinsics.fx, 228.503681);
  EXPECT_DOUBLE_EQ(t.intrinsics.cx, 160.0);
  EXPECT_DOUBLE_EQ(t.intrinsics.distortion[0], -0.12);
  EXPECT_DOUBLE_EQ(t.intrinsics.distortion[1], 0.03);
  EXPECT_DOUBLE_EQ(t.vehicle_position[0], -6.03721317);
  EXPECT_DOUBLE_EQ(t.world_from_camera_wxyz[1], 0.765704692);
  EXPECT_TRUE(t.cable_visible);
  ASSERT_EQ(t.centreline.size(), 1u);
  ASSERT_EQ(t.centreline[0].size(), 26u);
  EXPECT_DOUBLE_EQ(t.centreline[0][0].x, 196.453235);
  EXPECT_DOUBLE_EQ(t.centreline[0][0].y, 234.186641);
  EXPECT_DOUBLE_EQ(t.centreline[0][25].y, 7.34981369);
}

TEST(FrameTruth, ReadsAFrameWithoutTheCable) {
  const FrameTruth t = read_frame_truth(data + "cross_pass_truth_00000.json");
  EXPECT_FALSE(t.cable_visible);
  EXPECT_TRUE(t.centreline.empty());
  EXPECT_DOUBLE_EQ(t.camera_position[1], -3.5);
}

TEST(FrameTruth, KeepsRunsApart) {
  const FrameTruth t = parse_frame_truth(valid);
  EXPECT_EQ(t.index, 3);
  EXPECT_EQ(t.t, 1.5);
  ASSERT_EQ(t.centreline.size(), 2u);
  EXPECT_EQ(t.centreline[1].size(), 3u);
  EXPECT_EQ(t.centreline[1][2], cv::Point2d(9, 10));
}

TEST(FrameTruth, ErrorsNameTheFileAndKey) {
  std::string j = valid;
  EXPECT_EQ(error_of(std::string(j).replace(j.find("\"fx\": 40"), 8, "\"fx\": \"a\"")),
            "t.json: intrinsics.fx: must be a number, got \"a\"");
  EXPECT_EQ(error_of(std::string(j).replace(j.find("\"cy\": 24, "), 10, "")), "t.json: intrinsics.cy: missing");
  EXPECT_EQ(error_of(std::string(j).replace(j.find("[7, 8]"), 6, "[7]")), "t.json: centreline[1][1]: must be [x, y]");
  EXPECT_EQ(error_of(std::string(j).replace(j.find("[0, 0, 0, 0, 0]"), 15, "[0, 0]")),
            "t.json: intrinsics.distortion: must be a list of 5 numbers");
  EXPECT_EQ(error_of(std::string(j).replace(j.find("true"), 4, "1")), "t.json: cable_visible: must be true or false");
  EXPECT_NE(error_of("{\"index\": ").find("t.json: not JSON"), std::string::npos);
  EXPECT_THROW(read_frame_truth(data + "no_such_file.json"), std::runtime_error);
}

namespace {
// Version 2: the same frame with every cable (docs/render-format.md, truth files).
std::string version2(const std::string& version = "2") {
  std::string j = valid;
  j.insert(1, "\"truth_version\": " + version + ", ");
  j.insert(j.size() - 1, R"(, "followed_cable": {"id": "export", "label": 1},
      "cables": [{"id": "export", "label": 1, "visible": true, "contrast": {"contrast_to_noise": 12.5},
                  "runs": [{"cover": "exposed", "seen": true, "s_m": [0, 2], "points": [[1, 2], [3, 4]]},
                           {"cover": "buried", "seen": false, "s_m": [2, 4], "points": [[3, 4], [5, 6]]}]},
                 {"id": "", "label": 2, "visible": false, "contrast": null, "runs": []}])");
  return j;
}
}  // namespace

TEST(FrameTruth, AVersionOneFileHasNoCables) {
  const FrameTruth t = parse_frame_truth(valid);
  EXPECT_EQ(t.version, 1);
  EXPECT_TRUE(t.cables.empty());
  EXPECT_EQ(t.followed(), nullptr);
  EXPECT_TRUE(t.cable_visible) << "its own fields read as they did";
}

TEST(FrameTruth, ReadsEveryCableOfAVersionTwoFile) {
  const FrameTruth t = parse_frame_truth(version2());
  EXPECT_EQ(t.version, 2);
  ASSERT_EQ(t.cables.size(), 2u);
  ASSERT_NE(t.followed(), nullptr);
  EXPECT_EQ(t.followed()->id, "export");
  EXPECT_EQ(*t.followed()->contrast_to_noise, 12.5);
  ASSERT_EQ(t.cables[0].runs.size(), 2u);
  EXPECT_EQ(t.cables[0].runs[1].cover, CableCover::buried);
  EXPECT_FALSE(t.cables[0].runs[1].seen);
  EXPECT_EQ(t.cables[0].runs[1].s_begin_m, 2.0);
  EXPECT_EQ(t.cables[0].runs[1].points[1], cv::Point2d(5, 6));
  EXPECT_FALSE(t.cables[1].contrast_to_noise.has_value());
}

TEST(FrameTruth, WritesWhatItReads) {
  const FrameTruth t = parse_frame_truth(version2());
  const FrameTruth again = parse_frame_truth(frame_truth_json(t));
  EXPECT_EQ(again.version, 2);
  EXPECT_EQ(again.followed_label, 1);
  ASSERT_EQ(again.cables.size(), 2u);
  EXPECT_EQ(again.cables[0].runs[1].cover, CableCover::buried);
  EXPECT_EQ(again.cables[0].runs[0].points, t.cables[0].runs[0].points);
  EXPECT_EQ(again.centreline, t.centreline);
  EXPECT_EQ(*again.cables[0].contrast_to_noise, 12.5);
  // A version-1 truth is written as a version-2 one without cables.
  const FrameTruth old = parse_frame_truth(frame_truth_json(parse_frame_truth(valid)));
  EXPECT_TRUE(old.cables.empty());
  EXPECT_EQ(old.centreline, parse_frame_truth(valid).centreline);
}

TEST(FrameTruth, VersionTwoErrorsNameTheKey) {
  EXPECT_NE(error_of(version2("3")).find("truth_version: is 3; this client reads versions up to 2"), std::string::npos)
      << error_of(version2("3"));
  std::string bad = version2();
  bad.replace(bad.find("\"buried\""), 8, "\"sunk\"");
  EXPECT_NE(error_of(bad).find("cables[0].runs[1].cover: must be exposed, partly_covered or buried"), std::string::npos)
      << error_of(bad);
  std::string orphan = version2();
  orphan.replace(orphan.find("\"label\": 1}"), 11, "\"label\": 7}");
  EXPECT_NE(error_of(orphan).find("followed_cable.label: names no cable"), std::string::npos) << error_of(orphan);
}
