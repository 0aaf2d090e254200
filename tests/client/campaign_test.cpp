// The campaign loader on the shipped example and on broken campaigns, and the
// sequences it expands to.
#include <gtest/gtest.h>

#include "murk/client/evaluation/campaign.h"
#include "murk/core/scene/diagnostics.h"
#include "murk/core/scene/render_desc.h"
#include "murk/core/scene/scene_loader.h"

using namespace murk;
using namespace murk::evaluation;

namespace {
const std::string root = MURK_SOURCE_DIR;

std::string errors_of(const std::string& yaml) {
  try {
    expand_campaign(load_campaign_string(yaml, "c.yaml", root + "/scenes/campaigns"));
  } catch (const scene::SceneError& e) {
    return e.report();
  }
  return "";
}
}  // namespace

TEST(Campaign, ExampleExpandsToEveryCombination) {
  const Campaign c = load_campaign_file(root + "/scenes/campaigns/example.yaml");
  EXPECT_EQ(c.name, "example");
  EXPECT_EQ(c.waters.size(), 3u);
  EXPECT_EQ(c.altitudes.size(), 3u);
  ASSERT_TRUE(c.tracker_params.has_value());
  const auto seqs = expand_campaign(c);
  ASSERT_EQ(seqs.size(), 3u * 3u * 2u);
  const auto it = std::find_if(seqs.begin(), seqs.end(), [](const SequenceSpec& s) {
    return s.labels.water == "turbid_harbor" && s.labels.altitude_m == 5.0 && s.labels.trajectory == "cross";
  });
  ASSERT_NE(it, seqs.end());
  EXPECT_EQ(it->name, "survey_line-turbid_harbor-5m-cross-lamps-sensor");
  const scene::SceneDesc sc = scene::load_scene_string(it->scene_yaml);
  EXPECT_DOUBLE_EQ(sc.vehicle.position.z(), 5.0);
  EXPECT_NE(it->scene_yaml.find("preset: turbid_harbor"), std::string::npos);
  const scene::RenderDesc rd = scene::load_render_string(it->render_yaml);
  EXPECT_DOUBLE_EQ(rd.trajectory.altitude, 5.0);
  EXPECT_DOUBLE_EQ(rd.camera.full_well_e, 10000.0);
  EXPECT_EQ(rd.camera.seed, 3u) << "the campaign's noise seed";
  EXPECT_EQ(rd.trajectory.kind, scene::TrajectoryKind::crossing_pass);
  EXPECT_EQ(rd.trajectory.cable, "export");
}

TEST(Campaign, LightsChoicesTakeLampsAwayOrAddTheSun) {
  const std::string base = "name: l\nscenes: [../auv_survey.yaml]\ntrajectories: [{name: f, render: ../render/survey_follow_cable.yaml}]\n";
  const auto seqs = expand_campaign(load_campaign_string(
      base + "lights: [{name: sun, vehicle: false, sun: true}, {name: both, sun: true}]\n", "c.yaml",
      root + "/scenes/campaigns"));
  ASSERT_EQ(seqs.size(), 2u);
  const scene::SceneDesc sun_only = scene::load_scene_string(seqs[0].scene_yaml);
  const scene::SceneDesc both = scene::load_scene_string(seqs[1].scene_yaml);
  EXPECT_EQ(sun_only.lights.size(), 1u);
  EXPECT_EQ(both.lights.size(), 3u);
  EXPECT_EQ(seqs[0].labels.lights, "sun");
  EXPECT_EQ(seqs[0].labels.water, "scene (auv_survey)");
}

TEST(Campaign, NamesEveryError) {
  const std::string r = errors_of(
      "name: bad\nscenes: [../auv_survey.yaml, ../nowhere.yaml]\nwaters: [coastal, costal]\naltitudes: [2, -1]\n"
      "trajectories: [{name: f, render: ../render/survey_follow_cable.yaml}, {name: f, render: x.yaml}]\n"
      "lights: [{name: dark, vehicle: false}]\nnoise: [{name: n, read_noise_e: 3}]\nevaluation: {angle_tolerance: 5}\n");
  EXPECT_NE(r.find("c.yaml:2: scenes[1]: no such scene file"), std::string::npos) << r;
  EXPECT_NE(r.find("c.yaml:3: waters[1]: unknown water \"costal\""), std::string::npos) << r;
  EXPECT_NE(r.find("did you mean \"coastal\"?"), std::string::npos) << r;
  EXPECT_NE(r.find("c.yaml:4: altitudes[1]: must be > 0, got -1"), std::string::npos) << r;
  EXPECT_NE(r.find("trajectories[1].render: no such render file"), std::string::npos) << r;
  EXPECT_NE(r.find("trajectories[1].name: repeats \"f\""), std::string::npos) << r;
  EXPECT_NE(r.find("lights[0]: turns every light off"), std::string::npos) << r;
  EXPECT_NE(r.find("noise[0].full_well_e: is needed for read noise"), std::string::npos) << r;
  EXPECT_NE(r.find("evaluation.angle_tolerance: unknown key (did you mean \"angle_tolerance_deg\"?)"), std::string::npos)
      << r;
  EXPECT_NE(errors_of("scenes: [../auv_survey.yaml]\n").find("name: is required"), std::string::npos);
  EXPECT_NE(errors_of("name: x\nscenes: [../auv_survey.yaml]\n").find("trajectories: is required"), std::string::npos);
}

TEST(Campaign, ACombinationMurkWouldRejectIsNamed) {
  // 9 m above the seabed is outside the 5 m deep survey domain.
  const std::string r = errors_of(
      "name: high\nscenes: [../auv_survey.yaml]\naltitudes: [9]\n"
      "trajectories: [{name: f, render: ../render/survey_follow_cable.yaml}]\n");
  EXPECT_NE(r.find("auv_survey-scenewater-9m-f-scene-noise"), std::string::npos) << r;
  EXPECT_NE(r.find("vehicle"), std::string::npos) << r;
}
