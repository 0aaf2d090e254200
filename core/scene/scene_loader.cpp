#include "murk/core/scene/scene_loader.h"

#include <fstream>
#include <sstream>

#include "murk/core/scene/scene_loader_internal.h"
#include "murk/core/scene/tables/seabed_tables.h"

namespace murk::scene {
namespace detail {

SceneDesc Loader::load(const Node& root) {
  SceneDesc s;
  if (!root.defined() || root.is_null()) {
    d_.error("", "the scene is empty");
    return s;
  }
  MapReader top(root, "", d_);
  if (!top.valid()) return s;
  if (auto v = top.string("name")) s.name = *v;
  if (auto v = top.string("description")) s.description = *v;
  spectrum(top, s);
  domain(top, s);
  if (top.has("water")) {
    if (auto w = water(top.get("water"), "water")) s.water = *w;
    MapReader wm(top.get("water"), "water", d_);
    if (wm.valid()) {
      layers(wm, s);
      plume(wm, s);
    }
  } else {
    top.missing("water");
  }
  seabed(top, s);
  objects(top, s);
  vehicle(top, s);  // before lights: vehicle lamps are placed through its pose
  lights(top, s);
  solver(top, s);
  top.finish();
  return s;
}

void Loader::set_wavelengths(const std::vector<double>& centres, const std::string& path,
                             SceneDesc& s) {
  try {
    s.wavelengths = Wavelengths(centres);
  } catch (const std::invalid_argument& e) {
    d_.error(path, e.what());
  }
}

void Loader::spectrum(MapReader& top, SceneDesc& s) {
  MapReader m(top.get("spectrum"), "spectrum", d_);
  if (!m.valid()) return;
  const bool has_list = m.has("bands");
  const bool has_range = m.has("start") || m.has("stop") || m.has("step");
  if (has_list && has_range) {
    d_.error(m.path("bands"), "give either bands or start/stop/step, not both", m.line());
  }
  if (has_list) {
    const Node b = m.get("bands");
    if (auto v = read_number_list(b, m.path("bands"), d_)) {
      bool ok = true;
      for (std::size_t i = 0; i < v->size(); ++i) {
        if (!check_range((*v)[i], kBandRange, index_path(m.path("bands"), i), d_)) ok = false;
        if (i > 0 && !((*v)[i] > (*v)[i - 1])) {
          d_.error(index_path(m.path("bands"), i),
                   "bands must be strictly increasing, got " + format_number((*v)[i]) +
                       " after " + format_number((*v)[i - 1]),
                   line_of(b[i]));
          ok = false;
        }
      }
      if (v->size() > static_cast<std::size_t>(spectral::kMaxBands)) {
        d_.error(m.path("bands"), "at most " + std::to_string(spectral::kMaxBands) +
                                      " bands, got " + std::to_string(v->size()));
        ok = false;
      }
      if (ok) set_wavelengths(*v, m.path("bands"), s);
    }
  } else if (has_range) {
    const auto start = m.number("start", true);
    const auto stop = m.number("stop", true);
    const auto step = m.number("step", true);
    if (start && stop && step) {
      bool ok = check_range(*start, kBandRange, m.path("start"), d_) &
                check_range(*stop, kBandRange, m.path("stop"), d_) &
                check_positive(*step, m.path("step"), d_);
      if (*stop < *start) {
        d_.error(m.path("stop"), "must be >= start (" + format_number(*start) + "), got " +
                                     format_number(*stop));
        ok = false;
      }
      if (ok && (*stop - *start) / *step + 1 > spectral::kMaxBands) {
        d_.error(m.path("step"), "gives more than " + std::to_string(spectral::kMaxBands) +
                                     " bands");
        ok = false;
      }
      if (ok) set_wavelengths(Wavelengths::range(*start, *stop, *step).centres(), m.path("step"), s);
    }
  } else {
    m.allow("start");
    m.allow("stop");
    m.allow("step");
  }
  m.finish();
  wl_ = s.wavelengths;
}

void Loader::domain(MapReader& top, SceneDesc& s) {
  if (!top.has("domain")) {
    top.missing("domain");
    return;
  }
  MapReader m(top.get("domain"), "domain", d_);
  if (!m.valid()) return;
  DomainDesc& dom = s.domain;
  bool ok = true;
  const bool has_size = m.has("size");
  if (has_size && (m.has("min") || m.has("max"))) {
    d_.error(m.path("size"), "give either size (with optional origin) or min and max", m.line());
    ok = false;
  }
  if (has_size) {
    auto size = m.get("size");
    auto v = read_vec3(size, m.path("size"), d_);
    Vec3 origin = Vec3::Zero();
    if (m.has("origin")) {
      if (auto o = read_vec3(m.get("origin"), m.path("origin"), d_)) origin = to_vec(*o);
      else ok = false;
    } else {
      m.allow("origin");
    }
    if (v) {
      for (int i = 0; i < 3; ++i)
        if (!check_range((*v)[i], kSize, index_path(m.path("size"), i), d_)) ok = false;
      for (int i = 0; i < 3; ++i)
        if (!check_range(origin[i], kCoordinate, index_path(m.path("origin"), i), d_)) ok = false;
      dom.min = origin;
      dom.max = origin + to_vec(*v);
    } else {
      ok = false;
    }
  } else if (m.has("min") || m.has("max")) {
    auto lo = m.has("min") ? read_vec3(m.get("min"), m.path("min"), d_) : std::nullopt;
    auto hi = m.has("max") ? read_vec3(m.get("max"), m.path("max"), d_) : std::nullopt;
    if (!m.has("min")) m.missing("min");
    if (!m.has("max")) m.missing("max");
    m.allow("origin");
    if (lo && hi) {
      dom.min = to_vec(*lo);
      dom.max = to_vec(*hi);
      for (int i = 0; i < 3; ++i) {
        if (!check_range(dom.min[i], kCoordinate, index_path(m.path("min"), i), d_)) ok = false;
        if (!check_range(dom.max[i], kCoordinate, index_path(m.path("max"), i), d_)) ok = false;
        if (dom.max[i] > dom.min[i] && !check_range(dom.max[i] - dom.min[i], kSize, index_path(m.path("max"), i), d_))
          ok = false;
      }
      for (int i = 0; i < 3; ++i)
        if (!(dom.max[i] > dom.min[i])) {
          d_.error(index_path(m.path("max"), i),
                   "must be > min (" + format_number(dom.min[i]) + "), got " +
                       format_number(dom.max[i]) + ": the domain is empty");
          ok = false;
        }
    } else {
      ok = false;
    }
  } else {
    m.allow("min");
    m.allow("max");
    m.allow("origin");
    m.missing("size");
    ok = false;
  }
  if (auto v = m.choice("lateral", {"open", "periodic"}))
    dom.lateral = *v == "open" ? LateralBoundary::open : LateralBoundary::periodic;
  if (auto v = m.choice("top", {"open", "water_surface"}))
    dom.top = *v == "open" ? TopBoundary::open : TopBoundary::water_surface;
  if (auto v = m.choice("bottom", {"seabed", "open"}))
    dom.bottom = *v == "seabed" ? BottomBoundary::seabed : BottomBoundary::open;
  if (auto v = m.number("water_index")) {
    if (check_range(*v, Range::closed(1.0, 2.0), m.path("water_index"), d_)) dom.water_index = *v;
  }
  m.finish();
  domain_ok_ = ok;
}

void Loader::inside_domain(const Vec3& p, const std::string& path, int line, const SceneDesc& s) {
  if (!domain_ok_) return;
  const DomainDesc& dom = s.domain;
  if (dom.contains(p)) return;
  d_.error(path,
           "outside the domain " + fmt_vec(dom.min) + " .. " + fmt_vec(dom.max) + ", got " +
               fmt_vec(p),
           line);
}

std::optional<spectral::SpectralTable> Loader::table(const Node& n, const std::string& path,
                                                     bool must_cover_bands) {
  spectral::SpectralTable t;
  bool ok = true;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string p = index_path(path, i);
    if (!n[i].is_sequence() || n[i].size() != 2) {
      d_.error(p, "must be a [nm, value] pair", line_of(n[i]));
      ok = false;
      continue;
    }
    const auto nm = read_number(n[i][0], index_path(p, 0), d_);
    const auto v = read_number(n[i][1], index_path(p, 1), d_);
    if (!nm || !v) {
      ok = false;
      continue;
    }
    if (!t.nm.empty() && !(*nm > t.nm.back())) {
      d_.error(index_path(p, 0),
               "wavelengths must be strictly increasing, got " + format_number(*nm) + " after " +
                   format_number(t.nm.back()),
               line_of(n[i]));
      ok = false;
    }
    t.nm.push_back(*nm);
    t.value.push_back(*v);
  }
  if (!ok) return std::nullopt;
  if (must_cover_bands && (t.nm.front() > wl_[0] || t.nm.back() < wl_[wl_.size() - 1])) {
    d_.error(path,
             "table covers " + format_number(t.nm.front()) + " .. " + format_number(t.nm.back()) +
                 " nm but the bands span " + format_number(wl_[0]) + " .. " +
                 format_number(wl_[wl_.size() - 1]) + " nm",
             line_of(n));
    return std::nullopt;
  }
  return t;
}

std::optional<BandVector> Loader::band_values(const Node& n, const std::string& path,
                                              const Range& bounds,
                                              const std::vector<std::string>* named) {
  auto check = [&](double v, const std::string& p) { return check_range(v, bounds, p, d_); };
  if (n.is_scalar()) {
    if (const std::optional<double> number = n.number()) {
      const double v = *number;
      if (!std::isfinite(v)) {
        d_.error(path, "must be a finite number, got " + n.text(), line_of(n));
        return std::nullopt;
      }
      if (!check(v, path)) return std::nullopt;
      return BandVector(wl_.size(), v);
    }
    if (named) {
      if (std::find(named->begin(), named->end(), n.text()) != named->end())
        return std::nullopt;  // the caller resolves names
      std::string list;
      for (const auto& c : *named) list += (list.empty() ? "" : ", ") + c;
      std::string msg = "must be a number, a list per band, a [nm, value] table or one of " +
                        list + ", got \"" + n.text() + "\"";
      const std::string near = closest_word(n.text(), *named);
      if (!near.empty()) msg += " (did you mean \"" + near + "\"?)";
      d_.error(path, msg, line_of(n));
      return std::nullopt;
    }
    d_.error(path, "must be a number, got \"" + n.text() + "\"", line_of(n));
    return std::nullopt;
  }
  if (n.is_sequence() && n.size() > 0 && n[0].is_sequence()) {
    auto t = table(n, path, true);
    if (!t) return std::nullopt;
    bool ok = true;
    for (std::size_t i = 0; i < t->value.size(); ++i)
      if (!check(t->value[i], index_path(index_path(path, i), 1))) ok = false;
    if (!ok) return std::nullopt;
    return spectral::sample_at_centres(*t, wl_);
  }
  if (n.is_sequence()) {
    auto v = read_number_list(n, path, d_);
    if (!v) return std::nullopt;
    if (static_cast<int>(v->size()) != wl_.size()) {
      d_.error(path,
               "has " + std::to_string(v->size()) + " values but there are " +
                   std::to_string(wl_.size()) + " bands (give one per band, or a [nm, value] table)",
               line_of(n));
      return std::nullopt;
    }
    bool ok = true;
    for (std::size_t i = 0; i < v->size(); ++i)
      if (!check((*v)[i], index_path(path, i))) ok = false;
    if (!ok) return std::nullopt;
    return BandVector::from(*v);
  }
  d_.error(path, "must be a number, a list per band or a [nm, value] table", line_of(n));
  return std::nullopt;
}

std::optional<Vec3> Loader::point(MapReader& m, const std::string& key, bool required) {
  const Node n = m.get(key);
  if (!n.defined()) {
    if (required) m.missing(key);
    return std::nullopt;
  }
  if (auto v = read_vec3(n, m.path(key), d_)) return to_vec(*v);
  return std::nullopt;
}

std::optional<BandVector> Loader::albedo(MapReader& m, const std::string& key, bool required) {
  const Node n = m.get(key);
  if (!n.defined()) {
    if (required) m.missing(key);
    return std::nullopt;
  }
  const auto& names = seabed_material_names();
  if (n.is_scalar() && std::find(names.begin(), names.end(), n.text()) != names.end())
    return seabed_material_albedo(n.text(), wl_);
  return band_values(n, m.path(key), kUnit, &names);
}

void Loader::vehicle(MapReader& top, SceneDesc& s) {
  const Node n = top.get("vehicle");
  if (!n.defined()) {
    if (domain_ok_) {
      // Default pose: centred, halfway up.
      s.vehicle.position = 0.5 * (s.domain.min + s.domain.max);
    }
    return;
  }
  MapReader m(n, "vehicle", d_);
  if (!m.valid()) return;
  if (auto v = point(m, "position", true)) {
    s.vehicle.position = *v;
    inside_domain(*v, m.path("position"), line_of(m.get("position")), s);
  }
  if (auto v = m.number("yaw_deg")) s.vehicle.yaw_deg = *v;
  if (auto v = m.number("pitch_deg")) {
    if (check_range(*v, Range::closed(-90.0, 90.0), m.path("pitch_deg"), d_)) s.vehicle.pitch_deg = *v;
  }
  if (auto v = m.number("roll_deg")) {
    if (check_range(*v, Range::closed(-180.0, 180.0), m.path("roll_deg"), d_)) s.vehicle.roll_deg = *v;
  }
  m.finish();
}

}  // namespace detail

