#pragma once
// Seeded random scenes for the accuracy campaign (bench/accuracy,
// docs/validation.md): the water, the domain, the lights and the camera drawn
// across the ranges a user's scene may take, as a scene description text a
// user could have written, and the view the campaign measures.

#include <cstdint>
#include <string>

#include "murk/bench/frame_comparison.h"

namespace murk::bench {

struct RandomScene {
  std::uint64_t seed = 0;
  std::string yaml;     // the scene, with `solver: {quality: QUALITY}` for the caller to set
  std::string summary;  // one line: what was drawn
  View view;
  Eigen::Vector3d probe_point = Eigen::Vector3d::Zero();  // mid-water, below the camera
};

// The scene drawn from `seed` (the same on every machine), with the given
// quality in its solver map. Draws whose camera would see nothing (the beam
// attenuation over the altitude or the light's path too long) are drawn again
// from the same stream, so a seed always gives one scene.
RandomScene random_scene(std::uint64_t seed, const std::string& quality);

}  // namespace murk::bench
