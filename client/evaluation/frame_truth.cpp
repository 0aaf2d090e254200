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
  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

 private:
  std::string source_;
};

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
    const std::string rp = "centreline[" + std::to_string(i) + "]";
    if (!runs[i].is_array()) r.fail(rp, "must be a list of [x, y] points");
    std::vector<cv::Point2d> run;
    for (std::size_t p = 0; p < runs[i].size(); ++p) {
      const json& pt = runs[i][p];
      const std::string pp = rp + "[" + std::to_string(p) + "]";
      if (!pt.is_array() || pt.size() != 2) r.fail(pp, "must be [x, y]");
      run.emplace_back(r.number(pt[0], pp + "[0]"), r.number(pt[1], pp + "[1]"));
    }
    if (!run.empty()) t.centreline.push_back(std::move(run));
  }
  if (t.cable_visible && t.centreline.empty()) r.fail("centreline", "is empty but cable_visible is true");
  return t;
}

FrameTruth read_frame_truth(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the truth file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_frame_truth(ss.str(), path);
}

}  // namespace murk::evaluation
