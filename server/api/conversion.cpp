#include "murk/server/api/conversion.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "murk/core/image/image_io.h"
#include "murk/core/render/renderer.h"
#include "murk/core/scene/scene_loader.h"
#include "murk/core/scene/yaml_reader.h"
#include "murk/core/solver/volume_file.h"

namespace murk::server {

namespace {

using Kind = RequestError::Kind;

[[noreturn]] void invalid(const std::string& field, const std::string& message) {
  throw RequestError(Kind::invalid_argument, field + ": " + message);
}

std::string idx(const std::string& path, int i) { return path + "[" + std::to_string(i) + "]"; }

YAML::Node vec3(const v1::Vec3& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  n.push_back(v.x());
  n.push_back(v.y());
  n.push_back(v.z());
  return n;
}

YAML::Node table(const v1::SpectralTable& t, const std::string& path) {
  if (t.nm_size() != t.values_size())
    invalid(path, "nm and values must have the same length, got " + std::to_string(t.nm_size()) + " and " +
                      std::to_string(t.values_size()));
  YAML::Node n(YAML::NodeType::Sequence);
  for (int i = 0; i < t.nm_size(); ++i) {
    YAML::Node row(YAML::NodeType::Sequence);
    row.push_back(t.nm(i));
    row.push_back(t.values(i));
    n.push_back(row);
  }
  return n;
}

// Sets key to the spectral value, when one is given.
void spectral(YAML::Node& parent, const char* key, const v1::SpectralValue& v, const std::string& path) {
  switch (v.value_case()) {
    case v1::SpectralValue::kConstant: parent[key] = v.constant(); break;
    case v1::SpectralValue::kPerBand: {
      YAML::Node n(YAML::NodeType::Sequence);
      for (double x : v.per_band().values()) n.push_back(x);
      parent[key] = n;
      break;
    }
    case v1::SpectralValue::kTable: parent[key] = table(v.table(), path + ".table"); break;
    case v1::SpectralValue::kName: parent[key] = v.name(); break;
    case v1::SpectralValue::VALUE_NOT_SET: break;
  }
}

// The YAML word for an enum value: the lower-case name after its prefix
// (LATERAL_BOUNDARY_PERIODIC -> periodic), nothing for UNSPECIFIED.
template <class Enum>
void word(YAML::Node& parent, const char* key, Enum value, const std::string& (*name)(Enum), const char* prefix,
          const std::string& path) {
  const std::string& full = name(value);
  if (full.empty()) invalid(path, "unknown enum value " + std::to_string(static_cast<int>(value)));
  std::string w = full.substr(std::strlen(prefix));
  if (w == "UNSPECIFIED") return;
  std::transform(w.begin(), w.end(), w.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  parent[key] = w;
}

#define MURK_OPT(node, msg, field) \
  if ((msg).has_##field()) (node)[#field] = (msg).field()
#define MURK_VEC(node, msg, field) \
  if ((msg).has_##field()) (node)[#field] = vec3((msg).field())

YAML::Node phase(const v1::Phase& p, const std::string& path) {
  YAML::Node n(YAML::NodeType::Map);
  word(n, "type", p.type(), &v1::PhaseType_Name<v1::PhaseType>, "PHASE_TYPE_", path + ".type");
  MURK_OPT(n, p, g);
  MURK_OPT(n, p, g_forward);
  MURK_OPT(n, p, g_backward);
  MURK_OPT(n, p, weight_forward);
  MURK_OPT(n, p, n);
  MURK_OPT(n, p, junge_slope);
  MURK_OPT(n, p, backscatter_fraction);
  if (p.has_table()) n["table"] = table(p.table(), path + ".table");
  return n;
}

YAML::Node water(const v1::Water& w, const std::string& path) {
  YAML::Node n(YAML::NodeType::Map);
  MURK_OPT(n, w, preset);
  if (w.has_absorption()) spectral(n, "absorption", w.absorption(), path + ".absorption");
  if (w.has_scattering()) spectral(n, "scattering", w.scattering(), path + ".scattering");
  if (w.has_phase()) n["phase"] = phase(w.phase(), path + ".phase");
  if (w.has_bio_optical()) {
    const auto& b = w.bio_optical();
    YAML::Node m(YAML::NodeType::Map);
    MURK_OPT(m, b, chlorophyll);
    MURK_OPT(m, b, cdom_a440);
    MURK_OPT(m, b, cdom_slope);
    MURK_OPT(m, b, minerals);
    if (b.has_particle_phase()) m["particle_phase"] = phase(b.particle_phase(), path + ".bio_optical.particle_phase");
    n["bio_optical"] = m;
  }
  for (int i = 0; i < w.layers_size(); ++i) {
    const auto& l = w.layers(i);
    const std::string lp = idx(path + ".layers", i);
    YAML::Node m(YAML::NodeType::Map);
    m["z_min"] = l.z_min();
    m["z_max"] = l.z_max();
    if (!l.has_water()) invalid(lp + ".water", "is required");
    m["water"] = water(l.water(), lp + ".water");
    n["layers"].push_back(m);
  }
  if (w.has_plume()) {
    const auto& p = w.plume();
    YAML::Node m(YAML::NodeType::Map);
    word(m, "shape", p.shape(), &v1::PlumeShape_Name<v1::PlumeShape>, "PLUME_SHAPE_", path + ".plume.shape");
    word(m, "profile", p.profile(), &v1::PlumeProfile_Name<v1::PlumeProfile>, "PLUME_PROFILE_",
         path + ".plume.profile");
    MURK_VEC(m, p, center);
    MURK_VEC(m, p, radii);
    m["concentration"] = p.concentration();
    n["plume"] = m;
  }
  return n;
}

YAML::Node scene_object(const v1::SceneObject& o, const std::string& path) {
  YAML::Node n(YAML::NodeType::Map);
  word(n, "type", o.type(), &v1::ObjectType_Name<v1::ObjectType>, "OBJECT_TYPE_", path + ".type");
  if (!n["type"]) invalid(path + ".type", "is required (cable, box or rock)");
  if (!o.name().empty()) n["name"] = o.name();
  for (const auto& p : o.points()) n["points"].push_back(vec3(p));
  word(n, "curve", o.curve(), &v1::CurveKind_Name<v1::CurveKind>, "CURVE_KIND_", path + ".curve");
  MURK_OPT(n, o, radius);
  if (o.has_albedo()) spectral(n, "albedo", o.albedo(), path + ".albedo");
  MURK_OPT(n, o, burial);
  MURK_VEC(n, o, min);
  MURK_VEC(n, o, max);
  MURK_VEC(n, o, center);
  return n;
}

YAML::Node light(const v1::Light& l, const std::string& path) {
  YAML::Node n(YAML::NodeType::Map);
  word(n, "type", l.type(), &v1::LightType_Name<v1::LightType>, "LIGHT_TYPE_", path + ".type");
  if (!n["type"]) invalid(path + ".type", "is required (point, spot, sun or sky)");
  if (!l.name().empty()) n["name"] = l.name();
  word(n, "mount", l.mount(), &v1::LightMount_Name<v1::LightMount>, "LIGHT_MOUNT_", path + ".mount");
  MURK_VEC(n, l, position);
  MURK_VEC(n, l, offset);
  MURK_VEC(n, l, direction);
  MURK_VEC(n, l, aim);
  MURK_OPT(n, l, inner_deg);
  MURK_OPT(n, l, outer_deg);
  MURK_OPT(n, l, power_w);
  MURK_OPT(n, l, intensity_w_sr);
  if (l.has_spectrum()) {
    const auto& s = l.spectrum();
    switch (s.spectrum_case()) {
      case v1::LampSpectrum::kName: n["spectrum"] = s.name(); break;
      case v1::LampSpectrum::kBlackbodyKelvin: n["spectrum"]["blackbody"] = s.blackbody_kelvin(); break;
      case v1::LampSpectrum::kTable: n["spectrum"] = table(s.table(), path + ".spectrum.table"); break;
      case v1::LampSpectrum::SPECTRUM_NOT_SET: invalid(path + ".spectrum", "one of name, blackbody_kelvin, table is required");
    }
  }
  MURK_OPT(n, l, zenith_deg);
  MURK_OPT(n, l, azimuth_deg);
  if (l.has_irradiance()) spectral(n, "irradiance", l.irradiance(), path + ".irradiance");
  MURK_OPT(n, l, scale);
  word(n, "model", l.model(), &v1::SkyModel_Name<v1::SkyModel>, "SKY_MODEL_", path + ".model");
  if (l.has_radiance()) spectral(n, "radiance", l.radiance(), path + ".radiance");
  return n;
}

// Reads YAML text through a loader, turning its errors into one
// INVALID_ARGUMENT that lists them all with their key paths (and lines, when
// the text is the caller's own).
template <class Load>
auto load(Load&& load_fn, const std::string& text, const std::string& source, bool with_lines) {
  try {
    return load_fn(text, source);
  } catch (const scene::SceneError& e) {
    std::string msg;
    for (const auto& d : e.errors()) {
      if (!msg.empty()) msg += "; ";
      msg += (with_lines && d.line > 0 ? source + ":" + std::to_string(d.line) + ": " : std::string()) + d.str();
    }
    throw RequestError(Kind::invalid_argument, msg.empty() ? std::string(e.what()) : msg);
  }
}

scene::SceneDesc load_scene(const std::string& text, const std::string& source, bool with_lines) {
  return load([](const std::string& t, const std::string& s) { return scene::load_scene_string(t, s); }, text,
              source, with_lines);
}

scene::RenderDesc load_render(const std::string& text, const std::string& source, bool with_lines) {
  return load([](const std::string& t, const std::string& s) { return scene::load_render_string(t, s); }, text,
              source, with_lines);
}

YAML::Node parse(const std::string& text, const std::string& source) {
  try {
    return scene::parse_yaml(text, source);
  } catch (const scene::SceneError& e) {
    throw RequestError(Kind::invalid_argument, e.report());
  }
}

// Writes a node with every map's keys sorted (yaml-cpp keeps insertion order).
void emit_sorted(YAML::Emitter& out, const YAML::Node& node) {
  if (node.IsMap()) {
    // Keys only: yaml-cpp's iterators hand out one node object that later
    // steps overwrite, so values are looked up again by key.
    std::vector<std::string> keys;
    for (const auto& kv : node) keys.push_back(kv.first.as<std::string>());
    std::sort(keys.begin(), keys.end());
    out << YAML::BeginMap;
    for (const auto& k : keys) {
      out << YAML::Key << k << YAML::Value;
      emit_sorted(out, node[k]);
    }
    out << YAML::EndMap;
  } else if (node.IsSequence()) {
    out << YAML::BeginSeq;
    for (const auto& v : node) emit_sorted(out, v);
    out << YAML::EndSeq;
  } else if (node.IsScalar()) {
    // Numbers in their shortest exact form: 0.05, 5e-2 and 0.050000000000000003 alike.
    const std::string& v = node.Scalar();
    double x = 0.0;
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
    char buf[32];
    if (!v.empty() && ec == std::errc() && end == v.data() + v.size() && std::isfinite(x)) {
      const auto r = std::to_chars(buf, buf + sizeof buf, x);
      out << std::string(buf, r.ptr);
    } else {
      out << v;
    }
  } else {
    out << YAML::Null;
  }
}

void check_image(const scene::RenderDesc& desc, const Limits& limits) {
  const std::int64_t pixels = std::int64_t(desc.camera.width) * desc.camera.height;
  if (pixels > limits.max_image_pixels)
    throw RequestError(Kind::resource_exhausted, "render.camera: " + std::to_string(desc.camera.width) + "x" +
                                                     std::to_string(desc.camera.height) + " is more than the " +
                                                     std::to_string(limits.max_image_pixels) +
                                                     " pixels this server renders");
}

template <class Request>
scene::RenderDesc render_of(const Request& r, const Limits& limits) {
  scene::RenderDesc desc;
  switch (r.render_source_case()) {
    case Request::kRender: desc = load_render(canonical_yaml(to_yaml(r.render())), "render", false); break;
    case Request::kRenderYaml: desc = load_render(r.render_yaml(), "render_yaml", true); break;
    default: invalid("render", "one of render or render_yaml is required");
  }
  check_image(desc, limits);
  return desc;
}

void put(v1::Position* p, const Eigen::Vector3d& v) {
  p->set_x(v.x());
  p->set_y(v.y());
  p->set_z(v.z());
}

void put(v1::Quaternion* p, const Eigen::Quaterniond& q) {
  p->set_w(q.w());
  p->set_x(q.x());
  p->set_y(q.y());
  p->set_z(q.z());
}

std::string bytes_of(const image::Bytes& b) { return std::string(b.begin(), b.end()); }

}  // namespace

YAML::Node to_yaml(const v1::SolverOptions& s, const std::string& path) {
  YAML::Node n(YAML::NodeType::Map);
  word(n, "quality", s.quality(), &v1::Quality_Name<v1::Quality>, "QUALITY_", path + ".quality");
  if (s.grid_size() == 1) n["grid"] = s.grid(0);
  else if (s.grid_size() == 3)
    for (int g : s.grid()) n["grid"].push_back(g);
  else if (s.grid_size() != 0)
    invalid(path + ".grid", "must hold one count or three, got " + std::to_string(s.grid_size()));
  switch (s.directions_case()) {
    case v1::SolverOptions::kLevelSymmetric: n["directions"] = "S" + std::to_string(s.level_symmetric()); break;
    case v1::SolverOptions::kProduct:
      n["directions"]["polar"] = s.product().polar();
      n["directions"]["azimuthal"] = s.product().azimuthal();
      break;
    case v1::SolverOptions::DIRECTIONS_NOT_SET: break;
  }
  MURK_OPT(n, s, sh_order);
  MURK_OPT(n, s, tolerance);
  MURK_OPT(n, s, max_orders);
  MURK_OPT(n, s, delta_m);
  return n;
}

YAML::Node to_yaml(const v1::Scene& s, const std::string& path) {
  YAML::Node n(YAML::NodeType::Map);
  if (!s.name().empty()) n["name"] = s.name();
  if (!s.description().empty()) n["description"] = s.description();
  if (s.has_spectrum()) {
    const auto& sp = s.spectrum();
    YAML::Node m(YAML::NodeType::Map);
    for (double b : sp.bands()) m["bands"].push_back(b);
    MURK_OPT(m, sp, start);
    MURK_OPT(m, sp, stop);
    MURK_OPT(m, sp, step);
    n["spectrum"] = m;
  }
  if (s.has_domain()) {
    const auto& d = s.domain();
    YAML::Node m(YAML::NodeType::Map);
    MURK_VEC(m, d, size);
    MURK_VEC(m, d, origin);
    MURK_VEC(m, d, min);
    MURK_VEC(m, d, max);
    word(m, "lateral", d.lateral(), &v1::LateralBoundary_Name<v1::LateralBoundary>, "LATERAL_BOUNDARY_",
         path + ".domain.lateral");
    word(m, "top", d.top(), &v1::TopBoundary_Name<v1::TopBoundary>, "TOP_BOUNDARY_", path + ".domain.top");
    word(m, "bottom", d.bottom(), &v1::BottomBoundary_Name<v1::BottomBoundary>, "BOTTOM_BOUNDARY_",
         path + ".domain.bottom");
    MURK_OPT(m, d, water_index);
    n["domain"] = m;
  }
  if (s.has_water()) n["water"] = water(s.water(), path + ".water");
  if (s.has_seabed()) {
    const auto& b = s.seabed();
    YAML::Node m(YAML::NodeType::Map);
    if (b.has_albedo()) spectral(m, "albedo", b.albedo(), path + ".seabed.albedo");
    if (b.has_heightfield()) {
      const auto& h = b.heightfield();
      YAML::Node r(YAML::NodeType::Map);
      r["type"] = "ripples";
      r["amplitude"] = h.amplitude();
      r["wavelength"] = h.wavelength();
      MURK_OPT(r, h, direction_deg);
      MURK_OPT(r, h, octaves);
      MURK_OPT(r, h, seed);
      m["heightfield"] = r;
    }
    n["seabed"] = m;
  }
  for (int i = 0; i < s.objects_size(); ++i) n["objects"].push_back(scene_object(s.objects(i), idx(path + ".objects", i)));
  for (int i = 0; i < s.lights_size(); ++i) n["lights"].push_back(light(s.lights(i), idx(path + ".lights", i)));
  if (s.has_vehicle()) {
    const auto& v = s.vehicle();
    YAML::Node m(YAML::NodeType::Map);
    MURK_VEC(m, v, position);
    m["yaw_deg"] = v.yaw_deg();
    m["pitch_deg"] = v.pitch_deg();
    m["roll_deg"] = v.roll_deg();
    n["vehicle"] = m;
  }
  if (s.has_solver()) n["solver"] = to_yaml(s.solver(), path + ".solver");
  return n;
}

YAML::Node to_yaml(const v1::Render& r, const std::string& path) {
  YAML::Node n(YAML::NodeType::Map);
  if (r.has_camera()) {
    const auto& c = r.camera();
    YAML::Node m(YAML::NodeType::Map);
    MURK_OPT(m, c, width);
    MURK_OPT(m, c, height);
    MURK_OPT(m, c, fov_deg);
    MURK_OPT(m, c, fx);
    MURK_OPT(m, c, fy);
    MURK_OPT(m, c, cx);
    MURK_OPT(m, c, cy);
    if (c.has_distortion()) {
      const auto& d = c.distortion();
      m["distortion"]["k1"] = d.k1();
      m["distortion"]["k2"] = d.k2();
      m["distortion"]["p1"] = d.p1();
      m["distortion"]["p2"] = d.p2();
      m["distortion"]["k3"] = d.k3();
    }
    MURK_OPT(m, c, flat_port);
    MURK_OPT(m, c, vignetting);
    MURK_VEC(m, c, offset);
    MURK_OPT(m, c, tilt_deg);
    word(m, "sensor", c.sensor(), &v1::SensorKind_Name<v1::SensorKind>, "SENSOR_KIND_", path + ".camera.sensor");
    MURK_OPT(m, c, exposure_s);
    MURK_OPT(m, c, gain);
    MURK_OPT(m, c, auto_exposure);
    MURK_OPT(m, c, white_balance);
    if (c.has_noise()) {
      const auto& z = c.noise();
      m["noise"]["full_well_e"] = z.full_well_e();
      m["noise"]["read_noise_e"] = z.read_noise_e();
      if (z.has_seed()) m["noise"]["seed"] = z.seed();
    }
    MURK_OPT(m, c, bits);
    n["camera"] = m;
  }
  if (r.has_trajectory()) {
    const auto& t = r.trajectory();
    YAML::Node m(YAML::NodeType::Map);
    MURK_OPT(m, t, frame_rate);
    MURK_OPT(m, t, duration_s);
    for (const auto& w : t.waypoints()) {
      YAML::Node p(YAML::NodeType::Map);
      p["t"] = w.t();
      if (w.has_position()) p["position"] = vec3(w.position());
      p["yaw_deg"] = w.yaw_deg();
      p["pitch_deg"] = w.pitch_deg();
      p["roll_deg"] = w.roll_deg();
      m["waypoints"].push_back(p);
    }
    if (t.has_generator()) {
      const auto& g = t.generator();
      YAML::Node q(YAML::NodeType::Map);
      word(q, "type", g.type(), &v1::GeneratorType_Name<v1::GeneratorType>, "GENERATOR_TYPE_",
           path + ".trajectory.generator.type");
      MURK_OPT(q, g, altitude);
      MURK_OPT(q, g, lateral_offset);
      MURK_OPT(q, g, speed);
      MURK_OPT(q, g, heading_noise_deg);
      MURK_OPT(q, g, spacing);
      MURK_OPT(q, g, seed);
      if (g.has_from()) {
        q["from"].push_back(g.from().x());
        q["from"].push_back(g.from().y());
      }
      if (g.has_to()) {
        q["to"].push_back(g.to().x());
        q["to"].push_back(g.to().y());
      }
      m["generator"] = q;
    }
    n["trajectory"] = m;
  }
  return n;
}

#undef MURK_OPT
#undef MURK_VEC

std::string canonical_yaml(const YAML::Node& node) {
  YAML::Emitter out;
  emit_sorted(out, node);
  return std::string(out.c_str()) + "\n";
}

VolumeSpec volume_spec(const v1::CreateVolumeRequest& request, const Limits& limits) {
  YAML::Node node;
  switch (request.scene_source_case()) {
    case v1::CreateVolumeRequest::kScene: node = to_yaml(request.scene()); break;
    case v1::CreateVolumeRequest::kSceneYaml:
      // The caller's text is read first so that errors carry its own lines.
      load_scene(request.scene_yaml(), "scene_yaml", true);
      node = parse(request.scene_yaml(), "scene_yaml");
      break;
    default: invalid("scene", "one of scene or scene_yaml is required");
  }
  if (!node.IsMap()) invalid("scene_yaml", "must be a map");
  if (request.has_solver()) {
    const YAML::Node overrides = to_yaml(request.solver());
    std::vector<std::string> keys;
    for (const auto& kv : overrides) keys.push_back(kv.first.as<std::string>());
    for (const auto& k : keys) node["solver"][k] = YAML::Clone(overrides[k]);
  }
  VolumeSpec spec;
  spec.yaml = canonical_yaml(node);
  spec.scene = load_scene(spec.yaml, "scene", false);
  spec.settings = solver::resolve_settings(spec.scene);
  const auto& g = spec.settings.grid;
  const std::int64_t voxels = std::int64_t(g[0]) * g[1] * g[2];
  if (voxels > limits.max_voxels)
    throw RequestError(Kind::resource_exhausted, "solver.grid: " + std::to_string(voxels) +
                                                     " voxels is more than this server's limit of " +
                                                     std::to_string(limits.max_voxels));
  const std::size_t directions = solver::make_quadrature(spec.settings).size();
  if (directions > std::size_t(limits.max_directions))
    throw RequestError(Kind::resource_exhausted, "solver.directions: " + std::to_string(directions) +
                                                     " directions is more than this server's limit of " +
                                                     std::to_string(limits.max_directions));
  if (spec.scene.wavelengths.size() > limits.max_bands)
    throw RequestError(Kind::resource_exhausted, "spectrum: " + std::to_string(spec.scene.wavelengths.size()) +
                                                     " bands is more than this server's limit of " +
                                                     std::to_string(limits.max_bands));
  // The volume format version is hashed too: a solver that writes another
  // format (and may solve the same scene differently) gets new ids, instead of
  // serving volumes of the old format it cannot read.
  const std::string keyed = spec.yaml + "\nvolume format " + std::to_string(solver::kVolumeFormatVersion);
  const std::uint64_t h = solver::fnv1a64(keyed.data(), keyed.size());
  char id[17];
  std::snprintf(id, sizeof id, "%016llx", static_cast<unsigned long long>(h));
  spec.id = id;
  return spec;
}

scene::RenderDesc render_desc(const v1::RenderTrajectoryRequest& r, const Limits& limits) {
  return render_of(r, limits);
}

scene::RenderDesc render_desc(const v1::RenderFrameRequest& r, const Limits& limits) { return render_of(r, limits); }

std::string volume_id(const std::string& name, const std::string& field) {
  const std::string prefix = "volumes/";
  const bool ok = name.size() == prefix.size() + 16 && name.compare(0, prefix.size(), prefix) == 0 &&
                  std::all_of(name.begin() + static_cast<std::ptrdiff_t>(prefix.size()), name.end(),
                              [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
  if (!ok) {
    std::string shown = name.substr(0, 80);
    for (char& c : shown)
      if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
    invalid(field, "must be volumes/{16 hex digits}, got \"" + shown + "\"");
  }
  return name.substr(prefix.size());
}

void to_proto(const render::Frame& f, const solver::SolvedVolume& volume, const scene::RenderDesc& desc,
              v1::ImageEncoding encoding, bool include_mask, bool include_depth, int frames, v1::RenderedFrame& out) {
  const auto& t = f.truth;
  out.set_index(t.index);
  out.set_timestamp_s(t.pose.t);
  out.set_frames(frames);
  v1::Image* img = out.mutable_image();
  const int w = f.image.width, h = f.image.height, c = f.image.channels;
  img->set_width(w);
  img->set_height(h);
  if (encoding == v1::IMAGE_ENCODING_UNSPECIFIED)
    encoding = desc.camera.bits == 16 ? v1::IMAGE_ENCODING_PNG16 : v1::IMAGE_ENCODING_PNG8;
  img->set_encoding(encoding);
  switch (encoding) {
    case v1::IMAGE_ENCODING_PNG16:
      img->set_channels(c);
      img->set_data(bytes_of(image::encode_png16(w, h, c, render::encode_srgb16(f.image))));
      break;
    case v1::IMAGE_ENCODING_EXR: {
      std::vector<std::string> names;
      for (const auto& b : volume.bands) names.push_back(std::to_string(int(std::lround(b.medium.nm))) + "nm");
      img->set_channels(f.bands.bands);
      for (const auto& n : names) img->add_channel_names(n);
      img->set_data(bytes_of(image::encode_exr(w, h, names, f.bands.radiance)));
      break;
    }
    case v1::IMAGE_ENCODING_RAW: {
      img->set_channels(c);
      static const char* kRgb[] = {"R", "G", "B"};
      for (int i = 0; i < c; ++i) img->add_channel_names(c == 3 ? kRgb[i] : "Y");
      std::string data(f.image.linear.size() * sizeof(float), '\0');
      std::memcpy(data.data(), f.image.linear.data(), data.size());  // x86-64: little-endian already
      img->set_data(std::move(data));
      break;
    }
    default:
      img->set_encoding(v1::IMAGE_ENCODING_PNG8);
      img->set_channels(c);
      img->set_data(bytes_of(image::encode_png8(w, h, c, render::encode_srgb8(f.image))));
      break;
  }
  v1::GroundTruth* g = out.mutable_truth();
  put(g->mutable_vehicle_position(), t.pose.position);
  put(g->mutable_world_from_vehicle(), t.pose.world_from_vehicle);
  put(g->mutable_camera_position(), t.camera_position);
  put(g->mutable_world_from_camera(), t.world_from_camera);
  auto* k = g->mutable_intrinsics();
  k->set_width(t.intrinsics.width);
  k->set_height(t.intrinsics.height);
  k->set_fx(t.intrinsics.fx);
  k->set_fy(t.intrinsics.fy);
  k->set_cx(t.intrinsics.cx);
  k->set_cy(t.intrinsics.cy);
  const auto& d = t.intrinsics.distortion;
  for (double v : {d.k1, d.k2, d.p1, d.p2, d.k3}) k->add_distortion(v);
  g->set_cable_visible(t.cable_visible);
  for (const auto& run : t.centreline) {
    auto* r = g->add_centreline();
    for (const auto& p : run) {
      auto* q = r->add_points();
      q->set_x(p.x());
      q->set_y(p.y());
    }
  }
  if (include_mask) {
    std::vector<std::uint8_t> mask(t.cable_mask.size());
    for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = t.cable_mask[i] ? 255 : 0;
    g->set_mask_png(bytes_of(image::encode_png8(w, h, 1, mask)));
  }
  if (include_depth) g->set_depth_exr(bytes_of(image::encode_exr(w, h, {"Z"}, t.depth)));
}

}  // namespace murk::server
