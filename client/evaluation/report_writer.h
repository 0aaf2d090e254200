#pragma once
// The evaluation report over a list of evaluated sequences, from a folder
// (murk-track offline) or streamed from the server (a campaign):
//
//   summary.md, summary.json, sequences.csv      every sequence and the totals
//   sequences/NAME.json, sequences/NAME.csv      one sequence, frame by frame
//   plots/detection_vs_water.png, plots/detection_vs_altitude.png, plots/detection_vs_contrast.png
//   worst/NAME/frame_NNNNN.png                   annotated frames of the worst sequences
//
// docs/evaluation.md defines every figure.

#include <optional>
#include <string>
#include <vector>

#include "murk/client/evaluation/sequence_evaluator.h"

namespace murk::evaluation {

struct ReportOptions {
  std::string title = "murk-track evaluation";
  int worst_sequences = 3;  // annotated frames for this many sequences, lowest detection rate first
  std::string tracker_params = "built-in defaults";  // where the tracker's parameters came from
};

// Detection over the sequences of a group (a water type, an altitude), pooled:
// correct frames over visible frames of all its sequences.
struct GroupRate {
  std::string label;
  int sequences = 0, visible = 0, correct = 0, absent = 0, false_alarms = 0;
  int confusions = 0, other_cable_frames = 0, burial_frames = 0, held_through_burial = 0;
  std::optional<double> detection_rate, false_alarm_rate;
};
std::vector<GroupRate> rates_by_water(const std::vector<EvaluatedSequence>& seqs);
std::vector<GroupRate> rates_by_altitude(const std::vector<EvaluatedSequence>& seqs);  // by increasing altitude
GroupRate overall_rate(const std::vector<EvaluatedSequence>& seqs);

// Writes the report into `dir` (created; its sequences/ and worst/ folders
// are replaced). Returns the files written, relative to `dir`.
std::vector<std::string> write_report(const std::vector<EvaluatedSequence>& seqs, const std::string& dir,
                                      const ReportOptions& options = {});

// A file-safe, unique name for each sequence ("coastal h=2" -> "coastal_h_2"; repeats get -2, -3).
std::vector<std::string> file_names(const std::vector<EvaluatedSequence>& seqs);

}  // namespace murk::evaluation
