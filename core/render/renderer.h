#pragma once
// Camera frames through a solved volume: one ray per pixel through the light
// field (the solver's transfer law and stored SH sources, surfaces lit by the
// direct beams at the hit point and by the solved diffuse irradiance), then the
// sensor: band radiances -> channel values with exposure, gain and vignetting.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "murk/core/render/camera.h"
#include "murk/core/render/trajectory.h"
#include "murk/core/solver/light_field.h"
#include "murk/core/spectral/sensor.h"

namespace murk::render {

// Where the camera sits on the vehicle: an offset in the vehicle frame (x
// forward, y port, z up) and a downward tilt (0 looks forward, 90 straight down).
struct CameraMount {
  Eigen::Vector3d offset = Eigen::Vector3d(0.3, 0.0, -0.1);
  double tilt_deg = 90.0;
};

// Rotation taking camera-frame vectors (x right, y down, z forward) to the vehicle frame.
Eigen::Matrix3d vehicle_from_camera(const CameraMount& mount);

struct BandFrame {
  int width = 0, height = 0, bands = 0;
  std::vector<float> radiance;  // W m^-2 sr^-1 per band, [(y * width + x) * bands + band]
  std::vector<float> depth;     // distance along the ray to the first surface, m (inf: none)
  std::vector<int> object;      // the object the ray ends on, -1 for the seabed or none
};

// threads 0: all cores.
BandFrame render_bands(const solver::LightField& field, const Pose& pose, const Camera& camera,
                       const CameraMount& mount, int threads = 0);

struct DevelopedFrame {
  int width = 0, height = 0, channels = 0;
  std::vector<float> linear;  // sensor values, [(y * width + x) * channels + c]
};

DevelopedFrame develop(const BandFrame& frame, const Camera& camera, const spectral::SensorResponse& sensor,
                       const spectral::Exposure& exposure);

// Auto exposure: the gain that puts the given percentile of channel values at
// `target` (as a camera's metering would), or 1 for a black frame.
double auto_exposure_gain(const DevelopedFrame& frame, double percentile = 0.99, double target = 0.8);

// sRGB-encoded 8-bit pixels (linear values clipped at 1).
std::vector<std::uint8_t> encode_srgb8(const DevelopedFrame& frame);
std::vector<std::uint16_t> encode_srgb16(const DevelopedFrame& frame);

}  // namespace murk::render
