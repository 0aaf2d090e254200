#include "murk/core/scene/cable_loader.h"

#include <algorithm>
#include <cmath>

#include "murk/core/scene/cable_route.h"

namespace murk::scene {

namespace {

constexpr Range kDepth = Range::closed(0.0, 1e4);  // m below the seabed (Bounds, as sizes)

// A list of [x, y, z] points, each inside the domain; at least `min_points`.
bool read_points(const Node& pts, const std::string& path, std::size_t min_points, Diagnostics& d,
                 const PointCheck& check, std::vector<Vec3>& out) {
  if (!pts.is_sequence() || pts.size() < min_points) {
    d.error(path, "must be a list of at least " + std::to_string(min_points) + " point" +
                      (min_points == 1 ? "" : "s") + " [x, y, z]",
            line_of(pts));
    return false;
  }
  bool ok = true;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const std::string pp = index_path(path, k);
    if (auto v = read_vec3(pts[k], pp, d)) {
      out.emplace_back((*v)[0], (*v)[1], (*v)[2]);
      check(out.back(), pp, line_of(pts[k]));
    } else {
      ok = false;
    }
  }
  return ok;
}

// The single burial number (m >= 0).
std::optional<double> read_burial_number(const Node& n, const std::string& path, Diagnostics& d) {
  const auto v = read_number(n, path, d);
  if (!v) return std::nullopt;
  if (!check_range(*v, kDepth, path, d)) return std::nullopt;
  return v;
}

// [[s_m, depth_m], ...]: s >= 0 strictly increasing, depth in kDepth.
std::optional<std::vector<BurialPoint>> read_profile(const Node& n, const std::string& path, Diagnostics& d) {
  if (n.size() == 0) {
    d.error(path, "must be a number or a list of [s_m, depth_m] points", line_of(n));
    return std::nullopt;
  }
  std::vector<BurialPoint> out;
  bool ok = true;
  for (std::size_t k = 0; k < n.size(); ++k) {
    const std::string pp = index_path(path, k);
    const auto v = read_number_list(n[k], pp, d);
    if (!v) {
      ok = false;
      continue;
    }
    if (v->size() != 2) {
      d.error(pp, "must be [s_m, depth_m]", line_of(n[k]));
      ok = false;
      continue;
    }
    const BurialPoint b{(*v)[0], (*v)[1]};
    if (!check_range(b.s_m, Range::closed(0.0, 1e6), index_path(pp, 0), d)) ok = false;
    if (!check_range(b.depth_m, kDepth, index_path(pp, 1), d)) ok = false;
    if (!out.empty() && !(b.s_m > out.back().s_m)) {
      d.error(index_path(pp, 0), "arc lengths must increase, got " + format_number(b.s_m) + " after " +
                                     format_number(out.back().s_m), line_of(n[k]));
      ok = false;
    }
    out.push_back(b);
  }
  if (!ok) return std::nullopt;
  return out;
}

// Sections: one line through all their points, and a profile that holds
// each section's burial and goes from one to the next over one cable
// diameter centred on the join (less where a section is short).
bool read_sections(const Node& n, const std::string& path, Diagnostics& d, const PointCheck& check, CableDesc& c) {
  if (!n.is_sequence() || n.size() == 0) {
    d.error(path, "must be a list of sections {points, burial}", line_of(n));
    return false;
  }
  std::vector<std::size_t> first;  // each section's first point, in c.points
  std::vector<double> sink;
  bool ok = true;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string sp = index_path(path, i);
    MapReader m(n[i], sp, d);
    if (!m.valid()) {
      ok = false;
      continue;
    }
    std::vector<Vec3> pts;
    const Node& p = m.get("points");
    if (!p.defined()) {
      m.missing("points");
      ok = false;
    } else if (read_points(p, m.path("points"), i == 0 ? 2 : 1, d, check, pts)) {
      // A later section starts where the one before ended: its first point
      // may repeat that end.
      if (!c.points.empty() && (pts.front() - c.points.back()).norm() < 1e-9) pts.erase(pts.begin());
      if (pts.empty()) {
        d.error(m.path("points"), "must continue the cable past the previous section's end", line_of(p));
        ok = false;
      }
      first.push_back(c.points.empty() ? 0 : c.points.size() - 1);
      c.points.insert(c.points.end(), pts.begin(), pts.end());
    } else {
      ok = false;
    }
    double b = 0.0;
    if (const Node& bn = m.get("burial"); bn.defined()) {
      if (auto v = read_burial_number(bn, m.path("burial"), d)) b = *v;
      else ok = false;
    }
    sink.push_back(sink_of_burial(b, c.radius_m));
    m.finish();
  }
  if (!ok) return false;
  // Arc length at each section's first point (control points lie on the curve).
  CableDesc plain = c;
  plain.burial_profile.clear();
  plain.burial_m = 0.0;
  const CableRoute at_points = cable_route(plain, 1);
  std::vector<double> start;
  for (std::size_t f : first) start.push_back(at_points.s_m[f]);
  start.push_back(at_points.length_m());
  c.burial_profile.push_back({0.0, sink[0]});
  for (std::size_t i = 1; i < sink.size(); ++i) {
    const double before = start[i] - start[i - 1], after = start[i + 1] - start[i];
    if (!(before > 0.0) || !(after > 0.0)) {
      d.error(index_path(path, before > 0.0 ? i : i - 1), "has no length");
      return false;
    }
    const double w = std::min({c.radius_m, 0.25 * before, 0.25 * after});
    c.burial_profile.push_back({start[i] - w, sink[i - 1]});
    c.burial_profile.push_back({start[i] + w, sink[i]});
  }
  // The first point at s = 0 is redundant when the first join's ramp does not reach it.
  if (c.burial_profile.size() > 1 && c.burial_profile[1].s_m <= 0.0) c.burial_profile.erase(c.burial_profile.begin());
  return true;
}

}  // namespace

double sink_of_burial(double b, double radius_m) { return b > 0.0 ? b + 2.0 * radius_m : 0.0; }

bool read_cable_line(MapReader& m, CableDesc& c, const PointCheck& check) {
  Diagnostics& d = m.diag();
  const Node& pts = m.get("points");
  const Node& sections = m.get("sections");
  const Node& burial = m.get("burial");
  if (!pts.defined() && !sections.defined()) {
    m.missing("points");
    return false;
  }
  if (pts.defined() && sections.defined()) {
    d.error(m.path("sections"), "a cable has points or sections, not both", line_of(sections));
    return false;
  }
  if (sections.defined()) {
    if (burial.defined()) {
      d.error(m.path("burial"), "goes in each section when a cable has sections", line_of(burial));
      return false;
    }
    return read_sections(sections, m.path("sections"), d, check, c);
  }
  if (!read_points(pts, m.path("points"), 2, d, check, c.points)) return false;
  if (!burial.defined()) return true;
  if (burial.is_sequence()) {
    auto p = read_profile(burial, m.path("burial"), d);
    if (!p) return false;
    c.burial_profile = std::move(*p);
    return true;
  }
  const auto b = read_burial_number(burial, m.path("burial"), d);
  if (!b) return false;
  c.burial_m = *b;
  return true;
}

}  // namespace murk::scene
