#include "murk/client/evaluation/report_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "murk/client/evaluation/contrast_curve.h"
#include "murk/client/evaluation/plot.h"

namespace murk::evaluation {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const char* unlabelled = "unlabelled";

std::string fixed(double v, int digits) {
  char s[32];
  std::snprintf(s, sizeof s, "%.*f", digits, v);
  return s;
}
std::string rate_text(const std::optional<double>& r) { return r ? fixed(*r, 3) : "-"; }
json rate_json(const std::optional<double>& r) { return r ? json(*r) : json(nullptr); }

std::string altitude_text(const std::optional<double>& a) {
  if (!a) return unlabelled;
  char s[32];
  std::snprintf(s, sizeof s, "%g m", *a);
  return s;
}
std::string or_unlabelled(const std::string& s) { return s.empty() ? unlabelled : s; }

GroupRate pooled(const std::string& label, const std::vector<const EvaluatedSequence*>& group) {
  GroupRate g;
  g.label = label;
  for (const auto* s : group) {
    ++g.sequences;
    g.visible += s->metrics.visible;
    g.correct += s->metrics.correct;
    g.absent += s->metrics.absent;
    g.false_alarms += s->metrics.false_alarms;
    g.confusions += s->metrics.confusions;
    g.other_cable_frames += s->metrics.other_cable_frames;
    g.burial_frames += s->metrics.burial_frames;
    g.held_through_burial += s->metrics.held_through_burial;
  }
  if (g.visible > 0) g.detection_rate = double(g.correct) / g.visible;
  if (g.absent > 0) g.false_alarm_rate = double(g.false_alarms) / g.absent;
  return g;
}

json metrics_json(const SequenceMetrics& m) {
  json losses = json::array();
  for (const auto& r : m.losses)
    losses.push_back({{"lost_index", r.lost_index},
                      {"found_index", r.found_index < 0 ? json(nullptr) : json(r.found_index)},
                      {"frames", r.found_index < 0 ? json(nullptr) : json(r.frames)},
                      {"seconds", r.found_index < 0 ? json(nullptr) : json(r.seconds)}});
  return {{"frames", m.frames},
          {"visible", m.visible},
          {"absent", m.absent},
          {"marginal", m.marginal},
          {"correct", m.correct},
          {"correct_held", m.correct_held},
          {"false_alarms", m.false_alarms},
          {"held_on_absent", m.held_on_absent},
          {"confusions", m.confusions},
          {"other_cable_frames", m.other_cable_frames},
          {"confusion_rate", rate_json(m.confusion_rate)},
          {"burial_frames", m.burial_frames},
          {"held_through_burial", m.held_through_burial},
          {"held_through_burial_rate", rate_json(m.held_through_burial_rate)},
          {"detection_rate", rate_json(m.detection_rate)},
          {"false_alarm_rate", rate_json(m.false_alarm_rate)},
          {"error_frames", m.error_frames},
          {"offset_mean_px", m.offset_mean_px},
          {"offset_p95_px", m.offset_p95_px},
          {"angle_mean_deg", m.angle_mean_deg},
          {"angle_p95_deg", m.angle_p95_deg},
          {"acquisition_frames", m.acquisition_frames ? json(*m.acquisition_frames) : json(nullptr)},
          {"acquisition_s", m.acquisition_s ? json(*m.acquisition_s) : json(nullptr)},
          {"track_losses", int(m.losses.size())},
          {"reacquired", m.reacquired},
          {"reacquire_mean_frames", m.reacquire_mean_frames},
          {"reacquire_max_frames", m.reacquire_max_frames},
          {"reacquire_mean_s", m.reacquire_mean_s},
          {"reacquire_max_s", m.reacquire_max_s},
          {"losses", losses}};
}

json labels_json(const SequenceLabels& l) {
  return {{"scene", l.scene},          {"water", l.water}, {"trajectory", l.trajectory},
          {"lights", l.lights},        {"noise", l.noise},
          {"altitude_m", l.altitude_m ? json(*l.altitude_m) : json(nullptr)}};
}

json tolerance_json(const MatchTolerance& t) {
  return {{"offset_fraction", t.offset_fraction},
          {"angle_deg", t.angle_deg},
          {"min_overlap", t.min_overlap},
          {"min_visible_fraction", t.min_visible_fraction}};
}

const char* truth_name(TruthKind k) {
  return k == TruthKind::visible ? "visible" : k == TruthKind::absent ? "absent" : "marginal";
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream os(path);
  os << text;
  if (!os) throw std::runtime_error(path.string() + ": cannot write");
}

void write_png(const fs::path& path, const cv::Mat& img) {
  if (!cv::imwrite(path.string(), img)) throw std::runtime_error(path.string() + ": cannot write");
}

std::vector<GroupRate> group_by(const std::vector<EvaluatedSequence>& seqs,
                                const std::function<std::string(const EvaluatedSequence&)>& key,
                                const std::function<bool(const std::string&, const std::string&)>& before) {
  std::map<std::string, std::vector<const EvaluatedSequence*>> groups;
  std::vector<std::string> order;
  for (const auto& s : seqs) {
    const std::string k = key(s);
    if (!groups.count(k)) order.push_back(k);
    groups[k].push_back(&s);
  }
  std::stable_sort(order.begin(), order.end(), before);
  std::vector<GroupRate> out;
  for (const auto& k : order) out.push_back(pooled(k, groups[k]));
  return out;
}

cv::Mat group_chart(const std::string& title, const std::string& x_label, const std::vector<GroupRate>& groups) {
  std::vector<Bar> bars;
  for (const auto& g : groups)
    bars.push_back({g.label, g.detection_rate.value_or(0.0),
                    std::to_string(g.sequences) + " seq., " + std::to_string(g.visible) + " fr."});
  return bar_chart(title, x_label, "detection rate", bars);
}

std::string group_table(const std::string& what, const std::vector<GroupRate>& groups) {
  std::ostringstream os;
  os << "| " << what << " | sequences | visible frames | detection rate | cable-free frames | false-alarm rate |\n"
     << "|---|---|---|---|---|---|\n";
  for (const auto& g : groups)
    os << "| " << g.label << " | " << g.sequences << " | " << g.visible << " | " << rate_text(g.detection_rate) << " | "
       << g.absent << " | " << rate_text(g.false_alarm_rate) << " |\n";
  return os.str();
}

}  // namespace

