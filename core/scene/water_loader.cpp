// Reading the water: its IOPs or preset, phase function, depth layers and plume.
#include "murk/core/scene/scene_loader_internal.h"

#include "murk/core/optics/phase_function.h"

namespace murk::scene::detail {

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

}  // namespace murk::scene::detail
