#include "murk/core/render/truth_file.h"

#include <cstdio>
#include <sstream>

namespace murk::render {

namespace {

void points(std::ostream& os, const std::vector<Eigen::Vector2d>& run) {
  os << "[";
  for (std::size_t i = 0; i < run.size(); ++i) os << (i ? ", " : "") << "[" << run[i].x() << ", " << run[i].y() << "]";
  os << "]";
}

// A JSON string: ids are the scene's words, but quote what must be quoted.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      char u[8];
      std::snprintf(u, sizeof u, "\\u%04x", static_cast<unsigned>(c));
      out += u;
      continue;
    }
    out += c;
  }
  return out + "\"";
}

void cable(std::ostream& os, const CableTruth& c) {
  os << "    {\"id\": " << quoted(c.id) << ", \"label\": " << c.label << ", \"visible\": " << (c.visible ? "true" : "false")
     << ",\n     \"contrast\": ";
  if (c.contrast) {
    const CableContrast& k = *c.contrast;
    os << "{\"contrast_to_noise\": " << k.contrast_to_noise << ", \"cable_level\": " << k.cable_level
       << ", \"seabed_level\": " << k.seabed_level << ", \"noise\": " << k.noise << ", \"cable_pixels\": " << k.cable_pixels
       << ", \"seabed_pixels\": " << k.seabed_pixels << "}";
  } else {
    os << "null";
  }
  os << ",\n     \"runs\": [";
  for (std::size_t r = 0; r < c.runs.size(); ++r) {
    const CableRun& run = c.runs[r];
    os << (r ? ",\n              " : "") << "{\"cover\": \"" << scene::to_string(run.cover) << "\", \"seen\": "
       << (run.seen ? "true" : "false") << ", \"s_m\": [" << run.s_begin_m << ", " << run.s_end_m << "], \"points\": ";
    points(os, run.points);
    os << "}";
  }
  os << "]}";
}

}  // namespace

std::string truth_json(const GroundTruth& t) {
  std::ostringstream os;
  os.precision(9);
  const auto& k = t.intrinsics;
  const auto& q = t.world_from_camera;
  const auto& v = t.pose.world_from_vehicle;
  os << "{\n  \"truth_version\": " << kTruthVersion << ",\n  \"index\": " << t.index << ",\n  \"t\": " << t.pose.t << ",\n"
     << "  \"vehicle\": {\"position\": [" << t.pose.position.x() << ", " << t.pose.position.y() << ", "
     << t.pose.position.z() << "], \"world_from_vehicle_wxyz\": [" << v.w() << ", " << v.x() << ", " << v.y() << ", "
     << v.z() << "]},\n"
     << "  \"camera\": {\"position\": [" << t.camera_position.x() << ", " << t.camera_position.y() << ", "
     << t.camera_position.z() << "], \"world_from_camera_wxyz\": [" << q.w() << ", " << q.x() << ", " << q.y() << ", "
     << q.z() << "], \"frame\": \"x right, y down, z forward\"},\n"
     << "  \"intrinsics\": {\"width\": " << k.width << ", \"height\": " << k.height << ", \"fx\": " << k.fx
     << ", \"fy\": " << k.fy << ", \"cx\": " << k.cx << ", \"cy\": " << k.cy << ", \"distortion\": [" << k.distortion.k1
     << ", " << k.distortion.k2 << ", " << k.distortion.p1 << ", " << k.distortion.p2 << ", " << k.distortion.k3
     << "]},\n";
  const CableTruth* followed = nullptr;
  for (const auto& c : t.cables)
    if (c.label == t.followed_label) followed = &c;
  os << "  \"followed_cable\": ";
  if (followed) os << "{\"id\": " << quoted(followed->id) << ", \"label\": " << followed->label << "}";
  else os << "null";
  os << ",\n  \"cable_visible\": " << (t.cable_visible ? "true" : "false") << ",\n  \"centreline\": [";
  for (std::size_t r = 0; r < t.centreline.size(); ++r) {
    os << (r ? ", " : "");
    points(os, t.centreline[r]);
  }
  os << "],\n  \"cables\": [";
  for (std::size_t c = 0; c < t.cables.size(); ++c) {
    os << (c ? ",\n" : "\n");
    cable(os, t.cables[c]);
  }
  os << (t.cables.empty() ? "" : "\n  ") << "]\n}\n";
  return os.str();
}

}  // namespace murk::render
