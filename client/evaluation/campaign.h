#pragma once
// A campaign: every combination of scenes x water types x altitudes x
// trajectories x lights x noise, each one sequence to film and evaluate
// (docs/evaluation.md, example: scenes/campaigns/example.yaml). The loader
// checks the file with key-path errors and expands it into sequences whose
// scene and render files are YAML text, checked by murk's own loaders, ready
// for the service (which takes a scene as YAML) or for `murk solve` and
// `murk render`.

#include <optional>
#include <string>
#include <vector>

#include "murk/client/evaluation/frame_match.h"
#include "murk/client/evaluation/sequence_evaluator.h"

namespace murk::evaluation {

struct TrajectoryChoice {
  std::string name;
  std::string render_path;  // a render file: camera and trajectory
};

struct LightsChoice {
  std::string name;
  bool vehicle = true;  // keep the scene's vehicle-mounted lamps
  bool sun = false;     // keep (or add) a sun and keep any sky; off removes both
};

struct NoiseChoice {
  std::string name;
  double full_well_e = 0.0, read_noise_e = 0.0;  // full_well_e 0: no noise
  unsigned seed = 1;
};

struct Campaign {
  std::string name;
  std::string source;                     // the campaign file
  std::vector<std::string> servers;       // host:port, for the service client
  std::vector<std::string> scenes;        // scene files (resolved against the campaign's folder)
  std::vector<std::string> waters;        // water presets, or "scene": the scene's own water
  std::vector<double> altitudes;          // m above the seabed; empty: the render file's own
  std::vector<TrajectoryChoice> trajectories;
  std::vector<LightsChoice> lights;       // empty: the scene's own lights
  std::vector<NoiseChoice> noise;         // empty: the render file's own noise
  double sun_zenith_deg = 30.0, sun_azimuth_deg = 0.0;  // a sun added by a lights choice
  std::optional<std::string> tracker_params;  // a tracker parameter file (resolved)
  MatchTolerance tolerance;
  int worst_sequences = 3;
};

struct SequenceSpec {
  std::string name;  // "auv_survey-coastal-2m-follow-lamps-low"
  SequenceLabels labels;
  std::string scene_path, render_path;  // the files it was made from
  std::string scene_yaml, render_yaml;  // what to solve and film
};

// Throw murk::scene::SceneError with every error ("altitudes[2]: must be > 0, got -1").
Campaign load_campaign_file(const std::string& path);
// Relative paths in the text resolve against base_dir.
Campaign load_campaign_string(const std::string& yaml, const std::string& source, const std::string& base_dir);

// Every combination in a fixed order (scene, water, altitude, trajectory,
// lights, noise). Throws SceneError if a combination makes a scene or render
// file that murk would reject (a vehicle outside the domain, say).
std::vector<SequenceSpec> expand_campaign(const Campaign& c);

}  // namespace murk::evaluation
