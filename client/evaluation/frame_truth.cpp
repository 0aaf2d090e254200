#include "murk/client/evaluation/frame_truth.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace murk::evaluation {

namespace {

using nlohmann::json;

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw std::runtime_error(source_ + ": " + (path.empty() ? "" : path + ": ") + what);
  }
  const json& at(const json& j, const std::string& key, const std::string& path) const {
    if (!j.is_object()) fail(path, "must be an object");
    const auto it = j.find(key);
    if (it == j.end()) fail(join(path, key), "missing");
    return *it;
  }
  double number(const json& j, const std::string& path) const {
    if (!j.is_number()) fail(path, "must be a number, got " + j.dump());
    return j.get<double>();
  }
  double number(const json& j, const std::string& key, const std::string& path) const {
    return number(at(j, key, path), join(path, key));
  }
  template <std::size_t N>
  std::array<double, N> numbers(const json& j, const std::string& key, const std::string& path) const {
    const json& a = at(j, key, path);
    const std::string p = join(path, key);
    if (!a.is_array() || a.size() != N) fail(p, "must be a list of " + std::to_string(N) + " numbers");
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = number(a[i], p + "[" + std::to_string(i) + "]");
    return out;
  }
  bool boolean(const json& j, const std::string& key, const std::string& path) const {
    const json& v = at(j, key, path);
    if (!v.is_boolean()) fail(join(path, key), "must be true or false");
    return v.get<bool>();
  }
  int whole(const json& j, const std::string& key, const std::string& path, int lo, int hi) const {
    const json& v = at(j, key, path);
    if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi)
      fail(join(path, key), "must be a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v.get<int>();
  }
  // A list of [x, y] points.
  std::vector<cv::Point2d> points(const json& a, const std::string& path) const {
    if (!a.is_array()) fail(path, "must be a list of [x, y] points");
    std::vector<cv::Point2d> run;
    for (std::size_t p = 0; p < a.size(); ++p) {
      const json& pt = a[p];
      const std::string pp = path + "[" + std::to_string(p) + "]";
      if (!pt.is_array() || pt.size() != 2) fail(pp, "must be [x, y]");
      run.emplace_back(number(pt[0], pp + "[0]"), number(pt[1], pp + "[1]"));
    }
    return run;
  }
  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

 private:
  std::string source_;
};

// Version 2's followed_cable and cables.
void read_cables(const Reader& r, const json& j, FrameTruth& t) {
  const json& followed = r.at(j, "followed_cable", "");
  if (!followed.is_null()) t.followed_label = r.whole(followed, "label", "followed_cable", 1, 255);
  const json& cables = r.at(j, "cables", "");
  if (!cables.is_array()) r.fail("cables", "must be a list");
  for (std::size_t i = 0; i < cables.size(); ++i) {
    const std::string cp = "cables[" + std::to_string(i) + "]";
    const json& c = cables[i];
    CableTruth ct;
    const json& id = r.at(c, "id", cp);
    if (!id.is_string()) r.fail(cp + ".id", "must be a string");
    ct.id = id.get<std::string>();
    ct.label = r.whole(c, "label", cp, 1, 255);
    ct.visible = r.boolean(c, "visible", cp);
    const json& contrast = r.at(c, "contrast", cp);
    if (!contrast.is_null()) ct.contrast_to_noise = r.number(contrast, "contrast_to_noise", cp + ".contrast");
    const json& runs = r.at(c, "runs", cp);
    if (!runs.is_array()) r.fail(cp + ".runs", "must be a list");
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const std::string rp = cp + ".runs[" + std::to_string(k) + "]";
      CableRunTruth run;
      const json& cover = r.at(runs[k], "cover", rp);
      const std::string word = cover.is_string() ? cover.get<std::string>() : "";
      if (word == "exposed") run.cover = CableCover::exposed;
      else if (word == "partly_covered") run.cover = CableCover::partly_covered;
      else if (word == "buried") run.cover = CableCover::buried;
      else r.fail(rp + ".cover", "must be exposed, partly_covered or buried, got " + cover.dump());
      run.seen = r.boolean(runs[k], "seen", rp);
      const auto s = r.numbers<2>(runs[k], "s_m", rp);
      run.s_begin_m = s[0];
      run.s_end_m = s[1];
      run.points = r.points(r.at(runs[k], "points", rp), rp + ".points");
      ct.runs.push_back(std::move(run));
    }
    t.cables.push_back(std::move(ct));
  }
  if (t.followed_label > 0 && !t.followed())
    r.fail("followed_cable.label", "names no cable in cables (" + std::to_string(t.followed_label) + ")");
}

}  // namespace

