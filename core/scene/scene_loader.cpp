#include "murk/core/scene/scene_loader.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "murk/core/optics/phase_function.h"
#include "murk/core/scene/cable_loader.h"
#include "murk/core/scene/cable_route.h"
#include "murk/core/scene/tables/seabed_tables.h"
#include "murk/core/scene/map_reader.h"

namespace murk::scene {

namespace {

using optics::PhaseDesc;
using optics::PhaseKind;
using optics::WaterDesc;
using optics::WaterKind;

constexpr double kPi = std::numbers::pi;

Vec3 to_vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

std::string fmt_vec(const Vec3& v) {
  return "[" + format_number(v.x()) + ", " + format_number(v.y()) + ", " + format_number(v.z()) +
         "]";
}

// Bounds on the physical magnitudes a scene may state (docs/scene-format.md,
// Bounds): far beyond any water, light or survey murk is for, and close
// enough that no accepted scene overflows a solve (a 1e308 m domain or a
// 1e308 W lamp passed before and solved to NaN).
constexpr Range kSize = Range::open_closed(0.0, 1e4);             // m: domain sides, radii, ripple wavelengths
constexpr Range kCoordinate = Range::closed(-1e6, 1e6);           // m: the domain's origin and corners
constexpr Range kCoefficient = Range::closed(0.0, 1e4);           // 1/m: absorption, scattering
constexpr Range kLampPower = Range::closed(0.0, 1e6);             // W, or W/sr
constexpr Range kSpectralIrradiance = Range::closed(0.0, 1e3);    // W m^-2 nm^-1 (the sun peaks near 2)
constexpr Range kSpectralRadiance = Range::closed(0.0, 1e3);      // W m^-2 sr^-1 nm^-1
constexpr Range kConcentration = Range::closed(0.0, 1e5);         // mg/m^3 chlorophyll, g/m^3 minerals
constexpr Range kCdomAbsorption = Range::closed(0.0, 1e3);        // 1/m at 440 nm
constexpr Range kUnit = Range::closed(0.0, 1.0);                  // albedos
constexpr std::size_t kMaxCables = 255;  // ground truth labels cables 1..255 in an 8-bit image

// Everything one load needs: the bands and the error list.
class Loader {
 public:
  explicit Loader(Diagnostics& d) : d_(d) {}

  SceneDesc load(const Node& root);

 private:
  void spectrum(MapReader& top, SceneDesc& s);
  void domain(MapReader& top, SceneDesc& s);
  std::optional<WaterDesc> water(const Node& n, const std::string& path);
  std::optional<PhaseDesc> phase(const Node& n, const std::string& path);
  void layers(MapReader& w, SceneDesc& s);
  void plume(MapReader& w, SceneDesc& s);
  void seabed(MapReader& top, SceneDesc& s);
  void objects(MapReader& top, SceneDesc& s);
  void lights(MapReader& top, SceneDesc& s);
  std::optional<LampDesc> lamp(MapReader& m, bool spot, const SceneDesc& s);
  bool lamp_cone(MapReader& m, LampDesc& lamp);
  bool lamp_power(MapReader& m, LampDesc& lamp, bool valid);
  std::optional<SunDesc> sun(MapReader& m);
  std::optional<SkyDesc> sky(MapReader& m);
  void vehicle(MapReader& top, SceneDesc& s);
  void solver(MapReader& top, SceneDesc& s);

  // A spectral value: number, per-band list, [[nm, value], ...] table, or (with
  // `named`) one of those names, which the caller resolves (nullopt, no error).
  std::optional<BandVector> band_values(const Node& n, const std::string& path,
                                        const Range& bounds,
                                        const std::vector<std::string>* named = nullptr);
  std::optional<spectral::SpectralTable> table(const Node& n, const std::string& path,
                                               bool must_cover_bands);
  std::optional<BandVector> albedo(MapReader& m, const std::string& key, bool required);
  std::optional<spectral::EmissionSpectrum> emission(const Node& n, const std::string& path);
  std::optional<Vec3> point(MapReader& m, const std::string& key, bool required);
  void inside_domain(const Vec3& p, const std::string& path, int line, const SceneDesc& s);

