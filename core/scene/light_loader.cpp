// Reading the lights: lamps (point and spot), the sun and the sky, and their spectra.
#include "murk/core/scene/scene_loader_internal.h"

namespace murk::scene::detail {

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

}  // namespace murk::scene::detail
