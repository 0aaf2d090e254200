#pragma once
// Requests to core types, and core results to responses. The typed scene and
// render messages mirror the YAML formats key for key, so they are converted to
// YAML and read by the same loaders: the same validation, the same key paths
// in every error. Nothing here solves or renders.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <stdexcept>
#include <string>

#include "murk/core/render/frame_maker.h"
#include "murk/core/scene/render_desc.h"
#include "murk/core/scene/scene_desc.h"
#include "murk/core/solver/solver.h"
#include "murk/v1/render_service.pb.h"
#include "murk/v1/volume_service.pb.h"

namespace murk::server {

// What one request may ask of the server; beyond it, RESOURCE_EXHAUSTED.
struct Limits {
  std::int64_t max_voxels = 128LL * 128 * 128;
  int max_directions = 1024;
  int max_bands = 96;
  int max_frames = 10000;               // per request
  std::int64_t max_image_pixels = 4096LL * 4096;
  int max_concurrent_solves = 1;
  int max_queued_solves = 64;
  int max_streams = 8;                  // concurrent frame streams
  int max_message_bytes = 64 << 20;
};

// A bad request: which rule, and the field it names.
class RequestError : public std::runtime_error {
 public:
  enum class Kind { invalid_argument, not_found, failed_precondition, resource_exhausted };
  RequestError(Kind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

// The YAML the typed messages stand for. Throws RequestError naming the field
// (with `prefix`, e.g. "scene.lights[1].type") for what the YAML cannot say.
YAML::Node to_yaml(const v1::Scene& scene, const std::string& prefix = "scene");
YAML::Node to_yaml(const v1::SolverOptions& solver, const std::string& prefix = "solver");
YAML::Node to_yaml(const v1::Render& render, const std::string& prefix = "render");

// Block YAML with every map's keys sorted: equal content, equal text.
std::string canonical_yaml(const YAML::Node& node);

// A volume to solve: the content id (16 hex digits) of the canonical scene with
// the request's solver overrides merged in, that YAML, and what it reads as.
struct VolumeSpec {
  std::string id;
  std::string yaml;
  scene::SceneDesc scene;
  solver::SolverSettings settings;
};
VolumeSpec volume_spec(const v1::CreateVolumeRequest& request, const Limits& limits);

// The render a request describes, checked against the limits for this volume.
scene::RenderDesc render_desc(const v1::RenderTrajectoryRequest& request, const Limits& limits);
scene::RenderDesc render_desc(const v1::RenderFrameRequest& request, const Limits& limits);

// "volumes/{id}" -> id; INVALID_ARGUMENT naming `field` otherwise.
std::string volume_id(const std::string& name, const std::string& field = "name");
inline std::string volume_name(const std::string& id) { return "volumes/" + id; }

// A rendered frame as the API sends it, encoded as asked (UNSPECIFIED: the
// render's PNG bits). PNG bytes equal the files `murk render` writes.
void to_proto(const render::Frame& frame, const solver::SolvedVolume& volume, const scene::RenderDesc& desc,
              v1::ImageEncoding encoding, bool include_mask, bool include_depth, int frames, v1::RenderedFrame& out);

}  // namespace murk::server
