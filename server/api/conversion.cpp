#include "murk/server/api/conversion.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "murk/core/base/hash.h"
#include "murk/core/optics/jerlov.h"
#include "murk/core/image/image_io.h"
#include "murk/core/render/renderer.h"
#include "murk/core/scene/scene_archive.h"
#include "murk/core/scene/scene_loader.h"
#include "murk/core/solver/volume_file.h"
#include "murk/server/api/message_tree.h"

namespace murk::server {

namespace {

using Kind = RequestError::Kind;

[[noreturn]] void invalid(const std::string& field, const std::string& message) {
  throw RequestError(Kind::invalid_argument, field + ": " + message);
}

// Runs a loader, turning its errors into one INVALID_ARGUMENT that lists them
// all with their key paths, and lines (after `source`) where they came from
// the caller's text.
template <class Load>
auto checked(Load&& load, const std::string& source) {
  try {
    return load();
  } catch (const scene::SceneError& e) {
    std::string msg;
    for (const auto& d : e.errors()) {
      if (!msg.empty()) msg += "; ";
      msg += (d.line > 0 ? source + ":" + std::to_string(d.line) + ": " : std::string()) + d.str();
    }
    throw RequestError(Kind::invalid_argument, msg.empty() ? std::string(e.what()) : msg);
  }
}

// The request's solver options as a tree of solver keys (empty: none).
scene::Node solver_overrides(const v1::CreateVolumeRequest& request) {
  return request.has_solver() ? message_tree(request.solver(), "solver") : scene::Node::map();
}

// The request's scene, typed or as text, read by core/scene's loader with the
// request's solver options over its own. Errors name "scene" for both; the
// text's errors also carry its lines.
scene::SceneDesc scene_of(const v1::CreateVolumeRequest& request) {
  const scene::Node overrides = solver_overrides(request);
  switch (request.scene_source_case()) {
    case v1::CreateVolumeRequest::kScene:
      return checked([&] { return scene::load_scene(message_tree(request.scene(), ""), "scene", overrides); },
                     "scene");
    case v1::CreateVolumeRequest::kSceneYaml:
      return checked([&] { return scene::load_scene_string(request.scene_yaml(), "scene", overrides); },
                     "scene_yaml");
    default: invalid("scene", "one of scene or scene_yaml is required");
  }
}

void check_limits(const VolumeSpec& spec, const Limits& limits) {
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
    case Request::kRender:
      desc = checked([&] { return scene::load_render(message_tree(r.render(), ""), "render"); }, "render");
      break;
    case Request::kRenderYaml:
      desc = checked([&] { return scene::load_render_string(r.render_yaml(), "render_yaml"); }, "render_yaml");
      break;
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

VolumeSpec volume_spec(const v1::CreateVolumeRequest& request, const Limits& limits) {
  VolumeSpec spec;
  spec.scene = scene_of(request);
  spec.settings = solver::resolve_settings(spec.scene);
  check_limits(spec, limits);
  spec.id = content_id(spec.scene);
  return spec;
}

// The volume format version is hashed too: a solver that writes another
// format (and may solve the same scene differently) gets new ids, instead of
// serving volumes of the old format it cannot read. Likewise the water
// presets' revision: the archive keeps a preset's name, not its values.
std::string content_id(const scene::SceneDesc& scene) {
  const std::string keyed = scene::encode_scene(scene) + "volume format " + std::to_string(solver::kVolumeFormatVersion) +
                            " water presets " + std::to_string(optics::kWaterPresetsRevision);
  return base::hex16(base::fnv1a64(keyed));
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

namespace {

void image_to_proto(const render::Frame& f, const FrameSource& source, v1::ImageEncoding encoding, v1::Image* img) {
  const int w = f.image.width, h = f.image.height, c = f.image.channels;
  img->set_width(w);
  img->set_height(h);
  if (encoding == v1::IMAGE_ENCODING_UNSPECIFIED)
    encoding = source.desc.camera.bits == 16 ? v1::IMAGE_ENCODING_PNG16 : v1::IMAGE_ENCODING_PNG8;
  img->set_encoding(encoding);
  switch (encoding) {
    case v1::IMAGE_ENCODING_PNG16:
      img->set_channels(c);
      img->set_data(bytes_of(image::encode_png16(w, h, c, render::encode_srgb16(f.image))));
      break;
    case v1::IMAGE_ENCODING_EXR: {
      std::vector<std::string> names;
      for (const auto& b : source.volume.bands) names.push_back(std::to_string(int(std::lround(b.medium.nm))) + "nm");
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
}

void truth_to_proto(const render::Frame& f, const FrameFormat& format, v1::GroundTruth* g) {
  const auto& t = f.truth;
  const int w = f.image.width, h = f.image.height;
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
  g->set_truth_version(render::kTruthVersion);
  g->set_followed_label(t.followed_label);
  for (const auto& c : t.cables) {
    if (c.label == t.followed_label) g->set_followed_cable(c.id);
    auto* ct = g->add_cables();
    ct->set_id(c.id);
    ct->set_label(c.label);
    ct->set_visible(c.visible);
    for (const auto& run : c.runs) {
      auto* r = ct->add_runs();
      r->set_cover(run.cover == scene::CableCover::exposed          ? v1::CABLE_COVER_EXPOSED
                   : run.cover == scene::CableCover::partly_covered ? v1::CABLE_COVER_PARTLY_COVERED
                                                                    : v1::CABLE_COVER_BURIED);
      r->set_seen(run.seen);
      r->set_s_begin_m(run.s_begin_m);
      r->set_s_end_m(run.s_end_m);
      for (const auto& p : run.points) {
        auto* q = r->add_points();
        q->set_x(p.x());
        q->set_y(p.y());
      }
    }
    if (c.contrast) {
      auto* contrast = ct->mutable_contrast();
      contrast->set_contrast_to_noise(c.contrast->contrast_to_noise);
      contrast->set_cable_level(c.contrast->cable_level);
      contrast->set_seabed_level(c.contrast->seabed_level);
      contrast->set_noise(c.contrast->noise);
      contrast->set_cable_pixels(c.contrast->cable_pixels);
      contrast->set_seabed_pixels(c.contrast->seabed_pixels);
    }
  }
  if (format.include_mask) {
    std::vector<std::uint8_t> mask(t.cable_mask.size());
    for (std::size_t i = 0; i < mask.size(); ++i)
      mask[i] = t.followed_label > 0 && t.cable_mask[i] == t.followed_label ? 255 : 0;
    g->set_mask_png(bytes_of(image::encode_png8(w, h, 1, mask)));
    g->set_labels_png(bytes_of(image::encode_png8(w, h, 1, t.cable_mask)));
  }
  if (format.include_depth) g->set_depth_exr(bytes_of(image::encode_exr(w, h, {"Z"}, t.depth)));
}

}  // namespace

void to_duration(double seconds, google::protobuf::Duration* d) {
  const double whole = std::floor(seconds);
  d->set_seconds(static_cast<std::int64_t>(whole));
  d->set_nanos(static_cast<std::int32_t>(std::lround((seconds - whole) * 1e9) % 1000000000));
}

void to_proto(const render::Frame& frame, const FrameSource& source, const FrameFormat& format,
              v1::RenderedFrame& out) {
  out.set_index(frame.truth.index);
  to_duration(frame.truth.pose.t, out.mutable_time());
  out.set_frames(source.frames);
  image_to_proto(frame, source, format.encoding, out.mutable_image());
  truth_to_proto(frame, format, out.mutable_truth());
}

}  // namespace murk::server
