// murk-track campaign: every sequence of a campaign requested from the
// server(s), tracked and scored as its frames stream in, then the report.
// Sequences go round robin over the servers, one at a time per server; a
// sequence whose server is unavailable moves to the next one (volumes are
// content-addressed, so solving it there is safe).

#include <netdb.h>
#include <sys/socket.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "murk/client/evaluation/report_writer.h"
#include "murk/client/service/service_client.h"
#include "murk/client/track/commands.h"

namespace murk::track {

namespace fs = std::filesystem;

namespace {

struct CampaignOptions {
  std::string out_dir;
  std::vector<std::string> servers;
  std::string params_path;
  std::optional<double> min_detection_rate;
  bool save_frames = false;
  client::ClientOptions client;
  int worst = -1;
};

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every address a name resolves to, as host:port (a headless Kubernetes Service).
std::vector<std::string> resolve_all(const std::string& host_port) {
  const auto colon = host_port.rfind(':');
  if (colon == std::string::npos) throw std::runtime_error("--servers-from-dns: expected HOST:PORT, got " + host_port);
  const std::string host = host_port.substr(0, colon), port = host_port.substr(colon + 1);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* res = nullptr;
  if (const int rc = getaddrinfo(host.c_str(), port.c_str(), &hints, &res); rc != 0)
    throw std::runtime_error("--servers-from-dns: " + host + ": " + gai_strerror(rc));
  std::set<std::string> out;
  for (addrinfo* a = res; a; a = a->ai_next) {
    char name[NI_MAXHOST];
    if (getnameinfo(a->ai_addr, a->ai_addrlen, name, sizeof name, nullptr, 0, NI_NUMERICHOST) == 0)
      out.insert(a->ai_family == AF_INET6 ? "[" + std::string(name) + "]:" + port : std::string(name) + ":" + port);
  }
  freeaddrinfo(res);
  return {out.begin(), out.end()};
}

evaluation::FrameTruth truth_of(const v1::RenderedFrame& f) {
  evaluation::FrameTruth t;
  const auto& g = f.truth();
  t.index = f.index();
  t.t = double(f.time().seconds()) + 1e-9 * f.time().nanos();
  t.vehicle_position = {g.vehicle_position().x(), g.vehicle_position().y(), g.vehicle_position().z()};
  t.camera_position = {g.camera_position().x(), g.camera_position().y(), g.camera_position().z()};
  const auto& v = g.world_from_vehicle();
  t.world_from_vehicle_wxyz = {v.w(), v.x(), v.y(), v.z()};
  const auto& q = g.world_from_camera();
  t.world_from_camera_wxyz = {q.w(), q.x(), q.y(), q.z()};
  const auto& k = g.intrinsics();
  t.intrinsics.width = k.width();
  t.intrinsics.height = k.height();
  t.intrinsics.fx = k.fx();
  t.intrinsics.fy = k.fy();
  t.intrinsics.cx = k.cx();
  t.intrinsics.cy = k.cy();
  for (int i = 0; i < 5 && i < k.distortion_size(); ++i) t.intrinsics.distortion[std::size_t(i)] = k.distortion(i);
  t.cable_visible = g.cable_visible();
  for (const auto& run : g.centreline()) {
    std::vector<cv::Point2d> pts;
    for (const auto& p : run.points()) pts.emplace_back(p.x(), p.y());
    t.centreline.push_back(std::move(pts));
  }
  t.version = std::max(1, g.truth_version());
  t.followed_label = g.followed_label();
  for (const auto& c : g.cables()) {
    evaluation::CableTruth ct;
    ct.id = c.id();
    ct.label = c.label();
    ct.visible = c.visible();
    if (c.has_contrast()) ct.contrast_to_noise = c.contrast().contrast_to_noise();
    for (const auto& run : c.runs()) {
      evaluation::CableRunTruth r;
      r.cover = run.cover() == v1::CABLE_COVER_BURIED           ? evaluation::CableCover::buried
                : run.cover() == v1::CABLE_COVER_PARTLY_COVERED ? evaluation::CableCover::partly_covered
                                                                : evaluation::CableCover::exposed;
      r.seen = run.seen();
      r.s_begin_m = run.s_begin_m();
      r.s_end_m = run.s_end_m();
      for (const auto& p : run.points()) r.points.emplace_back(p.x(), p.y());
      ct.runs.push_back(std::move(r));
    }
    t.cables.push_back(std::move(ct));
  }
  return t;
}

// One sequence on one server: solve (or reuse), stream, track, score.
evaluation::EvaluatedSequence run_sequence(client::ServiceClient& server, const evaluation::SequenceSpec& spec,
                                           const evaluation::Campaign& campaign,
                                           const tracker::TrackerParams& params, const CampaignOptions& o,
                                           std::mutex& print) {
  const auto created = server.create_volume(spec.scene_yaml);
  const std::string volume = created.name();
  const auto t0 = std::chrono::steady_clock::now();
  server.wait_solved(volume);
  const double solve_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  v1::RenderTrajectoryRequest r;
  r.set_name(volume);
  r.set_render_yaml(spec.render_yaml);
  r.set_encoding(v1::IMAGE_ENCODING_PNG8);
  tracker::CableTracker tracker(params);
  evaluation::SequenceEvaluator eval(spec.name, spec.labels, campaign.tolerance);
  const fs::path frames_dir = fs::path(o.out_dir) / "frames" / spec.name;
  if (o.save_frames) fs::create_directories(frames_dir);
  int expect = 0;
  const auto t1 = std::chrono::steady_clock::now();
  server.render_trajectory(r, [&](v1::RenderedFrame& f) {
    if (f.index() != expect++) throw std::runtime_error(spec.name + ": frame " + std::to_string(f.index()) + " out of order");
    const auto& data = f.image().data();
    const cv::Mat bytes(1, int(data.size()), CV_8U, const_cast<char*>(data.data()));
    const cv::Mat image = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
    if (image.empty()) throw std::runtime_error(spec.name + ": frame " + std::to_string(f.index()) + " does not decode");
    const evaluation::FrameTruth truth = truth_of(f);
    const auto s = std::chrono::steady_clock::now();
    const tracker::Detection d = tracker.process(image, truth.intrinsics, truth.t);
    eval.add(image, truth, d, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - s).count());
    if (o.save_frames) {
      char name[64];
      std::snprintf(name, sizeof name, "frame_%05d.png", f.index());
      std::ofstream(frames_dir / name, std::ios::binary).write(data.data(), std::streamsize(data.size()));
      std::snprintf(name, sizeof name, "truth_%05d.json", f.index());
      std::ofstream(frames_dir / name) << evaluation::frame_truth_json(truth);
    }
    return true;
  });
  const double render_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  auto result = eval.finish();
  std::lock_guard lock(print);
  const auto& m = result.metrics;
  std::printf("%-40s %s  solve %5.1f s%s  %3d frames in %5.1f s  detection %s  false alarms %s\n", spec.name.c_str(),
              server.address().c_str(), solve_s, created.reused() ? " (reused)" : "", m.frames, render_s,
              m.detection_rate ? (std::to_string(int(std::lround(*m.detection_rate * 100))) + " %").c_str() : "-",
              m.false_alarm_rate ? (std::to_string(int(std::lround(*m.false_alarm_rate * 100))) + " %").c_str() : "-");
  std::fflush(stdout);
  return result;
}

CampaignOptions parse(const evaluation::Campaign& campaign, const Args& args) {
  CampaignOptions o;
  std::string token_file, ca;
  std::vector<std::string> dns;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw std::runtime_error(a + " needs a value");
      return args[++i];
    };
    if (a == "-o") o.out_dir = value();
    else if (a == "--server") o.servers.push_back(value());
    else if (a == "--servers-from-dns") dns.push_back(value());
    else if (a == "--params") o.params_path = value();
    else if (a == "--min-detection-rate") o.min_detection_rate = std::stod(value());
    else if (a == "--save-frames") o.save_frames = true;
    else if (a == "--token-file") token_file = value();
    else if (a == "--tls-ca") ca = value();
    else if (a == "--worst") o.worst = std::stoi(value());
    else if (a == "--solve-timeout") o.client.solve_timeout_s = std::stod(value());
    else throw std::runtime_error("unknown option '" + a + "'");
  }
  for (const auto& d : dns)
    for (const auto& s : resolve_all(d)) o.servers.push_back(s);
  if (o.servers.empty()) o.servers = campaign.servers;
  if (o.servers.empty()) o.servers = {"127.0.0.1:50051"};
  if (o.out_dir.empty()) o.out_dir = "report-" + campaign.name;
  if (o.params_path.empty() && campaign.tracker_params) o.params_path = *campaign.tracker_params;
  if (!token_file.empty()) {
    o.client.token = read_file(token_file);
    while (!o.client.token.empty() && std::isspace(static_cast<unsigned char>(o.client.token.back())))
      o.client.token.pop_back();
  }
  if (!ca.empty()) o.client.root_ca_pem = read_file(ca);
  return o;
}

}  // namespace

