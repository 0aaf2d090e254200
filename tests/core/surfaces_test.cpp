// Lit surfaces (core/lightfield/surfaces.cpp): the diffuse light a seabed point
// gets from the solve, less what the objects beside it block.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "murk/core/lightfield/light_field.h"
#include "murk/core/scene/scene_loader.h"
#include "murk/core/solver/solver.h"

using namespace murk;

TEST(Surfaces, ACableOnTheSeabedShadowsTheDiffuseLightBesideIt) {
  // Sky light only (no beam), and a straight cable of radius R lying on the
  // seabed. A point on the seabed at x from the contact line sees the cable
  // fill its sky up to elevation 2 atan(R / x), which holds the share
  // R^2 / (x^2 + R^2) of the cosine-weighted hemisphere (the diffuse radiance
  // taken as isotropic, as the renderer takes it). The renderer traces 16
  // stratified directions in the band that can reach the cable, so each point
  // carries a sampling error of several hundredths of that share (16
  // directions), which averages out along the cable.
  const double r = 0.05;
  const scene::SceneDesc sc = scene::load_scene_string(R"(
domain: {size: [4, 4, 2], origin: [-2, -2, 0], lateral: periodic}
spectrum: {bands: [500]}
water: {absorption: 0.1, scattering: 0.2, phase: isotropic}
seabed: {albedo: 0.5}
objects:
  - {type: cable, points: [[0, -2, 0.05], [0, 2, 0.05]], radius: 0.05, albedo: 0.05}
lights:
  - {type: sky, model: cardioid, radiance: 0.02}
solver: {grid: [8, 8, 4], directions: S8}
)");
  const solver::SolvedVolume v = solver::solve(sc, solver::resolve_settings(sc));
  const lightfield::LightField f(v);
  const Eigen::Vector3d down(0, 0, -1);
  auto seabed_radiance = [&](double x, double y) {
    const lightfield::RayStop stop = f.trace(Eigen::Vector3d(x, y, 1.0), down);
    EXPECT_EQ(stop.end, lightfield::RayEnd::seabed) << "at x = " << x;
    std::vector<float> out(std::size_t(f.band_stride()));
    f.end_radiance(stop, down, out);
    return double(out[0]);
  };
  const double open = seabed_radiance(1.9, 0.3);  // 38 R away: below the renderer's 1 % bound
  ASSERT_GT(open, 0.0);
  // Averaged along the cable, where each point's directions are turned anew.
  for (const double x : {1.2 * r, 2.0 * r, 4.0 * r}) {
    double sum = 0.0;
    const int n = 40;
    for (int i = 0; i < n; ++i) sum += seabed_radiance(x, -1.0 + 0.05 * i) / open;
    const double expected = x * x / (x * x + r * r);
    EXPECT_NEAR(sum / n, expected, 0.02) << "at " << x / r << " radii from the cable";
  }
}
