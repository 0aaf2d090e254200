#include "murk/core/scene/render_desc.h"
#include "murk/core/scene/map_reader.h"

namespace murk::scene {

namespace {

void camera(MapReader& top, CameraDesc& c, Diagnostics& d) {
  MapReader m(top.get("camera"), "camera", d);
  if (!m.valid()) return;
  if (auto v = m.integer("width")) {
    if (check_range(*v, Range::closed(8, 8192), m.path("width"), d)) c.width = *v;
  }
  if (auto v = m.integer("height")) {
    if (check_range(*v, Range::closed(8, 8192), m.path("height"), d)) c.height = *v;
  }
  if (auto v = m.number("fov_deg")) {
    if (check_range(*v, Range::closed(1.0, 170.0), m.path("fov_deg"), d)) c.fov_deg = *v;
  }
  const bool has_k = m.has("fx") || m.has("fy") || m.has("cx") || m.has("cy");
  if (has_k && c.fov_deg) d.error(m.path("fov_deg"), "give fov_deg or fx, fy, cx, cy, not both");
  if (has_k) {
    auto fx = m.number("fx", true), fy = m.number("fy", true), cx = m.number("cx", true), cy = m.number("cy", true);
    if (fx && check_positive(*fx, m.path("fx"), d)) c.fx = fx;
    if (fy && check_positive(*fy, m.path("fy"), d)) c.fy = fy;
    c.cx = cx;
    c.cy = cy;
  } else {
    for (const char* k : {"fx", "fy", "cx", "cy"}) m.allow(k);
    if (!c.fov_deg) c.fov_deg = 70.0;
  }
  if (m.has("distortion")) {
    MapReader dm(m.get("distortion"), m.path("distortion"), d);
    for (auto [key, field] : {std::pair{"k1", &c.k1}, {"k2", &c.k2}, {"p1", &c.p1}, {"p2", &c.p2}, {"k3", &c.k3}})
      if (auto v = dm.number(key)) *field = *v;
    dm.finish();
  } else {
    m.allow("distortion");
  }
  if (auto v = m.boolean("flat_port")) c.flat_port = *v;
  if (auto v = m.number("vignetting")) {
    if (check_range(*v, Range::closed(0.0, 1.0), m.path("vignetting"), d)) c.vignetting = *v;
  }
  if (m.has("offset")) {
    if (auto v = read_vec3(m.get("offset"), m.path("offset"), d)) c.offset = Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
  } else {
    m.allow("offset");
  }
  if (auto v = m.number("tilt_deg")) {
    if (check_range(*v, Range::closed(-90.0, 180.0), m.path("tilt_deg"), d)) c.tilt_deg = *v;
  }
  if (auto v = m.choice("sensor", {"cie_srgb", "mono_machine_vision"})) c.sensor = *v;
  if (auto v = m.number("exposure_s")) {
    if (check_positive(*v, m.path("exposure_s"), d)) c.exposure_s = *v;
  }
  if (auto v = m.number("gain")) {
    if (check_positive(*v, m.path("gain"), d)) c.gain = *v;
  }
  if (auto v = m.boolean("auto_exposure")) c.auto_exposure = *v;
  if (auto v = m.boolean("white_balance")) c.white_balance = *v;
  if (m.has("noise")) {
    MapReader nm(m.get("noise"), m.path("noise"), d);
    if (auto v = nm.number("full_well_e", true)) {
      if (check_positive(*v, nm.path("full_well_e"), d)) c.full_well_e = *v;
    }
    if (auto v = nm.number("read_noise_e")) {
      if (check_non_negative(*v, nm.path("read_noise_e"), d)) c.read_noise_e = *v;
    }
    if (auto v = nm.integer("seed")) {
      if (check_non_negative(*v, nm.path("seed"), d)) c.seed = static_cast<unsigned>(*v);
    }
    nm.finish();
  } else {
    m.allow("noise");
  }
  if (auto v = m.integer("bits")) {
    if (*v != 8 && *v != 16) d.error(m.path("bits"), "must be 8 or 16, got " + std::to_string(*v));
    else c.bits = *v;
  }
  if (auto v = m.boolean("peak_blur")) c.peak_blur = *v;
  if (m.has("motion_blur")) {
    MapReader bm(m.get("motion_blur"), m.path("motion_blur"), d);
    if (auto v = bm.integer("samples", true)) {
      if (check_range(*v, Range::closed(2, 64), bm.path("samples"), d)) c.motion_blur_samples = *v;
    }
    bm.finish();
  } else {
    m.allow("motion_blur");
  }
  m.finish();
}

void trajectory(MapReader& top, TrajectoryDesc& t, Diagnostics& d) {
  if (!top.has("trajectory")) {
    top.missing("trajectory");
    return;
  }
  MapReader m(top.get("trajectory"), "trajectory", d);
  if (!m.valid()) return;
  if (auto v = m.number("frame_rate")) {
    if (check_range(*v, Range::open_closed(0.0, 1000.0), m.path("frame_rate"), d)) t.frame_rate = *v;
  }
  if (auto v = m.number("duration_s")) {
    if (check_positive(*v, m.path("duration_s"), d)) t.duration_s = *v;
  }
  const bool has_waypoints = m.has("waypoints"), has_generator = m.has("generator");
  if (has_waypoints == has_generator) {
    d.error(m.path(), has_waypoints ? "give waypoints or a generator, not both" : "give waypoints or a generator",
            m.line());
  }
  if (has_waypoints) {
    t.kind = TrajectoryKind::waypoints;
    const Node w = m.get("waypoints");
    if (!w.is_sequence() || w.size() == 0) {
      d.error(m.path("waypoints"), "must be a non-empty list of {t, position, yaw_deg, pitch_deg, roll_deg}",
              line_of(w));
    } else {
      for (std::size_t i = 0; i < w.size(); ++i) {
        MapReader wm(w[i], index_path(m.path("waypoints"), i), d);
        if (!wm.valid()) continue;
        WaypointDesc p;
        if (auto v = wm.number("t", true)) p.t = *v;
        if (wm.has("position")) {
          if (auto v = read_vec3(wm.get("position"), wm.path("position"), d))
            p.position = Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
        } else {
          wm.missing("position");
        }
        if (auto v = wm.number("yaw_deg")) p.yaw_deg = *v;
        if (auto v = wm.number("pitch_deg")) p.pitch_deg = *v;
        if (auto v = wm.number("roll_deg")) p.roll_deg = *v;
        if (!t.waypoints.empty() && !(p.t > t.waypoints.back().t))
          d.error(wm.path("t"), "waypoint times must increase, got " + format_number(p.t) + " after " +
                                    format_number(t.waypoints.back().t));
        t.waypoints.push_back(p);
        wm.finish();
      }
    }
  } else {
    m.allow("waypoints");
  }
  if (has_generator) {
    MapReader g(m.get("generator"), m.path("generator"), d);
    if (g.valid()) {
      if (auto v = g.choice("type", {"follow_cable", "lawnmower", "straight_pass", "crossing_pass"}, true))
        t.kind = *v == "follow_cable"    ? TrajectoryKind::follow_cable
                 : *v == "lawnmower"     ? TrajectoryKind::lawnmower
                 : *v == "straight_pass" ? TrajectoryKind::straight_pass
                                         : TrajectoryKind::crossing_pass;
      if (auto v = g.string("cable")) {
        // Whether the scene has it is checked where both meet (FrameMaker).
        if (v->empty()) d.error(g.path("cable"), "must not be empty (leave it out for the scene's first cable)");
        else t.cable = *v;
      }
      if (auto v = g.number("at_m")) {
        if (check_non_negative(*v, g.path("at_m"), d)) t.at_m = *v;
      }
      if (auto v = g.number("angle_deg")) {
        if (check_range(*v, Range::closed(-180.0, 180.0), g.path("angle_deg"), d)) t.angle_deg = *v;
      }
      if (auto v = g.number("length")) {
        if (check_positive(*v, g.path("length"), d)) t.length = *v;
      }
      if (auto v = g.number("altitude")) {
        if (check_positive(*v, g.path("altitude"), d)) t.altitude = *v;
      }
      if (auto v = g.number("lateral_offset")) t.lateral_offset = *v;
      if (auto v = g.number("speed")) {
        if (check_positive(*v, g.path("speed"), d)) t.speed = *v;
      }
      if (auto v = g.number("heading_noise_deg")) {
        if (check_non_negative(*v, g.path("heading_noise_deg"), d)) t.heading_noise_deg = *v;
      }
      if (auto v = g.number("spacing")) {
        if (check_positive(*v, g.path("spacing"), d)) t.spacing = *v;
      }
      if (auto v = g.integer("seed")) {
        if (check_non_negative(*v, g.path("seed"), d)) t.seed = static_cast<unsigned>(*v);
      }
      for (auto [key, field] : {std::pair{"from", &t.from}, {"to", &t.to}}) {
        const Node n = g.get(key);
        if (!n.defined()) continue;
        const auto v = read_number_list(n, g.path(key), d);
        if (v && v->size() == 2) *field = Eigen::Vector2d((*v)[0], (*v)[1]);
        else if (v) d.error(g.path(key), "must be [x, y]", line_of(n));
      }
      if ((t.kind == TrajectoryKind::straight_pass || t.kind == TrajectoryKind::lawnmower) &&
          (!g.has("from") || !g.has("to")))
        d.error(g.path(), "a " + std::string(t.kind == TrajectoryKind::lawnmower ? "lawnmower" : "straight_pass") +
                              " needs from: [x, y] and to: [x, y]",
                g.line());
      g.finish();
    }
  } else {
    m.allow("generator");
  }
  m.finish();
}

}  // namespace

RenderDesc load_render_string(const std::string& yaml, const std::string& source) {
  return load_render(parse_yaml(yaml, source), source);
}

RenderDesc load_render(const Node& root, const std::string& source) {
  Diagnostics d;
  RenderDesc r;
  MapReader top(root, "", d);
  if (!top.valid()) {
    if (d.empty()) d.error("", "the render file is empty");
    throw SceneError(source, d.items());
  }
  camera(top, r.camera, d);
  trajectory(top, r.trajectory, d);
  top.finish();
  if (!d.empty()) throw SceneError(source, d.items());
  return r;
}

RenderDesc load_render_file(const std::string& path) {
  return load_render_string(read_text_file(path, "render file"), path);
}

}  // namespace murk::scene
