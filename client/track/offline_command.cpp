// murk-track offline: evaluate folders of rendered frames without a server.

#include <cstdio>
#include <iostream>

#include "murk/client/evaluation/offline_sequence.h"
#include "murk/client/evaluation/report_writer.h"
#include "murk/client/track/commands.h"

namespace murk::track {

namespace {

void print_sequence(const evaluation::EvaluatedSequence& s) {
  const auto& m = s.metrics;
  std::printf("%s: %d frames, %d with a visible cable, %d without\n", s.name.c_str(), m.frames, m.visible, m.absent);
  if (m.detection_rate) std::printf("  detection rate %.3f (%d of %d)\n", *m.detection_rate, m.correct, m.visible);
  else std::printf("  detection rate - (no frame with a visible cable)\n");
  if (m.false_alarm_rate) std::printf("  false-alarm rate %.3f (%d of %d)\n", *m.false_alarm_rate, m.false_alarms, m.absent);
  if (m.error_frames > 0)
    std::printf("  offset mean %.2f px, p95 %.2f px; angle mean %.2f deg, p95 %.2f deg\n", m.offset_mean_px,
                m.offset_p95_px, m.angle_mean_deg, m.angle_p95_deg);
  std::printf("  track losses %zu, re-acquired %d", m.losses.size(), m.reacquired);
  if (m.reacquired > 0)
    std::printf(" (mean %.1f frames / %.2f s, max %.0f frames / %.2f s)", m.reacquire_mean_frames, m.reacquire_mean_s,
                m.reacquire_max_frames, m.reacquire_max_s);
  std::printf("; tracker %.1f ms/frame\n", s.tracker_ms_per_frame);
}

}  // namespace

int offline_command(const Args& args) {
  std::vector<std::string> dirs;
  std::string params_path, out_dir;
  int worst = 3;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--params" && i + 1 < args.size()) params_path = args[++i];
    else if (args[i] == "-o" && i + 1 < args.size()) out_dir = args[++i];
    else if (args[i] == "--worst" && i + 1 < args.size()) worst = std::stoi(args[++i]);
    else if (!args[i].empty() && args[i][0] == '-') {
      std::cerr << "murk-track offline: unknown option '" << args[i] << "'\n";
      return 2;
    } else dirs.push_back(args[i]);
  }
  if (dirs.empty()) {
    std::cerr << "usage: murk-track offline DIR... [--params P.yaml] [-o REPORT_DIR] [--worst N]\n";
    return 2;
  }
  const tracker::TrackerParams params =
      params_path.empty() ? tracker::TrackerParams{} : tracker::load_tracker_params_file(params_path);
  std::vector<evaluation::EvaluatedSequence> seqs;
  for (const auto& d : dirs) {
    seqs.push_back(evaluation::evaluate_offline(evaluation::open_offline_sequence(d), params));
    print_sequence(seqs.back());
  }
  const auto total = evaluation::overall_rate(seqs);
  if (seqs.size() > 1) {
    if (total.detection_rate)
      std::printf("all %zu sequences: detection rate %.3f (%d of %d)", seqs.size(), *total.detection_rate,
                  total.correct, total.visible);
    else
      std::printf("all %zu sequences: detection rate - (no frame with a visible cable)", seqs.size());
    if (total.false_alarm_rate) std::printf(", false-alarm rate %.3f (%d of %d)", *total.false_alarm_rate, total.false_alarms, total.absent);
    std::printf("\n");
  }
  if (!out_dir.empty()) {
    evaluation::ReportOptions options;
    options.worst_sequences = worst;
    options.tracker_params = params_path.empty() ? "built-in defaults (client/tracker/default.yaml)" : params_path;
    const auto files = evaluation::write_report(seqs, out_dir, options);
    std::printf("report: %s/summary.md (%zu files)\n", out_dir.c_str(), files.size());
  }
  return 0;
}

}  // namespace murk::track