const std::vector<std::string>& seabed_material_names() {
  static const std::vector<std::string> names = {"sand", "mud", "rock"};
  return names;
}

BandVector seabed_material_albedo(const std::string& name, const Wavelengths& wl) {
  static const spectral::SpectralTable sand = spectral::make_table(tables::kSandAlbedo);
  static const spectral::SpectralTable mud = spectral::make_table(tables::kMudAlbedo);
  static const spectral::SpectralTable rock = spectral::make_table(tables::kRockAlbedo);
  if (name == "sand") return spectral::sample_at_centres(sand, wl);
  if (name == "mud") return spectral::sample_at_centres(mud, wl);
  if (name == "rock") return spectral::sample_at_centres(rock, wl);
  throw std::invalid_argument("unknown seabed material " + name);
}

SceneDesc load_scene_string(const std::string& yaml, const std::string& source) {
  return load_scene(parse_yaml(yaml, source), source);
}

SceneDesc load_scene(Node root, const std::string& source, const Node& solver_overrides) {
  if (root.is_map() && solver_overrides.is_map() && solver_overrides.size() > 0) {
    Node* solver = root.find("solver");
    if (!solver || !solver->is_map()) solver = &root.set("solver", Node::map());
    for (const auto& e : solver_overrides.entries()) solver->set(e.key, e.value);
  }
  return load_scene(root, source);
}

SceneDesc load_scene_string(const std::string& yaml, const std::string& source, const Node& solver_overrides) {
  return load_scene(parse_yaml(yaml, source), source, solver_overrides);
}

SceneDesc load_scene(const Node& root, const std::string& source) {
  Diagnostics d;
  detail::Loader loader(d);
  SceneDesc s = loader.load(root);
  if (!d.empty()) throw SceneError(source, d.items());
  if (s.name.empty()) s.name = source;
  return s;
}

SceneDesc load_scene_file(const std::string& path) {
  return load_scene_string(read_text_file(path, "scene file"), path);
}

}  // namespace murk::scene
