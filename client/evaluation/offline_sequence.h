#pragma once
// A folder of frames with their ground truth, as `murk render` writes it
// (frame_NNNNN.png + truth_NNNNN.json), evaluated without a server. An
// optional labels.yaml in the folder names the sequence's scene, water,
// altitude, trajectory, lights and noise for the report.

#include <string>
#include <vector>

#include "murk/client/evaluation/sequence_evaluator.h"
#include "murk/client/tracker/tracker_params.h"

namespace murk::evaluation {

struct OfflineFrame {
  int index = 0;
  std::string image_path, truth_path;
};

struct OfflineSequence {
  std::string dir, name;
  SequenceLabels labels;
  std::vector<OfflineFrame> frames;  // by index
};

// Throws std::runtime_error when the folder has no frames or a frame lacks its
// truth, and murk::scene::SceneError for a bad labels.yaml.
OfflineSequence open_offline_sequence(const std::string& dir);
// labels.yaml: {scene, water, altitude_m, trajectory, lights, noise}, all optional.
SequenceLabels load_labels_string(const std::string& yaml, const std::string& source);

// Runs a fresh tracker over the frames in order and evaluates it.
EvaluatedSequence evaluate_offline(const OfflineSequence& seq, const tracker::TrackerParams& params,
                                   const MatchTolerance& tolerance = {}, int keep_worst = 4);

}  // namespace murk::evaluation
