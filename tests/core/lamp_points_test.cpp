// A frame's lamps in view, drawn as points for the peak blur (lamp_points.h).

#include "murk/core/render/lamp_points.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "murk/core/render/camera.h"
#include "murk/core/render/frame_maker.h"
#include "murk/core/render/peak_blur.h"
#include "murk/core/render/renderer.h"
#include "murk/core/scene/scene_loader.h"
#include "murk/core/solver/solver.h"

using namespace murk;

namespace {

solver::SolvedVolume solve_text(const std::string& yaml) {
  const scene::SceneDesc s = scene::load_scene_string(yaml);
  return solver::solve(s, solver::resolve_settings(s));
}

// HG 0.9 water (b = 0.4, a = 0.1 1/m), a lamp 3 m up in an open 8 m box,
// and (optionally) a cable across the line from the camera below it.
std::string lamp_scene(bool cable) {
  std::string s = R"(
domain: {size: [8, 8, 4], origin: [-4, -4, 0]}
spectrum: {bands: [500]}
water: {absorption: 0.1, scattering: 0.4, phase: {type: henyey_greenstein, g: 0.9}}
seabed: {albedo: 0.3}
lights: [{type: point, position: [0.2, 0.1, 3], intensity_w_sr: 10, spectrum: [[380, 1], [780, 1]]}]
solver: {grid: [8, 8, 4], directions: S4, sh_order: 1}
)";
  if (cable) s += "objects: [{type: cable, points: [[-4, 0.05, 2], [4, 0.05, 2]], radius: 0.1, albedo: 0.1}]\n";
  return s;
}

// A camera 1 m below the lamp looking up at it.
struct Upward {
  render::Camera camera{render::Intrinsics::from_fov(64, 48, 60.0)};
  render::PixelRays rays{camera};
  Eigen::Vector3d origin{0.0, 0.0, 1.0};
  Eigen::Matrix3d world_from_camera;
  Upward() {
    // Camera z (forward) up the world's z, x along the world's x.
    world_from_camera << 1, 0, 0, 0, -1, 0, 0, 0, 1;
  }
};

}  // namespace

TEST(PixelPlace, FindsThePixelOfADirection) {
  // Directions through pixel centres, and between them, come back to their
  // pixel (indices: pixel x's centre is x) to a hundredth of a pixel; the
  // solid angle is the pinhole's, 1 / f^2 at the centre.
  const render::Intrinsics k = render::Intrinsics::from_fov(64, 48, 60.0);
  const render::Camera camera(k);
  const render::PixelRays rays(camera);
  for (const auto& [x, y] : {std::pair{31.0, 23.0}, std::pair{5.25, 40.5}, std::pair{60.7, 2.2}}) {
    const auto place = render::detail::pixel_place(rays, camera.ray(x + 0.5, y + 0.5));
    ASSERT_TRUE(place);
    EXPECT_NEAR(place->xy.x(), x, 0.01);
    EXPECT_NEAR(place->xy.y(), y, 0.01);
  }
  const auto centre = render::detail::pixel_place(rays, camera.ray(32.0, 24.0));
  ASSERT_TRUE(centre);
  EXPECT_NEAR(centre->solid_angle * k.fx * k.fy, 1.0, 0.01);
  EXPECT_FALSE(render::detail::pixel_place(rays, -camera.ray(32.0, 24.0))) << "behind the camera";
}

