// The direct load: what collides in each voxel, and the directions it travelled
// as spherical harmonic moments (LightLoad::direction), which the solve's first
// scattering multiplies by the truncated phase function's chi'_l.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "murk/core/scene/boundaries.h"
#include "murk/core/scene/geometry.h"
#include "murk/core/scene/scene_loader.h"
#include "murk/core/solver/direct_light.h"
#include "murk/core/solver/medium.h"
#include "murk/core/solver/spherical_harmonics.h"

using namespace murk;

namespace {

constexpr int kOrder = 3;
constexpr int kMoments = (kOrder + 1) * (kOrder + 1);

struct Loaded {
  scene::SceneDesc scene;
  solver::Grid grid;
  scene::Boundaries bounds;
  solver::DirectLoad load;
};

// A 2 m periodic box of HG water on an 8^3 grid, loaded at SH order 3.
Loaded load(const std::string& lights, int near_cells) {
  Loaded l;
  l.scene = scene::load_scene_string(
      "water: {absorption: 0.3, scattering: 0.5, phase: {type: henyey_greenstein, g: 0.8}}\n"
      "seabed: {albedo: 0.3}\nspectrum: {bands: [450, 550]}\n"
      "domain: {size: [2, 2, 2], origin: [-1, -1, 0], lateral: periodic}\n" +
      lights);
  l.grid.nx = l.grid.ny = l.grid.nz = 8;
  l.grid.origin = Eigen::Vector3d(-1, -1, 0);
  l.grid.voxel = Eigen::Vector3d::Constant(0.25);
  l.bounds = scene::boundaries_of(l.scene.domain);
  const auto media = solver::build_media(l.scene, l.grid, {kOrder, true});
  const scene::ObjectSet objects(l.scene);
  l.load = solver::load_direct(l.scene, l.grid, l.bounds, media, objects, {4, near_cells, kOrder});
  return l;
}

// The moments of voxel v over the power that collided there (every band).
std::vector<double> mean_moments(const solver::DirectLoad& load, const std::vector<double>& collided,
                                 const std::vector<float>& direction, std::size_t v) {
  double all = 0.0;
  for (int k = 0; k < load.bands; ++k) all += collided[v * load.bands + k];
  std::vector<double> m(kMoments, 0.0);
  for (int i = 0; i < kMoments; ++i) m[i] = all > 0.0 ? double(direction[v * kMoments + i]) / all : 0.0;
  return m;
}

}  // namespace

TEST(DirectLight, OneBeamsMomentsAreItsDirection) {
  // Sunlight travels one way: in every voxel its moments are Y_lm of that
  // direction (to float precision), as a single ray's deposit is.
  const Loaded l = load("lights: [{type: sun, zenith_deg: 40, azimuth_deg: 70, irradiance: 1.5}]\n", -1);
  ASSERT_EQ(l.load.lights.size(), 1u);
  const solver::LightLoad& sun = l.load.lights[0];
  ASSERT_EQ(sun.moments, kMoments);
  const Eigen::Vector3d d = scene::sun_in_water(std::get<scene::SunDesc>(l.scene.lights[0].light), l.bounds).direction;
  std::vector<double> y(kMoments);
  solver::eval_sh(kOrder, d, y);
  int checked = 0;
  for (std::size_t v = 0; v < l.grid.count(); ++v) {
    const auto m = mean_moments(l.load, sun.collided, sun.direction, v);
    if (m[0] == 0.0) continue;
    ++checked;
    for (int i = 0; i < kMoments; ++i)
      ASSERT_NEAR(m[i], y[i], 1e-5) << "voxel " << v << ", moment " << i << ": the beam has one direction";
  }
  EXPECT_EQ(checked, int(l.grid.count())) << "the sun lights every voxel of a periodic box";
}

TEST(DirectLight, PeriodicCopiesArriveFromEverySide) {
  // A lamp at a voxel centre's height in a periodic box: in that layer the
  // farther copies' light arrives horizontally from every azimuth: within the
  // voxel's 0.125 m half height seen from at least 0.7 m (the lamp to the
  // nearest side), 10 degrees, so every direction's P_2(cos theta) is below
  // -0.454. Light from one mean direction, spread in a cone about it, would
  // have its P_2 from that direction's and the cone's width, near 0 where the
  // copies' flows cancel.
  const Loaded l = load("lights: [{type: point, position: [0.3, -0.2, 1.125], power_w: 20}]\n", 0);
  const solver::LightLoad& lamp = l.load.lights[0];
  ASSERT_FALSE(lamp.far_collided.empty()) << "periodic sides split the copies";
  const double y20_of_p2 = std::sqrt(5.0 / (4.0 * std::numbers::pi));  // Y_20 = sqrt(5 / 4 pi) P_2
  const int k = 4;  // the layer whose centre is at 1.125 m
  for (int j = 0; j < l.grid.ny; ++j)
    for (int i = 0; i < l.grid.nx; ++i) {
      const std::size_t v = l.grid.index(i, j, k);
      const auto m = mean_moments(l.load, lamp.far_collided, lamp.far_direction, v);
      ASSERT_GT(m[0], 0.0) << "the copies light voxel " << i << ", " << j;
      const double p2 = m[solver::sh_index(2, 0)] / y20_of_p2;
      EXPECT_LT(p2, -0.454) << "voxel " << i << ", " << j << ": the copies' light is horizontal";
      EXPECT_GT(p2, -0.5 - 1e-4) << "voxel " << i << ", " << j << ": P_2 of any direction is at least -1/2";
      EXPECT_NEAR(m[solver::sh_index(1, 0)], 0.0, 1e-3) << "as much light rises to the layer as falls to it";
    }
}
