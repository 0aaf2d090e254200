#include "murk/core/reference/light_tracer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "murk/core/reference/path_tracer.h"
#include "murk/core/scene/scene_loader.h"

using namespace murk;

namespace {
// Photons forward and paths backward estimate the same E_d: within their
// standard errors (three of them) and the disk's curvature bias (a few tenths
// of a per cent at 0.2 m from a lamp 1.5-2.5 m away).
void expect_forward_equals_backward(const scene::SceneDesc& s,
                                    const std::vector<Eigen::Vector3d>& points, long long photons) {
  reference::ForwardOptions f;
  f.photons = photons;
  f.radius_m = 0.2;
  const auto forward = reference::forward_downwelling(s, points, f);
  reference::ReferenceOptions b;
  b.paths = 20000;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto backward = reference::reference_probe(s, points[i], {}, b);
    for (std::size_t k = 0; k < forward[i].mean.size(); ++k) {
      const double fw = forward[i].mean[k], bw = backward.e_down.mean[k];
      const double se = std::hypot(forward[i].stderr_[k], backward.e_down.stderr_[k]);
      EXPECT_GT(bw, 0.0);
      EXPECT_NEAR(fw, bw, 3.0 * se + 0.005 * bw)
          << "point " << i << " band " << k << ": forward " << fw << " +- " << forward[i].stderr_[k]
          << ", backward " << bw << " +- " << backward.e_down.stderr_[k];
    }
  }
}
}  // namespace

TEST(LightTracer, AgreesWithBackwardPathsOverASeabed) {
  // Coastal water (Petzold-like particles) over sand, a point lamp: direct,
  // scattered and seabed-reflected light at a point near the seabed and one
  // in mid-water.
  const auto s = scene::load_scene_string(R"(
domain: {size: [4, 4, 3], origin: [-2, -2, 0]}
spectrum: {bands: [450, 550]}
water: {preset: coastal}
seabed: {albedo: sand}
lights: [{type: point, position: [0, 0, 2.5], power_w: 50}]
)");
  expect_forward_equals_backward(
      s, {Eigen::Vector3d(0.5, 0.3, 0.2), Eigen::Vector3d(-0.8, 0.5, 1.2)}, 2000000);
}

TEST(LightTracer, AgreesWithBackwardPathsUnderASpotInAPeriodicSlab) {
  // A spot's cone and falloff, a strongly forward HG phase function, a water
  // surface and periodic sides (light comes back in through them).
  const auto s = scene::load_scene_string(R"(
domain: {size: [3, 3, 3], origin: [-1.5, -1.5, 0], lateral: periodic, top: water_surface}
spectrum: {bands: [500]}
water: {absorption: 0.15, scattering: 0.6, phase: {type: henyey_greenstein, g: 0.9}}
seabed: {albedo: 0.3}
lights: [{type: spot, position: [0.2, 0, 2.2], direction: [0.3, 0, -1], inner_deg: 20, outer_deg: 35, power_w: 20}]
)");
  expect_forward_equals_backward(
      s, {Eigen::Vector3d(0.6, 0.1, 0.3), Eigen::Vector3d(-1.2, 0.9, 0.3)}, 400000);
}

TEST(LightTracer, RefusesTheSun) {
  const auto s = scene::load_scene_string(R"(
domain: {size: [2, 2, 2], lateral: periodic, top: water_surface}
spectrum: {bands: [500]}
water: {preset: clear_ocean}
lights: [{type: sun, zenith_deg: 30, irradiance: astm_g173}]
)");
  EXPECT_THROW(reference::forward_downwelling(s, {Eigen::Vector3d(1, 1, 0.5)}, {}),
               std::invalid_argument);
}