  Diagnostics& d_;
  Wavelengths wl_ = Wavelengths::default_bands();
  bool domain_ok_ = false;
};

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
        if (!check_positive((*v)[i], index_path(m.path("bands"), i), d_)) ok = false;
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
      if (ok) s.wavelengths = Wavelengths(*v);
    }
  } else if (has_range) {
    const auto start = m.number("start", true);
    const auto stop = m.number("stop", true);
    const auto step = m.number("step", true);
    if (start && stop && step) {
      bool ok = check_positive(*start, m.path("start"), d_) &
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
      if (ok) s.wavelengths = Wavelengths::range(*start, *stop, *step);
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

std::optional<PhaseDesc> Loader::phase(const Node& n, const std::string& path) {
  static const std::vector<std::string> kinds = {"isotropic", "henyey_greenstein", "two_term_hg",
                                                 "fournier_forand", "petzold", "pure_water",
                                                 "tabulated"};
  PhaseDesc p;
  std::string type;
  std::optional<MapReader> m;
  if (n.is_scalar()) {
    type = n.text();
    if (std::find(kinds.begin(), kinds.end(), type) == kinds.end()) {
      std::string list;
      for (const auto& c : kinds) list += (list.empty() ? "" : ", ") + c;
      std::string msg = "must be one of " + list + ", got \"" + type + "\"";
      const std::string near = closest_word(type, kinds);
      if (!near.empty()) msg += " (did you mean \"" + near + "\"?)";
      d_.error(path, msg, line_of(n));
      return std::nullopt;
    }
    if (type == "henyey_greenstein" || type == "two_term_hg" || type == "tabulated") {
      d_.error(path, type + " needs parameters: write it as a map with type: " + type,
               line_of(n));
      return std::nullopt;
    }
  } else {
    m.emplace(n, path, d_);
    if (!m->valid()) return std::nullopt;
    auto t = m->choice("type", kinds, true);
    if (!t) {
      m->finish();
      return std::nullopt;
    }
    type = *t;
  }
  bool ok = true;
  if (type == "isotropic") p.kind = PhaseKind::isotropic;
  if (type == "petzold") p.kind = PhaseKind::petzold;
  if (type == "pure_water") p.kind = PhaseKind::pure_water;
  if (type == "henyey_greenstein") {
    p.kind = PhaseKind::henyey_greenstein;
    if (auto g = m->number("g", true)) {
      if (check_range(*g, Range::open(-1.0, 1.0), m->path("g"), d_)) p.g = *g; else ok = false;
    } else {
      ok = false;
    }
  }
  if (type == "two_term_hg") {
    p.kind = PhaseKind::two_term_hg;
    auto g1 = m->number("g_forward", true);
    auto g2 = m->number("g_backward", true);
    auto w = m->number("weight_forward", true);
    if (g1 && check_range(*g1, Range::open(-1.0, 1.0), m->path("g_forward"), d_)) p.g = *g1;
    else ok = false;
    if (g2 && check_range(*g2, Range::open(-1.0, 1.0), m->path("g_backward"), d_))
      p.g_backward = *g2;
    else ok = false;
    if (w && check_range(*w, Range::closed(0.0, 1.0), m->path("weight_forward"), d_))
      p.weight_forward = *w;
    else ok = false;
  }
  if (type == "fournier_forand") {
    p.kind = PhaseKind::fournier_forand;
    if (m) {
      if (auto v = m->number("n")) {
        if (check_range(*v, Range::open(1.0, 1.5), m->path("n"), d_)) p.ff_n = *v; else ok = false;
      }
      const bool has_mu = m->has("junge_slope"), has_bb = m->has("backscatter_fraction");
      if (has_mu && has_bb) {
        d_.error(m->path("junge_slope"), "give junge_slope or backscatter_fraction, not both",
                 m->line());
        ok = false;
      }
      if (auto v = m->number("junge_slope")) {
        if (check_range(*v, Range::open(3.0, 5.0), m->path("junge_slope"), d_)) p.ff_mu = *v;
        else ok = false;
      }
      if (auto v = m->number("backscatter_fraction")) {
        const double lo = optics::fournier_forand_backscatter(p.ff_n, 3.0 + 1e-6);
        const double hi = optics::fournier_forand_backscatter(p.ff_n, 5.0 - 1e-6);
        if (check_range(*v, Range::closed(lo, hi), m->path("backscatter_fraction"), d_))
          p.backscatter_fraction = *v;
        else ok = false;
      }
    }
  }
  if (type == "tabulated") {
    p.kind = PhaseKind::tabulated;
    const Node t = m->get("table");
    if (!t.defined()) {
      m->missing("table");
      ok = false;
    } else if (!t.is_sequence() || t.size() < 2) {
      d_.error(m->path("table"), "must be a list of at least 2 [angle_deg, value] pairs",
               line_of(t));
      ok = false;
    } else if (auto tab = table(t, m->path("table"), false)) {
      if (tab->nm.front() < 0.0 || std::abs(tab->nm.back() - 180.0) > 1e-9) {
        d_.error(m->path("table"), "angles must run from >= 0 to 180 degrees, got " +
                                       format_number(tab->nm.front()) + " .. " +
                                       format_number(tab->nm.back()),
                 line_of(t));
        ok = false;
      }
      for (std::size_t i = 0; i < tab->value.size(); ++i)
        if (!(tab->value[i] > 0.0)) {
          d_.error(index_path(index_path(m->path("table"), i), 1),
                   "must be > 0, got " + format_number(tab->value[i]), line_of(t[i]));
          ok = false;
        }
      p.table_angle_deg = tab->nm;
      p.table_value = tab->value;
    } else {
      ok = false;
    }
  }
  if (m) m->finish();
  if (!ok) return std::nullopt;
  return p;
}

std::optional<WaterDesc> Loader::water(const Node& n, const std::string& path) {
  MapReader m(n, path, d_);
  if (!m.valid()) return std::nullopt;
  m.allow("layers");
  m.allow("plume");
  WaterDesc w;
  const bool has_preset = m.has("preset");
  const bool has_iop = m.has("absorption") || m.has("scattering");
  const bool has_bio = m.has("bio_optical");
  const int count = int(has_preset) + int(has_iop) + int(has_bio);
  bool ok = true;
  if (count != 1) {
    d_.error(path,
             count == 0 ? "give one of preset, absorption + scattering, or bio_optical"
                        : "give only one of preset, absorption + scattering, or bio_optical",
             m.line());
    ok = false;
  }
  if (auto p = m.string("preset")) {
    w.kind = WaterKind::preset;
    w.preset = *p;
    if (!optics::is_water_preset(*p)) {
      std::string list;
      for (const auto& c : optics::water_preset_names()) list += (list.empty() ? "" : ", ") + c;
      std::string msg = "unknown water preset \"" + *p + "\"; presets: " + list;
      const std::string near = closest_word(*p, optics::water_preset_names());
      if (!near.empty()) msg = "unknown water preset \"" + *p + "\" (did you mean \"" + near +
                               "\"?)";
      d_.error(m.path("preset"), msg, line_of(m.get("preset")));
      ok = false;
    }
  }
  if (has_iop) {
    w.kind = WaterKind::explicit_iop;
    auto a = m.has("absorption")
                 ? band_values(m.get("absorption"), m.path("absorption"), kCoefficient)
                 : std::nullopt;
    auto b = m.has("scattering")
                 ? band_values(m.get("scattering"), m.path("scattering"), kCoefficient)
                 : std::nullopt;
    if (!m.has("absorption")) m.missing("absorption");
    if (!m.has("scattering")) m.missing("scattering");
    if (a && b) {
      w.absorption = *a;
      w.scattering = *b;
    } else {
      ok = false;
    }
  } else {
    m.allow("absorption");
    m.allow("scattering");
  }
  if (m.has("phase")) {
    if (!has_iop) {
      d_.error(m.path("phase"),
               "only explicit absorption + scattering take a phase (a bio_optical mix sets "
               "particle_phase)",
               line_of(m.get("phase")));
      ok = false;
    } else if (auto p = phase(m.get("phase"), m.path("phase"))) {
      w.phase = *p;
    } else {
      ok = false;
    }
  } else {
    m.allow("phase");
  }
  if (has_bio) {
    w.kind = WaterKind::bio_optical;
    MapReader b(m.get("bio_optical"), m.path("bio_optical"), d_);
    if (b.valid()) {
      auto& bio = w.bio;
      if (auto v = b.number("chlorophyll")) {
        if (check_range(*v, kConcentration, b.path("chlorophyll"), d_)) bio.chlorophyll_mg_m3 = *v;
        else ok = false;
      }
      if (auto v = b.number("cdom_a440")) {
        if (check_range(*v, kCdomAbsorption, b.path("cdom_a440"), d_)) bio.cdom_a440 = *v; else ok = false;
      }
      if (auto v = b.number("cdom_slope")) {
        if (check_range(*v, Range::closed(0.0, 0.05), b.path("cdom_slope"), d_))
          bio.cdom_slope = *v;
        else ok = false;
      }
      if (auto v = b.number("minerals")) {
        if (check_range(*v, kConcentration, b.path("minerals"), d_)) bio.minerals_g_m3 = *v;
        else ok = false;
      }
      if (b.has("particle_phase")) {
        if (auto p = phase(b.get("particle_phase"), b.path("particle_phase")))
          bio.particle_phase = *p;
        else ok = false;
      }
      b.finish();
    } else {
      ok = false;
    }
  } else {
    m.allow("bio_optical");
  }
  m.finish();
  if (!ok) return std::nullopt;
  return w;
}

void Loader::layers(MapReader& wm, SceneDesc& s) {
  const Node n = wm.get("layers");
  if (!n.defined()) return;
  const std::string path = wm.path("layers");
  if (!n.is_sequence()) {
    d_.error(path, "must be a list of layers", line_of(n));
    return;
  }
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string p = index_path(path, i);
    MapReader m(n[i], p, d_);
    if (!m.valid()) continue;
    LayerDesc layer;
    auto lo = m.number("z_min", true);
    auto hi = m.number("z_max", true);
    bool ok = lo && hi;
    if (ok && !(*hi > *lo)) {
      d_.error(m.path("z_max"), "must be > z_min (" + format_number(*lo) + "), got " +
                                    format_number(*hi));
      ok = false;
    }
    if (ok && domain_ok_ && (*lo < s.domain.min.z() - 1e-9 || *hi > s.domain.max.z() + 1e-9)) {
      d_.error(p, "layer [" + format_number(*lo) + ", " + format_number(*hi) +
                      "] reaches outside the domain's z range [" +
                      format_number(s.domain.min.z()) + ", " + format_number(s.domain.max.z()) +
                      "]",
               m.line());
      ok = false;
    }
    if (m.has("water")) {
      const Node lw = m.get("water");
      if (lw.is_map() && (lw["layers"].defined() || lw["plume"].defined())) {
        d_.error(m.path("water"), "a layer's water cannot have layers or a plume of its own",
                 line_of(lw));
        ok = false;
      } else if (auto w = water(lw, m.path("water"))) {
        layer.water = *w;
      } else {
        ok = false;
      }
    } else {
      m.missing("water");
      ok = false;
    }
    m.finish();
    if (ok) {
      layer.z_min = *lo;
      layer.z_max = *hi;
      s.layers.push_back(layer);
    }
  }
}

void Loader::plume(MapReader& wm, SceneDesc& s) {
  const Node n = wm.get("plume");
  if (!n.defined()) return;
  MapReader m(n, wm.path("plume"), d_);
  if (!m.valid()) return;
  PlumeDesc p;
  bool ok = true;
  if (auto v = m.choice("shape", {"ellipsoid", "box"}))
    p.shape = *v == "box" ? PlumeShape::box : PlumeShape::ellipsoid;
  if (auto v = m.choice("profile", {"gaussian", "uniform"}))
    p.profile = *v == "uniform" ? PlumeProfile::uniform : PlumeProfile::gaussian;
  if (auto c = point(m, "center", true)) {
    p.center = *c;
    inside_domain(p.center, m.path("center"), line_of(m.get("center")), s);
  } else {
    ok = false;
  }
  if (m.has("radii")) {
    if (auto r = read_vec3(m.get("radii"), m.path("radii"), d_)) {
      for (int i = 0; i < 3; ++i)
        if (!check_range((*r)[i], kSize, index_path(m.path("radii"), i), d_)) ok = false;
      p.radii = to_vec(*r);
    } else {
      ok = false;
    }
  } else {
    m.missing("radii");
    ok = false;
  }
  if (auto v = m.number("concentration", true)) {
    if (check_range(*v, kConcentration, m.path("concentration"), d_)) p.concentration_g_m3 = *v;
    else ok = false;
  } else {
    ok = false;
  }
  m.finish();
  if (ok) s.plume = p;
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

void Loader::seabed(MapReader& top, SceneDesc& s) {
  const Node n = top.get("seabed");
  if (!n.defined()) {
    if (s.domain.bottom == BottomBoundary::seabed) {
      SeabedDesc sb;
      sb.material = "sand";
      sb.albedo = seabed_material_albedo("sand", wl_);
      s.seabed = sb;
    }
    return;
  }
  MapReader m(n, "seabed", d_);
  if (!m.valid()) return;
  if (s.domain.bottom == BottomBoundary::open) {
    d_.error("seabed", "the domain's bottom is open, so there is no seabed (set domain.bottom: "
                       "seabed)",
             m.line());
  }
  SeabedDesc sb;
  const Node a = m.get("albedo");
  if (a.is_scalar() && std::find(seabed_material_names().begin(), seabed_material_names().end(),
                                a.text()) != seabed_material_names().end())
    sb.material = a.text();
  if (auto v = albedo(m, "albedo", false)) sb.albedo = *v;
  else if (!a.defined()) {
    sb.material = "sand";
    sb.albedo = seabed_material_albedo("sand", wl_);
  }
  if (m.has("heightfield")) {
    MapReader h(m.get("heightfield"), m.path("heightfield"), d_);
    if (h.valid()) {
      HeightfieldDesc hf;
      h.choice("type", {"ripples"}, true);
      if (auto v = h.number("amplitude", true)) {
        if (check_non_negative(*v, h.path("amplitude"), d_)) hf.amplitude_m = *v;
      }
      if (auto v = h.number("wavelength", true)) {
        if (check_range(*v, kSize, h.path("wavelength"), d_)) hf.wavelength_m = *v;
      }
      if (auto v = h.number("direction_deg")) hf.direction_deg = *v;
      if (auto v = h.integer("octaves")) {
        if (check_range(*v, Range::closed(1, 8), h.path("octaves"), d_)) hf.octaves = *v;
      }
      if (auto v = h.integer("seed")) {
        if (check_non_negative(*v, h.path("seed"), d_)) hf.seed = static_cast<unsigned>(*v);
      }
      if (domain_ok_ && hf.amplitude_m > 0.5 * s.domain.size().z())
        d_.error(h.path("amplitude"), "must be below half the domain height (" +
                                          format_number(0.5 * s.domain.size().z()) + "), got " +
                                          format_number(hf.amplitude_m));
      h.finish();
      sb.heightfield = hf;
    }
  } else {
    m.allow("heightfield");
  }
  m.finish();
  if (sb.albedo.size() == wl_.size()) s.seabed = sb;
}

void Loader::objects(MapReader& top, SceneDesc& s) {
  const Node n = top.get("objects");
  if (!n.defined()) return;
  if (!n.is_sequence()) {
    d_.error("objects", "must be a list of objects", line_of(n));
    return;
  }
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string p = index_path("objects", i);
    MapReader m(n[i], p, d_);
    if (!m.valid()) continue;
    ObjectDesc obj;
    obj.name = m.string("name").value_or("");
    auto type = m.choice("type", {"cable", "box", "rock"}, true);
    bool ok = type.has_value();
    if (type == "cable") {
      CableDesc c;
      if (auto v = m.string("id")) {
        const bool taken = std::any_of(s.objects.begin(), s.objects.end(), [&](const ObjectDesc& o) {
          const auto* other = std::get_if<CableDesc>(&o.shape);
          return other && other->id == *v;
        });
        if (v->empty()) d_.error(m.path("id"), "must not be empty", line_of(m.get("id")));
        else if (taken) d_.error(m.path("id"), "repeats \"" + *v + "\" (cable ids must differ)", line_of(m.get("id")));
        else c.id = *v;
      }
      if (auto v = m.choice("curve", {"polyline", "catmull_rom"}))
        c.curve = *v == "polyline" ? CurveKind::polyline : CurveKind::catmull_rom;
      if (auto v = m.number("radius", true)) {
        if (check_range(*v, kSize, m.path("radius"), d_)) c.radius_m = *v; else ok = false;
      } else {
        ok = false;
      }
      if (auto v = albedo(m, "albedo", true)) c.albedo = *v; else ok = false;
      // The line (points or sections) and its burial; sections need the
      // curve and the radius read first.
      if (!read_cable_line(m, c, [&](const Vec3& q, const std::string& path, int line) {
            inside_domain(q, path, line, s);
          }))
        ok = false;
      if (cable_objects(s).size() >= kMaxCables) {
        d_.error(p, "is one cable too many: a scene holds at most " + std::to_string(kMaxCables) +
                        " (ground truth labels them in 8 bits)", m.line());
        ok = false;
      }
      obj.shape = c;
    } else if (type == "box") {
      BoxDesc b;
      auto lo = point(m, "min", true);
      auto hi = point(m, "max", true);
      if (lo && hi) {
        b.min = *lo;
        b.max = *hi;
        for (int k = 0; k < 3; ++k)
          if (!(b.max[k] > b.min[k])) {
            d_.error(index_path(m.path("max"), k), "must be > min (" + format_number(b.min[k]) +
                                                       "), got " + format_number(b.max[k]));
            ok = false;
          }
        inside_domain(b.min, m.path("min"), line_of(m.get("min")), s);
        inside_domain(b.max, m.path("max"), line_of(m.get("max")), s);
      } else {
        ok = false;
      }
      if (auto v = albedo(m, "albedo", true)) b.albedo = *v; else ok = false;
      obj.shape = b;
    } else if (type == "rock") {
      RockDesc r;
      if (auto c = point(m, "center", true)) {
        r.center = *c;
        inside_domain(r.center, m.path("center"), line_of(m.get("center")), s);
      } else {
        ok = false;
      }
      if (auto v = m.number("radius", true)) {
        if (check_range(*v, kSize, m.path("radius"), d_)) r.radius_m = *v; else ok = false;
      } else {
        ok = false;
      }
      if (auto v = albedo(m, "albedo", false)) r.albedo = *v;
      else r.albedo = seabed_material_albedo("rock", wl_);
      obj.shape = r;
    } else {
      for (const char* k : {"points", "sections", "curve", "radius", "albedo", "burial", "min", "max", "center"})
        m.allow(k);
    }
    m.finish();
    if (ok) s.objects.push_back(obj);
  }
}

std::optional<spectral::EmissionSpectrum> Loader::emission(const Node& n,
                                                           const std::string& path) {
  using spectral::EmissionSpectrum;
  static const std::vector<std::string> names = {"incandescent", "white_led"};
  if (n.is_scalar()) {
    if (n.text() == "incandescent") return EmissionSpectrum::incandescent();
    if (n.text() == "white_led") return EmissionSpectrum::white_led();
    std::string msg = "must be incandescent, white_led, {blackbody: kelvin} or a [nm, value] "
                      "table, got \"" + n.text() + "\"";
    const std::string near = closest_word(n.text(), names);
    if (!near.empty()) msg += " (did you mean \"" + near + "\"?)";
    d_.error(path, msg, line_of(n));
    return std::nullopt;
  }
  if (n.is_map()) {
    MapReader m(n, path, d_);
    auto t = m.number("blackbody", true);
    m.finish();
    if (!t) return std::nullopt;
    if (!check_range(*t, Range::closed(500.0, 20000.0), m.path("blackbody"), d_))
      return std::nullopt;
    return EmissionSpectrum::blackbody(*t);
  }
  if (n.is_sequence() && n.size() >= 2) {
    auto t = table(n, path, true);
    if (!t) return std::nullopt;
    bool ok = true;
    for (std::size_t i = 0; i < t->value.size(); ++i)
      if (!check_non_negative(t->value[i], index_path(index_path(path, i), 1), d_)) ok = false;
    if (!ok) return std::nullopt;
    return EmissionSpectrum::table(*t);
  }
  d_.error(path, "must be incandescent, white_led, {blackbody: kelvin} or a [nm, value] table",
           line_of(n));
  return std::nullopt;
}

void Loader::lights(MapReader& top, SceneDesc& s) {
  const Node n = top.get("lights");
  if (!n.defined()) return;
  if (!n.is_sequence()) {
    d_.error("lights", "must be a list of lights", line_of(n));
    return;
  }
  int suns = 0, skies = 0;
  for (std::size_t i = 0; i < n.size(); ++i) {
    MapReader m(n[i], index_path("lights", i), d_);
    if (!m.valid()) continue;
    LightDesc light;
    light.name = m.string("name").value_or("");
    const auto type = m.choice("type", {"point", "spot", "sun", "sky"}, true);
    bool ok = false;
    if (type == "point" || type == "spot") {
      const auto lamp_desc = lamp(m, *type == "spot", s);
      if ((ok = lamp_desc.has_value())) light.light = *lamp_desc;
    } else if (type == "sun") {
      ++suns;
      const auto sun_desc = sun(m);
      if ((ok = sun_desc.has_value())) light.light = *sun_desc;
    } else if (type == "sky") {
      ++skies;
      const auto sky_desc = sky(m);
      if ((ok = sky_desc.has_value())) light.light = *sky_desc;
    } else {
      for (const char* k : {"mount", "position", "offset", "direction", "aim", "inner_deg",
                            "outer_deg", "power_w", "intensity_w_sr", "spectrum", "zenith_deg",
                            "azimuth_deg", "irradiance", "scale", "model", "radiance"})
        m.allow(k);
    }
    m.finish();
    if (ok) s.lights.push_back(light);
  }
  if (suns > 1) d_.error("lights", "at most one sun, got " + std::to_string(suns));
  if (skies > 1) d_.error("lights", "at most one sky, got " + std::to_string(skies));
}

std::optional<LampDesc> Loader::lamp(MapReader& m, bool spot, const SceneDesc& s) {
  LampDesc lamp;
  lamp.spot = spot;
  if (auto v = m.choice("mount", {"world", "vehicle"})) lamp.mount = *v == "vehicle" ? Mount::vehicle : Mount::world;
  bool ok = true;
  const std::string pos_key = lamp.mount == Mount::vehicle ? "offset" : "position";
  const std::string wrong_key = lamp.mount == Mount::vehicle ? "position" : "offset";
  if (m.has(wrong_key)) {
    d_.error(m.path(wrong_key),
             lamp.mount == Mount::vehicle ? "a vehicle light takes offset (in the vehicle frame), not position"
                                          : "a world light takes position, not offset (set mount: vehicle)",
             line_of(m.get(wrong_key)));
    ok = false;
  }
  if (auto v = point(m, pos_key, true)) {
    lamp.position = *v;
    inside_domain(world_position(lamp, s.vehicle), m.path(pos_key), line_of(m.get(pos_key)), s);
  } else {
    ok = false;
  }
  if (!lamp_cone(m, lamp)) ok = false;
  if (m.has("spectrum")) {
    if (auto e = emission(m.get("spectrum"), m.path("spectrum"))) lamp.spectrum = *e;
    else ok = false;
  }
  if (!lamp_power(m, lamp, ok)) ok = false;
  if (!ok) return std::nullopt;
  return lamp;
}

// A spot's aim and cone; a point light has neither.
bool Loader::lamp_cone(MapReader& m, LampDesc& lamp) {
  const std::string dir_key = lamp.mount == Mount::vehicle ? "aim" : "direction";
  m.allow(lamp.mount == Mount::vehicle ? "direction" : "aim");
  bool ok = true;
  if (!lamp.spot) {
    for (const char* k : {"direction", "aim", "inner_deg", "outer_deg"})
      if (m.has(k)) {
        d_.error(m.path(k), "a point light has no " + std::string(k) + " (use type: spot)", line_of(m.get(k)));
        ok = false;
      }
    return ok;
  }
  if (auto v = point(m, dir_key, true)) {
    if (v->norm() > 0.0) {
      lamp.direction = v->normalized();
    } else {
      d_.error(m.path(dir_key), "must not be the zero vector", line_of(m.get(dir_key)));
      ok = false;
    }
  } else {
    ok = false;
  }
  auto outer = m.number("outer_deg", true);
  auto inner = m.number("inner_deg");
  if (outer && check_range(*outer, Range::open_closed(0.0, 90.0), m.path("outer_deg"), d_)) {
    lamp.outer_deg = *outer;
    lamp.inner_deg = inner.value_or(*outer);
    if (inner && !check_range(*inner, Range::closed(0.0, *outer), m.path("inner_deg"), d_)) ok = false;
  } else {
    ok = false;
  }
  return ok;
}

// power_w or intensity_w_sr; the intensity per band follows when the rest of
// the lamp (`valid`: its spectrum and cone) read well.
bool Loader::lamp_power(MapReader& m, LampDesc& lamp, bool valid) {
  bool ok = true;
  const bool has_p = m.has("power_w"), has_i = m.has("intensity_w_sr");
  if (has_p == has_i) {
    d_.error(m.path(), has_p ? "give power_w or intensity_w_sr, not both" : "give the lamp's power_w or intensity_w_sr",
             m.line());
    ok = false;
  }
  const auto power = m.number("power_w");
  const auto intensity = m.number("intensity_w_sr");
  if (power && !check_range(*power, kLampPower, m.path("power_w"), d_)) ok = false;
  if (intensity && !check_range(*intensity, kLampPower, m.path("intensity_w_sr"), d_)) ok = false;
  if (!ok || !valid) return ok;
  // Watts in the visible, shared out over the bands by the spectrum, then
  // over the beam's effective solid angle.
  const BandVector fraction = lamp.spectrum.visible_fractions(wl_);
  if (power) {
    lamp.power_w = *power;
    lamp.intensity_w_sr = fraction * (*power / lamp_solid_angle(lamp));
  } else {
    lamp.intensity_w_sr = fraction * *intensity;
  }
  return true;
}

std::optional<SunDesc> Loader::sun(MapReader& m) {
  SunDesc sun;
  bool ok = true;
  if (auto v = m.number("zenith_deg", true)) {
    if (check_range(*v, Range::closed_open(0.0, 90.0), m.path("zenith_deg"), d_)) sun.zenith_deg = *v;
    else ok = false;
  } else {
    ok = false;
  }
  if (auto v = m.number("azimuth_deg")) sun.azimuth_deg = *v;
  double scale = 1.0;
  if (auto v = m.number("scale")) {
    if (check_range(*v, Range::closed(0.0, 1e3), m.path("scale"), d_)) scale = *v;
    else ok = false;
  }
  const Node& irr = m.get("irradiance");
  if (!irr.defined() || (irr.is_scalar() && irr.text() == "astm_g173")) {
    sun.irradiance_w_m2 = spectral::EmissionSpectrum::sun_surface().band_integrals(wl_);
  } else {
    const std::vector<std::string> names = {"astm_g173"};
    // Spectral irradiance W m^-2 nm^-1: times the band width.
    if (auto v = band_values(irr, m.path("irradiance"), kSpectralIrradiance, &names)) {
      for (int b = 0; b < wl_.size(); ++b) (*v)[b] *= wl_.width(b);
      sun.irradiance_w_m2 = *v;
    } else {
      ok = false;
    }
  }
  sun.irradiance_w_m2 *= scale;
  if (!ok) return std::nullopt;
  return sun;
}

std::optional<SkyDesc> Loader::sky(MapReader& m) {
  SkyDesc sky;
  if (auto v = m.choice("model", {"uniform", "cardioid"}))
    sky.model = *v == "cardioid" ? SkyModel::cardioid : SkyModel::uniform;
  if (!m.has("radiance")) {
    m.missing("radiance");
    return std::nullopt;
  }
  // Spectral radiance W m^-2 sr^-1 nm^-1 at the zenith.
  auto v = band_values(m.get("radiance"), m.path("radiance"), kSpectralRadiance);
  if (!v) return std::nullopt;
  for (int b = 0; b < wl_.size(); ++b) (*v)[b] *= wl_.width(b);
  sky.zenith_radiance_w_m2_sr = *v;
  return sky;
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

void Loader::solver(MapReader& top, SceneDesc& s) {
  const Node n = top.get("solver");
  if (!n.defined()) return;
  MapReader m(n, "solver", d_);
  if (!m.valid()) return;
  SolverDesc& sv = s.solver;
  if (auto q = m.choice("quality", {"fast", "default", "high"}))
    sv.quality = *q == "fast" ? Quality::fast : *q == "high" ? Quality::high : Quality::standard;
  const Node g = m.get("grid");
  if (g.defined()) {
    std::array<int, 3> grid{};
    bool ok = true;
    if (g.is_scalar()) {
      if (auto v = read_integer(g, m.path("grid"), d_)) grid = {*v, *v, *v}; else ok = false;
    } else if (g.is_sequence() && g.size() == 3) {
      for (std::size_t i = 0; i < 3; ++i) {
        if (auto v = read_integer(g[i], index_path(m.path("grid"), i), d_))
          grid[i] = *v;
        else ok = false;
      }
    } else {
      d_.error(m.path("grid"), "must be a voxel count or [nx, ny, nz]", line_of(g));
      ok = false;
    }
    for (int i = 0; ok && i < 3; ++i)
      if (!check_range(grid[i], Range::closed(1, 1024), g.is_scalar() ? m.path("grid") : index_path(m.path("grid"), i), d_))
        ok = false;
    if (ok) sv.grid = grid;
  }
  const Node dirs = m.get("directions");
  if (dirs.defined()) {
    if (dirs.is_scalar()) {
      const std::string v = dirs.text();
      int order = 0;
      bool ok = v.size() >= 2 && (v[0] == 'S' || v[0] == 's');
      if (ok) {
        try {
          std::size_t used = 0;
          order = std::stoi(v.substr(1), &used);
          ok = used == v.size() - 1;
        } catch (const std::exception&) {
          ok = false;
        }
      }
      if (!ok || order < 2 || order > 16 || order % 2) {
        d_.error(m.path("directions"),
                 "must be a level-symmetric set S2, S4, ..., S16 or {polar: N, azimuthal: M}, "
                 "got \"" + v + "\"",
                 line_of(dirs));
      } else {
        sv.quadrature = QuadratureKind::level_symmetric;
        sv.sn_order = order;
      }
    } else {
      MapReader d(dirs, m.path("directions"), d_);
      if (d.valid()) {
        auto polar = d.integer("polar", true);
        auto az = d.integer("azimuthal", true);
        bool ok = polar && az;
        if (polar && !check_range(*polar, Range::closed(2, 64), d.path("polar"), d_)) ok = false;
        if (az && !check_range(*az, Range::closed(4, 128), d.path("azimuthal"), d_)) ok = false;
        if (polar && *polar % 2) {
          d_.error(d.path("polar"), "must be even (the set is symmetric about the horizon), got " +
                                        std::to_string(*polar));
          ok = false;
        }
        if (az && *az % 4) {
          d_.error(d.path("azimuthal"), "must be a multiple of 4 (the set is symmetric in each quadrant), got " +
                                            std::to_string(*az));
          ok = false;
        }
        if (ok) {
          sv.quadrature = QuadratureKind::product;
          sv.polar = polar;
          sv.azimuthal = az;
        }
        d.finish();
      }
    }
  }
  if (auto v = m.integer("sh_order")) {
    if (check_range(*v, Range::closed(0, 32), m.path("sh_order"), d_)) sv.sh_order = *v;
  }
  if (auto v = m.number("tolerance")) {
    if (check_range(*v, Range::open(0.0, 1.0), m.path("tolerance"), d_)) sv.tolerance = *v;
  }
  if (auto v = m.integer("max_orders")) {
    if (check_range(*v, Range::closed(1, 100000), m.path("max_orders"), d_)) sv.max_orders = *v;
  }
  if (auto v = m.boolean("delta_m")) sv.delta_m = *v;
  if (auto v = m.number("voxel_optical_depth")) {
    if (check_range(*v, Range::open_closed(0.0, 10.0), m.path("voxel_optical_depth"), d_)) sv.voxel_optical_depth = *v;
  }
  if (auto v = m.integer("veil_cells")) {
    if (check_range(*v, Range::closed(0, 8), m.path("veil_cells"), d_)) sv.veil_cells = *v;
  }
  m.finish();
}

}  // namespace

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
  Loader loader(d);
  SceneDesc s = loader.load(root);
  if (!d.empty()) throw SceneError(source, d.items());
  if (s.name.empty()) s.name = source;
  return s;
}

SceneDesc load_scene_file(const std::string& path) {
  return load_scene_string(read_text_file(path, "scene file"), path);
}

}  // namespace murk::scene
