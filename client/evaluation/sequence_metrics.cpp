#include "murk/client/evaluation/sequence_metrics.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace murk::evaluation {

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double rank = std::clamp(p, 0.0, 1.0) * double(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (v[hi] - v[lo]) * (rank - double(lo));
}

namespace {
double mean(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
}
}  // namespace

SequenceMetrics compute_metrics(const std::vector<FrameResult>& frames) {
  SequenceMetrics m;
  m.frames = int(frames.size());
  std::vector<double> offsets, angles;
  const FrameResult* first_visible = nullptr;
  bool previous_correct = false;  // the previous frame with a visible cable was found
  double lost_t = 0.0;
  for (const FrameResult& f : frames) {
    if (f.match.truth != TruthKind::marginal && f.other.other_cable_visible) ++m.other_cable_frames;
    switch (f.match.truth) {
      case TruthKind::absent:
        ++m.absent;
        if (f.other.burial) ++m.burial_frames;
        if (f.held_through_burial()) ++m.held_through_burial;
        else if (f.confusion()) ++m.confusions;
        else if (f.detected) ++m.false_alarms;
        else if (f.held) ++m.held_on_absent;
        continue;
      case TruthKind::marginal:
        ++m.marginal;
        continue;
      case TruthKind::visible: break;
    }
    ++m.visible;
    const bool correct = f.has_centreline() && f.match.correct;
    if (!correct && f.confusion()) ++m.confusions;
    if (correct) {
      ++m.correct;
      if (!f.detected) ++m.correct_held;
    }
    if (f.has_centreline() && f.match.overlaps) {
      offsets.push_back(f.match.offset_px);
      angles.push_back(f.match.angle_deg);
    }
    if (!first_visible) first_visible = &f;
    if (correct && !m.acquisition_frames) {
      m.acquisition_frames = f.index - first_visible->index;
      m.acquisition_s = f.t - first_visible->t;
    }
    // A loss: found in the previous visible frame, not in this one.
    if (previous_correct && !correct) {
      m.losses.push_back({f.index, -1, 0, 0.0});
      lost_t = f.t;
    }
    if (correct && !m.losses.empty() && m.losses.back().found_index < 0) {
      Reacquisition& r = m.losses.back();
      r.found_index = f.index;
      r.frames = f.index - r.lost_index;
      r.seconds = f.t - lost_t;
    }
    previous_correct = correct;
  }
  if (m.visible > 0) m.detection_rate = double(m.correct) / m.visible;
  if (m.absent > 0) m.false_alarm_rate = double(m.false_alarms) / m.absent;
  if (m.other_cable_frames > 0) m.confusion_rate = double(m.confusions) / m.other_cable_frames;
  if (m.burial_frames > 0) m.held_through_burial_rate = double(m.held_through_burial) / m.burial_frames;
  m.error_frames = int(offsets.size());
  m.offset_mean_px = mean(offsets);
  m.offset_p95_px = percentile(offsets, 0.95);
  m.angle_mean_deg = mean(angles);
  m.angle_p95_deg = percentile(angles, 0.95);
  std::vector<double> fr, sec;
  for (const auto& r : m.losses) {
    if (r.found_index < 0) continue;
    fr.push_back(r.frames);
    sec.push_back(r.seconds);
  }
  m.reacquired = int(fr.size());
  m.reacquire_mean_frames = mean(fr);
  m.reacquire_mean_s = mean(sec);
  m.reacquire_max_frames = fr.empty() ? 0.0 : *std::max_element(fr.begin(), fr.end());
  m.reacquire_max_s = sec.empty() ? 0.0 : *std::max_element(sec.begin(), sec.end());
  return m;
}

}  // namespace murk::evaluation
