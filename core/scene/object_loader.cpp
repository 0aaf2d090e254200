// Reading the seabed and the objects on it (cables, boxes, rocks).
#include "murk/core/scene/scene_loader_internal.h"

#include "murk/core/scene/cable_loader.h"
#include "murk/core/scene/cable_route.h"

namespace murk::scene::detail {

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

}  // namespace murk::scene::detail
