#pragma once
// A frame's ground truth (docs/render-format.md, truth files): the poses and
// intrinsics, and for every cable in the scene its id, its label in the label
// image, its centreline in the image in runs classed by how it lies
// (exposed, partly covered, buried) and whether the renderer's rays see it,
// and its contrast-to-noise ratio measured on the noise-free frame
// (docs/evaluation.md).

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "murk/core/render/camera.h"
#include "murk/core/render/renderer.h"
#include "murk/core/render/trajectory.h"
#include "murk/core/scene/cable_route.h"

namespace murk::render {

// The truth files' version (truth_NNNNN.json, RenderedFrame.truth):
// 1 had one cable's `cable_visible` and `centreline`; 2 adds `truth_version`,
// `followed_cable` and `cables` (every cable: id, label, runs, contrast to noise).
inline constexpr int kTruthVersion = 2;

// A stretch of one cable's centreline inside the image: its points in order
// along the cable (distorted pixels: the cable's centre, or the seabed above
// it where the centre lies under the sand), its arc length range, how it lies, and
// whether the rays through those points end on it (false: buried, or hidden
// behind another object).
struct CableRun {
  scene::CableCover cover = scene::CableCover::exposed;
  bool seen = false;
  double s_begin_m = 0.0, s_end_m = 0.0;
  std::vector<Eigen::Vector2d> points;
};

// The noise-free contrast of a cable against the seabed beside it
// (docs/evaluation.md, contrast to noise): sensor levels in [0, 1].
struct CableContrast {
  double cable_level = 0.0, seabed_level = 0.0;
  double noise = 0.0;  // one sensor value's noise at the mean of the two levels
  double contrast_to_noise = 0.0;  // |seabed - cable| / noise
  int cable_pixels = 0, seabed_pixels = 0;
};

struct CableTruth {
  std::string id;  // as the scene gives it ("" when it gives none)
  int label = 0;   // k: the cable's value in the label image (its place among the scene's cables, from 1)
  bool visible = false;  // some run is seen
  std::vector<CableRun> runs;
  std::optional<CableContrast> contrast;  // when the cable and seabed beside it are both in the frame
};

struct GroundTruth {
  int index = 0;
  Pose pose;  // the vehicle's
  Eigen::Vector3d camera_position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond world_from_camera = Eigen::Quaterniond::Identity();
  Intrinsics intrinsics;
  // The cable the trajectory follows or crosses (the scene's first otherwise):
  // its label (0: no cable), visibility and seen centreline, as version 1 had them.
  int followed_label = 0;
  bool cable_visible = false;
  // The followed cable's visible centreline in pixels, in order along the cable; a run
  // breaks (a new inner vector) where the cable is hidden or leaves the image.
  std::vector<std::vector<Eigen::Vector2d>> centreline;
  std::vector<CableTruth> cables;        // every cable, in label order
  std::vector<std::uint8_t> cable_mask;  // the label image: k where a pixel's ray ends on cable k, 0 elsewhere
  std::vector<float> depth;              // m along the ray; infinity where none
};

// What the cable truth needs of the frame, beside the scene.
struct TruthInputs {
  const Camera* camera = nullptr;
  Eigen::Vector3d camera_position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d world_from_camera = Eigen::Matrix3d::Identity();
  const BandFrame* bands = nullptr;          // its object per pixel
  const DevelopedFrame* clean = nullptr;     // the developed frame before sensor noise
  double full_well_e = 0.0, read_noise_e = 0.0;  // the sensor's noise (full_well_e 0: none)
  int bits = 8;                               // of the output image
};

// Fills the label image, every cable's truth and the followed cable's
// version-1 fields. followed_object: index into scene.objects (-1: none).
void make_cable_truth(const scene::SceneDesc& scene, int followed_object, const TruthInputs& in, GroundTruth& t);

// One sensor value's noise at level v in [0, 1]: shot and read noise for a
// full well in electrons (none when 0), and the output's quantisation step.
double sensor_noise(double level, double full_well_e, double read_noise_e, int bits);

}  // namespace murk::render
