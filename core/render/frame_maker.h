#pragma once
// Frames along a trajectory, with their ground truth: the camera, trajectory
// and sensor built from a RenderDesc; per frame the band radiances, the
// developed image (exposure, white balance, vignetting, seeded shot and read
// noise), and the truth a tracker is scored against.

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "murk/core/lightfield/light_field.h"
#include "murk/core/render/camera.h"
#include "murk/core/render/ground_truth.h"
#include "murk/core/render/renderer.h"
#include "murk/core/render/trajectory.h"
#include "murk/core/scene/render_desc.h"

namespace murk::render {

// Where a frame's time went, thread seconds.
struct FrameTimes {
  RenderTimes render;
  double develop = 0.0, noise = 0.0, truth = 0.0;
};

struct Frame {
  BandFrame bands;
  DevelopedFrame image;  // linear, exposed, in [0, 1] where not saturated
  GroundTruth truth;
  FrameTimes times;
};

// What a render file describes, as FrameMaker builds it (the Monte Carlo
// reference films the same camera along the same poses).
Intrinsics intrinsics_of(const scene::CameraDesc& camera);
Camera camera_of(const scene::CameraDesc& camera, double water_index);
CameraMount mount_of(const scene::CameraDesc& camera);
Trajectory trajectory_of(const scene::SceneDesc& scene, const scene::TrajectoryDesc& trajectory);
// The trajectory sampled at its frame rate and cut after its duration.
std::vector<Pose> frame_poses(const scene::SceneDesc& scene, const scene::TrajectoryDesc& trajectory);

class FrameMaker {
 public:
  // Throws std::invalid_argument when the trajectory cannot be built for this
  // scene (or names a cable it does not have).
  FrameMaker(const solver::SolvedVolume& volume, const scene::RenderDesc& desc, int threads = 0);

  int frames() const { return static_cast<int>(poses_.size()); }
  const Camera& camera() const { return camera_; }
  // What every frame is rendered with (threads, lattice, peak blur).
  RenderOptions render_options() const;
  const Pose& pose(int index) const { return poses_.at(static_cast<std::size_t>(index)); }
  // Safe to call from several threads at once.
  Frame render(int index) const;

 private:
  BandFrame bands_at(const Pose& pose, RenderTimes* times) const;

  const solver::SolvedVolume& volume_;
  scene::RenderDesc desc_;
  lightfield::LightField field_;  // at the scene's vehicle pose; each frame moves a copy
  Camera camera_;
  PixelRays rays_;
  CameraMount mount_;
  spectral::SensorResponse sensor_;
  spectral::Exposure exposure_;
  Trajectory trajectory_;
  std::vector<Pose> poses_;
  std::optional<PeakBlur> blur_;  // unless the render file turns it off
  int followed_ = -1;  // the object the truth's version-1 fields describe
  int threads_;
};

// What the render side of a quality preset does (docs/renderer.md): how
// finely a frame samples the water's in-scattered light and the surfaces'
// lighting, and whether it blurs the forward peak (with the camera's
// `peak_blur` also on).
struct RenderQuality {
  int lattice_across = 80;
  int surface_step = 1;
  bool peak_blur = true;
};
RenderQuality render_quality(scene::Quality quality);

// The camera's scale in the water for the peak blur: pixels per radian
// between the central pixels' rays (0 when they coincide).
double pixels_per_radian(const PixelRays& rays);

// The vehicle description of a pose (for LightField::moved).
scene::VehicleDesc vehicle_at(const Pose& pose);

// Adds seeded photon shot noise and read noise to values in [0, 1] of a sensor
// with this full well (electrons); values are clipped at the full well. The
// result does not depend on the number of threads (0: all cores).
void add_sensor_noise(DevelopedFrame& frame, double full_well_e, double read_noise_e, std::uint64_t seed,
                      int threads = 0);

}  // namespace murk::render