std::vector<std::string> file_names(const std::vector<EvaluatedSequence>& seqs) {
  std::vector<std::string> out;
  std::set<std::string> used;
  for (const auto& s : seqs) {
    std::string n;
    for (char c : s.name) n += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_') ? c : '_';
    if (n.empty() || n[0] == '.') n = "sequence" + n;
    std::string unique = n;
    for (int k = 2; used.count(unique); ++k) unique = n + "-" + std::to_string(k);
    used.insert(unique);
    out.push_back(unique);
  }
  return out;
}

std::vector<GroupRate> rates_by_water(const std::vector<EvaluatedSequence>& seqs) {
  return group_by(
      seqs, [](const EvaluatedSequence& s) { return or_unlabelled(s.labels.water); },
      [](const std::string& a, const std::string& b) { return a != unlabelled && b == unlabelled; });
}

std::vector<GroupRate> rates_by_altitude(const std::vector<EvaluatedSequence>& seqs) {
  std::map<std::string, double> value;
  for (const auto& s : seqs) value[altitude_text(s.labels.altitude_m)] = s.labels.altitude_m.value_or(1e300);
  return group_by(
      seqs, [](const EvaluatedSequence& s) { return altitude_text(s.labels.altitude_m); },
      [&](const std::string& a, const std::string& b) { return value[a] < value[b]; });
}

GroupRate overall_rate(const std::vector<EvaluatedSequence>& seqs) {
  std::vector<const EvaluatedSequence*> all;
  for (const auto& s : seqs) all.push_back(&s);
  return pooled("all", all);
}