TEST(LampPoints, DrawsTheLampsPeakScatteredLight) {
  // The lamp 2 m above the camera and 0.2, 0.1 m aside lands f tan(angle)
  // from the frame's centre, and the point holds its drawn share w of
  // (e^{-K' D} - e^{-c D}) I / D^2, with K' = c - f b and f = g^2 (delta-M
  // at SH order 1 for HG).
  const auto vol = solve_text(lamp_scene(false));
  const lightfield::LightField field(vol);
  const Upward up;
  const auto seen = render::detail::lamps_in_view(field, up.origin, up.world_from_camera, up.rays);
  ASSERT_EQ(seen.points.size(), 1u);
  ASSERT_EQ(seen.images.size(), 1u);
  const auto& p = seen.points[0];
  const auto& image = seen.images[0];
  const double fx = up.camera.intrinsics().fx;
  EXPECT_NEAR(p.place.xy.x(), 31.5 + 0.1 * fx, 0.05);
  EXPECT_NEAR(p.place.xy.y(), 23.5 - 0.05 * fx, 0.05);
  const double c = 0.5, f_b = 0.81 * 0.4, dist = std::sqrt(0.2 * 0.2 + 0.1 * 0.1 + 4.0);
  EXPECT_NEAR((image.position - up.origin).norm(), dist, 1e-9);
  const double kept = std::exp(-(c - f_b) * dist), unscattered = std::exp(-c * dist);
  const double w = image.weight[0];
  EXPECT_NEAR(w, 1.0 - std::exp(-f_b * dist), 1e-4) << "the chance of a peak scattering on the way";
  std::vector<float> store(std::size_t(64 + 20) * (48 + 20) * field.band_stride(), 0.0f);
  const render::detail::Canvas canvas{64 + 20, 48 + 20, 10, field.band_stride(), store};
  render::detail::add_lamp_points(seen.points, canvas);
  double sum = 0.0;
  for (std::size_t i = 0; i < store.size(); i += std::size_t(field.band_stride())) sum += double(store[i]);
  const double expected = w * (kept - unscattered) * double(image.intensity[0]) / (dist * dist);
  EXPECT_NEAR(sum * p.place.solid_angle / expected, 1.0, 1e-3) << "float sums and the transmittance table";
}

TEST(LampPoints, LeavesOutLampsThatAreHiddenOrOutOfView) {
  const Upward up;
  {
    const auto vol = solve_text(lamp_scene(true));
    const lightfield::LightField field(vol);
    EXPECT_TRUE(render::detail::lamps_in_view(field, up.origin, up.world_from_camera, up.rays).points.empty())
        << "a cable is in the way";
  }
  const auto vol = solve_text(lamp_scene(false));
  const lightfield::LightField field(vol);
  Eigen::Matrix3d down;
  down << 1, 0, 0, 0, 1, 0, 0, 0, -1;
  EXPECT_TRUE(render::detail::lamps_in_view(field, up.origin, down, up.rays).points.empty()) << "looking away";
}

namespace {

// The light a frame holds, sum of radiance times pixel solid angle (W/m^2
// at the camera): cos^3 / (fx fy) per pixel of a pinhole.
double frame_light(const render::BandFrame& f, const render::PixelRays& rays, double fx, double fy) {
  double sum = 0.0;
  for (std::size_t px = 0; px < rays.direction.size(); ++px) {
    const double c = double(rays.direction[px].z());
    sum += double(f.radiance[px * std::size_t(f.bands)]) * c * c * c / (fx * fy);
  }
  return sum;
}

}  // namespace

TEST(LampPoints, FramesWithoutTheBlurHoldTheBlurredFramesLight) {
  // The blur only moves light among pixels, so a frame rendered without it
  // (fast's frames) holds the same light as with it, less what the blur
  // spreads past the frame's edges: the lamp in view drawn as a sharp point,
  // its veil leaving the drawn share out. Counting the lamp's peak in its
  // veil instead (every scattering of a photon in it) holds 14 % more here;
  // the 4 % allowed is for what the blur spreads past the edges and the
  // replicated border spreads in (2 % here).
  const auto vol = solve_text(lamp_scene(false));
  const lightfield::LightField field(vol);
  const render::Camera camera(render::Intrinsics::from_fov(64, 48, 60.0));
  const render::PixelRays rays(camera);
  render::Pose pose;
  pose.position = Eigen::Vector3d(0.0, 0.0, 1.0);
  render::CameraMount up;
  up.offset = Eigen::Vector3d::Zero();
  up.tilt_deg = -90.0;
  const render::PeakBlur blur(vol, render::pixels_per_radian(rays));
  render::RenderOptions options;
  options.threads = 1;
  const double sharp = frame_light(render::render_bands(field, pose, rays, up, options), rays,
                                   camera.intrinsics().fx, camera.intrinsics().fy);
  options.peak_blur = &blur;
  const double blurred = frame_light(render::render_bands(field, pose, rays, up, options), rays,
                                     camera.intrinsics().fx, camera.intrinsics().fy);
  EXPECT_NEAR(sharp / blurred, 1.0, 0.04) << "without the blur " << sharp << " W/m^2, with it " << blurred;
}