FrameTruth parse_frame_truth(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw std::runtime_error(source + ": not JSON: " + e.what());
  }
  const Reader r(source);
  FrameTruth t;
  if (j.is_object() && j.contains("truth_version")) {
    const json& v = j["truth_version"];
    if (!v.is_number_integer() || v.get<long long>() < 1) r.fail("truth_version", "must be a whole number >= 1");
    if (v.get<long long>() > kNewestTruthVersion)
      r.fail("truth_version", "is " + v.dump() + "; this client reads versions up to " +
                                  std::to_string(kNewestTruthVersion) + " (a newer murk wrote it)");
    t.version = v.get<int>();
  }
  const json& index = r.at(j, "index", "");
  if (!index.is_number_integer() || index.get<long long>() < 0) r.fail("index", "must be a whole number >= 0");
  t.index = index.get<int>();
  t.t = r.number(j, "t", "");
  const json& vehicle = r.at(j, "vehicle", "");
  t.vehicle_position = r.numbers<3>(vehicle, "position", "vehicle");
  t.world_from_vehicle_wxyz = r.numbers<4>(vehicle, "world_from_vehicle_wxyz", "vehicle");
  const json& camera = r.at(j, "camera", "");
  t.camera_position = r.numbers<3>(camera, "position", "camera");
  t.world_from_camera_wxyz = r.numbers<4>(camera, "world_from_camera_wxyz", "camera");

  const json& k = r.at(j, "intrinsics", "");
  auto size = [&](const char* key) {
    const json& v = r.at(k, key, "intrinsics");
    if (!v.is_number_integer() || v.get<long long>() < 1 || v.get<long long>() > 100000)
      r.fail(std::string("intrinsics.") + key, "must be a whole number of pixels, got " + v.dump());
    return v.get<int>();
  };
  t.intrinsics.width = size("width");
  t.intrinsics.height = size("height");
  t.intrinsics.fx = r.number(k, "fx", "intrinsics");
  t.intrinsics.fy = r.number(k, "fy", "intrinsics");
  if (t.intrinsics.fx <= 0 || t.intrinsics.fy <= 0) r.fail("intrinsics", "fx and fy must be positive");
  t.intrinsics.cx = r.number(k, "cx", "intrinsics");
  t.intrinsics.cy = r.number(k, "cy", "intrinsics");
  t.intrinsics.distortion = r.numbers<5>(k, "distortion", "intrinsics");

  const json& visible = r.at(j, "cable_visible", "");
  if (!visible.is_boolean()) r.fail("cable_visible", "must be true or false");
  t.cable_visible = visible.get<bool>();
  const json& runs = r.at(j, "centreline", "");
  if (!runs.is_array()) r.fail("centreline", "must be a list of runs");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    std::vector<cv::Point2d> run = r.points(runs[i], "centreline[" + std::to_string(i) + "]");
    if (!run.empty()) t.centreline.push_back(std::move(run));
  }
  if (t.cable_visible && t.centreline.empty()) r.fail("centreline", "is empty but cable_visible is true");
  if (t.version >= 2) read_cables(r, j, t);
  return t;
}

const CableTruth* FrameTruth::followed() const {
  for (const auto& c : cables)
    if (c.label == followed_label) return &c;
  return nullptr;
}

FrameTruth read_frame_truth(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the truth file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_frame_truth(ss.str(), path);
}

namespace {
json points_json(const std::vector<cv::Point2d>& run) {
  json r = json::array();
  for (const auto& p : run) r.push_back({p.x, p.y});
  return r;
}
const char* cover_word(CableCover c) {
  return c == CableCover::exposed ? "exposed" : c == CableCover::partly_covered ? "partly_covered" : "buried";
}
}  // namespace

std::string frame_truth_json(const FrameTruth& t) {
  json j;
  j["truth_version"] = kNewestTruthVersion;
  j["index"] = t.index;
  j["t"] = t.t;
  j["vehicle"] = {{"position", t.vehicle_position}, {"world_from_vehicle_wxyz", t.world_from_vehicle_wxyz}};
  j["camera"] = {{"position", t.camera_position},
                 {"world_from_camera_wxyz", t.world_from_camera_wxyz},
                 {"frame", "x right, y down, z forward"}};
  const auto& k = t.intrinsics;
  j["intrinsics"] = {{"width", k.width}, {"height", k.height}, {"fx", k.fx}, {"fy", k.fy},
                     {"cx", k.cx},       {"cy", k.cy},         {"distortion", k.distortion}};
  const CableTruth* f = t.followed();
  j["followed_cable"] = f ? json{{"id", f->id}, {"label", f->label}} : json(nullptr);
  j["cable_visible"] = t.cable_visible;
  json runs = json::array();
  for (const auto& run : t.centreline) runs.push_back(points_json(run));
  j["centreline"] = runs;
  json cables = json::array();
  for (const auto& c : t.cables) {
    json cr = json::array();
    for (const auto& r : c.runs)
      cr.push_back({{"cover", cover_word(r.cover)},
                    {"seen", r.seen},
                    {"s_m", {r.s_begin_m, r.s_end_m}},
                    {"points", points_json(r.points)}});
    cables.push_back({{"id", c.id},
                      {"label", c.label},
                      {"visible", c.visible},
                      {"contrast", c.contrast_to_noise ? json{{"contrast_to_noise", *c.contrast_to_noise}} : json(nullptr)},
                      {"runs", cr}});
  }
  j["cables"] = cables;
  return j.dump(2) + "\n";
}

}  // namespace murk::evaluation
