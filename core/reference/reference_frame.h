#pragma once
// Camera frames from the Monte Carlo reference, with the renderer's camera
// model (render::Camera: intrinsics, distortion, flat port; vignetting is the
// sensor's and is left to render::develop), mount and pose: the band radiance
// arriving along each pixel's central ray, in render::BandFrame's layout, with
// a standard error per value. The lamps on the vehicle move with the pose.
// Diffuse light only, as in the renderer: a lamp or the sun seen directly is a
// delta. Every pixel and band has its own random stream, so a frame does not
// depend on the number of threads.

#include <array>
#include <cstdint>
#include <vector>

#include "murk/core/render/camera.h"
#include "murk/core/render/renderer.h"
#include "murk/core/render/trajectory.h"
#include "murk/core/scene/scene_desc.h"

namespace murk::reference {

struct FrameOptions {
  std::uint64_t seed = 1;
  int paths_per_pixel = 64;  // per band, in each pass
  // 0: one pass. Otherwise passes double the paths until the frame's relative
  // standard error (relative_stderr below) reaches this, or the cap.
  double target_relative_stderr = 0.0;
  long long max_paths_per_pixel = 1 << 16;
  int threads = 0;  // 0: all cores
  int max_depth = 10000;
  // The scene's bands to trace (indices), in order; empty: all. A subset costs
  // proportionally less and leaves the scene (band edges, spectra) unchanged.
  std::vector<int> bands;
  // The camera pixels to trace, (x, y); empty: all. Given, the frame is a
  // strip of pixels.size() x 1 values in this order (ReferenceFrame::pixels).
  std::vector<std::array<int, 2>> pixels;
};

struct ReferenceFrame {
  int width = 0, height = 0, bands = 0;
  std::vector<int> band_index;    // the scene band of each of the `bands` values per pixel
  std::vector<std::array<int, 2>> pixels;  // the camera pixel of each value's pixel (a strip), or empty: the whole camera
  long long paths_per_pixel = 0;  // per band
  std::vector<float> radiance;    // W m^-2 sr^-1, [(y * width + x) * bands + band]
  std::vector<float> stderr_;     // standard error of each value, same layout
  std::vector<int> object;        // the object each central ray ends on, -1 for the seabed or none
  double seconds = 0.0;

  // RMS standard error over pixels and bands over the RMS radiance.
  double relative_stderr() const;
};

// Throws std::invalid_argument when the camera is outside the water or a band
// or pixel is out of range.
ReferenceFrame reference_frame(const scene::SceneDesc& scene, const render::Pose& pose,
                               const render::Camera& camera, const render::CameraMount& mount,
                               const FrameOptions& options);

}  // namespace murk::reference
