#pragma once
// A frame's ground truth as `murk render` writes it, truth_NNNNN.json
// (docs/render-format.md, truth files; version kTruthVersion).

#include <string>

#include "murk/core/render/ground_truth.h"

namespace murk::render {

std::string truth_json(const GroundTruth& truth);

}  // namespace murk::render