std::vector<std::string> write_report(const std::vector<EvaluatedSequence>& seqs, const std::string& dir_name,
                                      const ReportOptions& options) {
  const fs::path dir(dir_name);
  // A report replaces the last one in the same place: no stale sequences or frames.
  fs::remove_all(dir / "sequences");
  fs::remove_all(dir / "worst");
  fs::create_directories(dir / "sequences");
  fs::create_directories(dir / "plots");
  std::vector<std::string> written;
  const auto names = file_names(seqs);
  const MatchTolerance tol = seqs.empty() ? MatchTolerance{} : seqs.front().tolerance;

  // Per sequence: JSON (labels, metrics, frames) and CSV (frames).
  json all = json::array();
  std::ostringstream table_csv;
  table_csv << "name,scene,water,altitude_m,trajectory,lights,noise,frames,visible,absent,marginal,correct,"
               "false_alarms,detection_rate,false_alarm_rate,offset_mean_px,offset_p95_px,angle_mean_deg,"
               "angle_p95_deg,track_losses,reacquired,reacquire_mean_s,reacquire_max_s,tracker_ms_per_frame\n";
  for (std::size_t i = 0; i < seqs.size(); ++i) {
    const auto& s = seqs[i];
    const auto& m = s.metrics;
    json frames = json::array();
    std::ostringstream csv;
    csv << "index,t,truth,detected,held,confidence,overlaps,overlap,offset_px,angle_deg,correct,contrast_to_noise,"
           "confused_with,burial,held_through_burial\n";
    for (const auto& f : s.frames) {
      frames.push_back({{"index", f.index},
                        {"t", f.t},
                        {"truth", truth_name(f.match.truth)},
                        {"detected", f.detected},
                        {"held", f.held},
                        {"confidence", f.confidence},
                        {"overlap", f.match.overlaps ? json(f.match.overlap) : json(nullptr)},
                        {"offset_px", f.match.overlaps ? json(f.match.offset_px) : json(nullptr)},
                        {"angle_deg", f.match.overlaps ? json(f.match.angle_deg) : json(nullptr)},
                        {"correct", f.match.correct && f.has_centreline()},
                        {"contrast_to_noise", f.contrast_to_noise ? json(*f.contrast_to_noise) : json(nullptr)},
                        {"confused_with", f.confusion() ? json(f.other.confused_with) : json(nullptr)},
                        {"burial", f.other.burial},
                        {"held_through_burial", f.held_through_burial()}});
      csv << f.index << ',' << f.t << ',' << truth_name(f.match.truth) << ',' << int(f.detected) << ','
          << int(f.held) << ',' << fixed(f.confidence, 4) << ',' << int(f.match.overlaps) << ','
          << (f.match.overlaps ? fixed(f.match.overlap, 4) : "") << ','
          << (f.match.overlaps ? fixed(f.match.offset_px, 3) : "") << ','
          << (f.match.overlaps ? fixed(f.match.angle_deg, 3) : "") << ','
          << int(f.match.correct && f.has_centreline()) << ','
          << (f.contrast_to_noise ? fixed(*f.contrast_to_noise, 3) : "") << ','
          << (f.confusion() ? f.other.confused_with : "") << ',' << int(f.other.burial) << ','
          << int(f.held_through_burial()) << '\n';
    }
    json j = {{"name", s.name},
              {"labels", labels_json(s.labels)},
              {"image", {{"width", s.image_width}, {"height", s.image_height}}},
              {"tolerance", tolerance_json(s.tolerance)},
              {"metrics", metrics_json(m)},
              {"tracker_ms_per_frame", s.tracker_ms_per_frame}};
    all.push_back(j);
    j["frames"] = frames;
    write_text(dir / "sequences" / (names[i] + ".json"), j.dump(2) + "\n");
    write_text(dir / "sequences" / (names[i] + ".csv"), csv.str());
    written.push_back("sequences/" + names[i] + ".json");
    written.push_back("sequences/" + names[i] + ".csv");
    const auto& l = s.labels;
    table_csv << names[i] << ',' << l.scene << ',' << l.water << ','
              << (l.altitude_m ? fixed(*l.altitude_m, 3) : "") << ',' << l.trajectory << ',' << l.lights << ','
              << l.noise << ',' << m.frames << ',' << m.visible << ',' << m.absent << ',' << m.marginal << ','
              << m.correct << ',' << m.false_alarms << ',' << (m.detection_rate ? fixed(*m.detection_rate, 4) : "")
              << ',' << (m.false_alarm_rate ? fixed(*m.false_alarm_rate, 4) : "") << ','
              << fixed(m.offset_mean_px, 3) << ',' << fixed(m.offset_p95_px, 3) << ',' << fixed(m.angle_mean_deg, 3)
              << ',' << fixed(m.angle_p95_deg, 3) << ',' << m.losses.size() << ',' << m.reacquired << ','
              << fixed(m.reacquire_mean_s, 3) << ',' << fixed(m.reacquire_max_s, 3) << ','
              << fixed(s.tracker_ms_per_frame, 2) << '\n';
  }
  write_text(dir / "sequences.csv", table_csv.str());
  written.push_back("sequences.csv");

  // Groups and plots.
  const auto water = rates_by_water(seqs), altitude = rates_by_altitude(seqs);
  const GroupRate total = overall_rate(seqs);
  write_png(dir / "plots" / "detection_vs_water.png", group_chart("Detection rate by water type", "water", water));
  write_png(dir / "plots" / "detection_vs_altitude.png",
            group_chart("Detection rate by altitude", "altitude above the seabed", altitude));
  int unmeasured = 0;
  const auto contrast = rates_by_contrast(seqs, &unmeasured);
  {
    std::vector<Bar> bars;
    for (const auto& b : contrast) bars.push_back({b.label, b.detection_rate.value_or(0.0), std::to_string(b.visible) + " fr."});
    write_png(dir / "plots" / "detection_vs_contrast.png",
              bar_chart("Detection rate by contrast to noise", "contrast-to-noise ratio of the followed cable",
                        "detection rate", bars));
  }
  written.push_back("plots/detection_vs_water.png");
  written.push_back("plots/detection_vs_altitude.png");
  written.push_back("plots/detection_vs_contrast.png");

  // Annotated frames of the worst sequences.
  std::vector<std::size_t> order(seqs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto badness = [&](std::size_t i) {
    const auto& m = seqs[i].metrics;
    return std::pair{m.detection_rate.value_or(1.0), -m.false_alarm_rate.value_or(0.0)};
  };
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return badness(a) < badness(b); });
  std::vector<std::size_t> worst;
  for (std::size_t k = 0; k < order.size() && int(worst.size()) < options.worst_sequences; ++k)
    if (!seqs[order[k]].worst_frames.empty()) worst.push_back(order[k]);
  for (std::size_t i : worst) {
    fs::create_directories(dir / "worst" / names[i]);
    for (const auto& f : seqs[i].worst_frames) {
      char file[32];
      std::snprintf(file, sizeof file, "frame_%05d.png", f.index);
      write_png(dir / "worst" / names[i] / file, f.image);
      written.push_back("worst/" + names[i] + "/" + file);
    }
  }

  // summary.json
  json summary = {{"title", options.title},
                  {"tracker_params", options.tracker_params},
                  {"tolerance", tolerance_json(tol)},
                  {"overall",
                   {{"sequences", total.sequences},
                    {"visible", total.visible},
                    {"correct", total.correct},
                    {"absent", total.absent},
                    {"false_alarms", total.false_alarms},
                    {"detection_rate", rate_json(total.detection_rate)},
                    {"false_alarm_rate", rate_json(total.false_alarm_rate)},
                    {"confusions", total.confusions},
                    {"other_cable_frames", total.other_cable_frames},
                    {"burial_frames", total.burial_frames},
                    {"held_through_burial", total.held_through_burial}}},
                  {"sequences", all}};
  auto groups_json = [](const std::vector<GroupRate>& gs) {
    json a = json::array();
    for (const auto& g : gs)
      a.push_back({{"label", g.label},
                   {"sequences", g.sequences},
                   {"visible", g.visible},
                   {"correct", g.correct},
                   {"detection_rate", rate_json(g.detection_rate)},
                   {"absent", g.absent},
                   {"false_alarms", g.false_alarms},
                   {"false_alarm_rate", rate_json(g.false_alarm_rate)}});
    return a;
  };
  summary["by_water"] = groups_json(water);
  summary["by_altitude"] = groups_json(altitude);
  json by_contrast = json::array();
  for (const auto& b : contrast)
    by_contrast.push_back({{"bin", b.label},
                           {"lo", b.lo},
                           {"hi", std::isinf(b.hi) ? json(nullptr) : json(b.hi)},
                           {"visible", b.visible},
                           {"correct", b.correct},
                           {"detection_rate", rate_json(b.detection_rate)}});
  summary["by_contrast_to_noise"] = by_contrast;
  summary["unmeasured_contrast_frames"] = unmeasured;
  write_text(dir / "summary.json", summary.dump(2) + "\n");
  written.push_back("summary.json");

  // summary.md
  std::ostringstream md;
  md << "# " << options.title << "\n\n"
     << "Tracker parameters: " << options.tracker_params << ". A frame is a correct detection when the centreline "
     << "is within " << fixed(100 * tol.offset_fraction, 1) << " % of the image width and " << fixed(tol.angle_deg, 1)
     << " degrees of the truth over at least " << fixed(100 * tol.min_overlap, 0)
     << " % of it (docs/evaluation.md).\n\n"
     << "**Overall: detection rate " << rate_text(total.detection_rate) << "** (" << total.correct << " of "
     << total.visible << " frames with a visible cable), false-alarm rate " << rate_text(total.false_alarm_rate)
     << " (" << total.false_alarms << " of " << total.absent << " frames without one), " << total.sequences
     << " sequence(s). Confusions (another cable's line): " << total.confusions << " (of " << total.other_cable_frames
     << " frames with another cable in view); held through burial: " << total.held_through_burial << " of "
     << total.burial_frames << " frames with the followed cable buried in view.\n\n"
     << "## Sequences\n\n"
     << "| sequence | water | altitude | lights | noise | frames | visible | detection | false alarms | offset mean / "
        "p95 (px) | angle mean / p95 (deg) | losses | re-acquire mean / max (s) | tracker ms/frame |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < seqs.size(); ++i) {
    const auto& s = seqs[i];
    const auto& m = s.metrics;
    md << "| [" << s.name << "](sequences/" << names[i] << ".json) | " << or_unlabelled(s.labels.water) << " | "
       << altitude_text(s.labels.altitude_m) << " | " << or_unlabelled(s.labels.lights) << " | "
       << or_unlabelled(s.labels.noise) << " | " << m.frames << " | " << m.visible << " | "
       << rate_text(m.detection_rate) << " | " << rate_text(m.false_alarm_rate) << " | " << fixed(m.offset_mean_px, 1)
       << " / " << fixed(m.offset_p95_px, 1) << " | " << fixed(m.angle_mean_deg, 2) << " / "
       << fixed(m.angle_p95_deg, 2) << " | " << m.losses.size() << " | "
       << (m.reacquired ? fixed(m.reacquire_mean_s, 2) + " / " + fixed(m.reacquire_max_s, 2) : "-") << " | "
       << fixed(s.tracker_ms_per_frame, 1) << " |\n";
  }
  md << "\n## By water type\n\n"
     << group_table("water", water) << "\n![detection rate by water](plots/detection_vs_water.png)\n\n"
     << "## By altitude\n\n"
     << group_table("altitude", altitude) << "\n![detection rate by altitude](plots/detection_vs_altitude.png)\n\n"
     << "## By contrast to noise\n\nThe followed cable's noise-free contrast against the seabed beside it over the "
        "sensor's noise (docs/evaluation.md), every visible frame of every sequence pooled.\n\n"
     << "| contrast to noise | visible frames | correct | detection rate |\n|---|---|---|---|\n";
  for (const auto& b : contrast)
    md << "| " << b.label << " | " << b.visible << " | " << b.correct << " | " << rate_text(b.detection_rate) << " |\n";
  if (unmeasured > 0) md << "\n" << unmeasured << " visible frames have no measured ratio (version-1 truth).\n";
  md << "\n![detection rate by contrast to noise](plots/detection_vs_contrast.png)\n";
  if (!worst.empty()) {
    md << "\n## Worst sequences\n\nTruth in green, detection in red (dashed: held by the track, not measured).\n";
    for (std::size_t i : worst) {
      md << "\n### " << seqs[i].name << " (detection " << rate_text(seqs[i].metrics.detection_rate) << ")\n\n";
      for (const auto& f : seqs[i].worst_frames) {
        char file[32];
        std::snprintf(file, sizeof file, "frame_%05d.png", f.index);
        md << "![frame " << f.index << "](worst/" << names[i] << "/" << file << ")\n";
      }
    }
  }
  write_text(dir / "summary.md", md.str());
  written.push_back("summary.md");
  return written;
}

}  // namespace murk::evaluation