int run_campaign(const evaluation::Campaign& campaign, const std::vector<evaluation::SequenceSpec>& sequences,
                 const Args& args) {
  CampaignOptions o;
  try {
    o = parse(campaign, args);
  } catch (const std::exception& e) {
    std::cerr << "murk-track campaign: " << e.what() << '\n'
              << "usage: murk-track campaign CAMPAIGN.yaml [-o REPORT_DIR] [--server HOST:PORT]... "
                 "[--servers-from-dns HOST:PORT] [--params P.yaml] [--min-detection-rate R] [--save-frames] "
                 "[--token-file F] [--tls-ca CA.pem] [--worst N] [--solve-timeout S]\n";
    return 2;
  }
  const tracker::TrackerParams params =
      o.params_path.empty() ? tracker::TrackerParams{} : tracker::load_tracker_params_file(o.params_path);
  client::ServicePool pool(o.servers, o.client);
  std::printf("campaign %s: %zu sequences on %zu server(s)\n", campaign.name.c_str(), sequences.size(), pool.size());
  std::vector<std::optional<evaluation::EvaluatedSequence>> results(sequences.size());
  std::vector<std::string> errors(sequences.size());
  std::mutex print;
  std::vector<std::thread> workers;
  // Worker k takes sequences k, k + n, ... on server k, falling over to the
  // next servers when its own is unavailable.
  const std::size_t n = pool.size();
  for (std::size_t k = 0; k < n; ++k)
    workers.emplace_back([&, k] {
      for (std::size_t i = k; i < sequences.size(); i += n) {
        for (std::size_t attempt = 0; attempt < n; ++attempt) {
          try {
            results[i] = run_sequence(pool.at(k + attempt), sequences[i], campaign, params, o, print);
            errors[i].clear();
            break;
          } catch (const client::RpcError& e) {
            errors[i] = e.what();
            if (e.code() != grpc::UNAVAILABLE) break;
          } catch (const std::exception& e) {
            errors[i] = e.what();
            break;
          }
        }
      }
    });
  for (auto& w : workers) w.join();
  std::vector<evaluation::EvaluatedSequence> done;
  int failed = 0;
  for (std::size_t i = 0; i < sequences.size(); ++i) {
    if (results[i]) done.push_back(std::move(*results[i]));
    else {
      ++failed;
      std::fprintf(stderr, "%s: failed: %s\n", sequences[i].name.c_str(), errors[i].c_str());
    }
  }
  evaluation::ReportOptions ro;
  ro.title = "murk-track campaign " + campaign.name;
  ro.worst_sequences = o.worst >= 0 ? o.worst : campaign.worst_sequences;
  ro.tracker_params = o.params_path.empty() ? "built-in defaults (client/tracker/default.yaml)" : o.params_path;
  const auto files = evaluation::write_report(done, o.out_dir, ro);
  const auto total = evaluation::overall_rate(done);
  for (const auto& g : evaluation::rates_by_water(done))
    if (g.detection_rate) std::printf("  water %-16s detection rate %.3f (%d of %d)\n", g.label.c_str(), *g.detection_rate, g.correct, g.visible);
  for (const auto& g : evaluation::rates_by_altitude(done))
    if (g.detection_rate) std::printf("  altitude %-13s detection rate %.3f (%d of %d)\n", g.label.c_str(), *g.detection_rate, g.correct, g.visible);
  if (total.detection_rate)
    std::printf("detection rate: %.3f (%d of %d frames with a visible cable, %zu sequences)\n", *total.detection_rate,
                total.correct, total.visible, done.size());
  else
    std::printf("detection rate: - (no frame with a visible cable)\n");
  if (total.false_alarm_rate)
    std::printf("false-alarm rate: %.3f (%d of %d frames without one)\n", *total.false_alarm_rate, total.false_alarms,
                total.absent);
  std::printf("report: %s/summary.md (%zu files)\n", o.out_dir.c_str(), files.size());
  if (o.save_frames) std::printf("frames: %s/frames/\n", o.out_dir.c_str());
  if (failed) {
    std::fprintf(stderr, "murk-track campaign: %d of %zu sequences failed\n", failed, sequences.size());
    return 1;
  }
  if (o.min_detection_rate && (!total.detection_rate || *total.detection_rate < *o.min_detection_rate)) {
    std::fprintf(stderr, "murk-track campaign: detection rate below the required %.3f\n", *o.min_detection_rate);
    return 3;
  }
  return 0;
}

}  // namespace murk::track
