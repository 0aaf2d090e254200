#pragma once
// A frame's lamps in view as blurred points (LightField::lamp_images): each
// veiled lamp's peak-scattered light, (e^{-K' D} - e^{-c D}) I / D^2 per band,
// deposited as radiance at its sub-pixel place on a canvas that extends the
// frame by a margin on every side, so that the peak blur then spreads it
// like the rest of what scattered in the peak (lamps just outside the frame
// included); a frame without the blur adds the points to itself, sharp.
// Namespace detail: for core/render's frame pipeline.

#include <Eigen/Core>
#include <optional>
#include <span>
#include <vector>

#include "murk/core/lightfield/light_field.h"
#include "murk/core/render/renderer.h"

namespace murk::render::detail {

// A frame-sized image with `margin` more pixels on every side, `stride`
// floats per pixel; frame pixel (x, y) is canvas pixel (x + margin, y + margin).
struct Canvas {
  int width = 0, height = 0, margin = 0, stride = 0;
  std::span<float> v;
  float* at(int x, int y) const { return v.data() + (std::size_t(y) * width + x) * stride; }
};

// Where a camera-frame direction falls among the rays' pixels (in pixel
// indices, fractional, possibly past the frame's edges by extrapolation),
// and the solid angle of a pixel there; nullopt when it is far outside.
struct PixelPlace {
  Eigen::Vector2d xy;
  double solid_angle = 0.0;
};
std::optional<PixelPlace> pixel_place(const PixelRays& rays, const Eigen::Vector3d& direction);

// The veiled lamps (and copies) that the camera at `origin` sees unblocked
// within the frame: what the frame draws as points, and leaves out of their
// veil (LightField::lamp_images), each with the share it draws. Lamps outside
// the frame keep their whole veil: placed by extrapolating the rays, their
// points' glow came out misplaced.
struct LampPoint {
  PixelPlace place;
  std::vector<float> irradiance;  // per band, the drawn share of the peak light at the camera, W/m^2
};
struct LampsInView {
  std::vector<lightfield::LightField::LampImage> images;  // for LightField::add_lamp_veil
  std::vector<LampPoint> points;                          // points[i] draws images[i]
};
LampsInView lamps_in_view(const lightfield::LightField& field, const Eigen::Vector3d& origin,
                          const Eigen::Matrix3d& world_from_camera, const PixelRays& rays);

// Adds the points' light to the canvas, as radiance over their pixels.
void add_lamp_points(std::span<const LampPoint> points, const Canvas& canvas);

}  // namespace murk::render::detail
