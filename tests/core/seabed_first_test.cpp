#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "murk/core/lightfield/light_field.h"
#include "murk/core/scene/scene_loader.h"
#include "murk/core/solver/solver.h"

using namespace murk;

namespace {

// The seabed's diffuse irradiance at q two ways: what a frame lights it with
// (its radiance, less the direct beams, times pi / albedo), and a probe's
// integral of the radiance arriving from above, which marches every ray.
struct Diffuse {
  double frame, probe;
};

Diffuse seabed_diffuse(const lightfield::LightField& f, const Eigen::Vector3d& q, double albedo) {
  const Eigen::Vector3d camera = q + Eigen::Vector3d(0.0, 0.0, 1.0), down(0.0, 0.0, -1.0);
  const lightfield::RayStop stop = f.trace(camera, down);
  std::vector<float> end(std::size_t(f.band_stride()));
  f.end_radiance(stop, down, end);
  std::vector<lightfield::LightField::Beam> beams;
  f.direct_beams(stop.point + Eigen::Vector3d(0.0, 0.0, 1e-6), beams);
  double direct = 0.0;
  for (const auto& b : beams) direct += double(b.irradiance[0]) * std::max(0.0, -b.direction.z());
  const auto p = f.probe(stop.point + Eigen::Vector3d(0.0, 0.0, 1e-6), {}, 16);
  return {M_PI * double(end[0]) / albedo - direct, p.e_down[0] - p.direct_down[0]};
}

// The solve's own diffuse irradiance at q, bilinear between column centres:
// what frames lit the seabed with before.
double column_mean(const solver::SolvedVolume& v, const Eigen::Vector3d& q) {
  const solver::Grid& g = v.grid;
  const double u = std::clamp((q.x() - g.origin.x()) / g.voxel.x() - 0.5, 0.0, g.nx - 1.0);
  const double w = std::clamp((q.y() - g.origin.y()) / g.voxel.y() - 0.5, 0.0, g.ny - 1.0);
  const int i = std::min(static_cast<int>(u), g.nx - 2), j = std::min(static_cast<int>(w), g.ny - 2);
  const double fx = u - i, fy = w - j;
  const auto& e = v.bands[0].seabed_diffuse;
  auto at = [&](int a, int b) { return e[std::size_t(a) + std::size_t(g.nx) * b]; };
  return (1 - fx) * (1 - fy) * at(i, j) + fx * (1 - fy) * at(i + 1, j) + (1 - fx) * fy * at(i, j + 1) +
         fx * fy * at(i + 1, j + 1);
}

solver::SolvedVolume solve_yaml(const std::string& yaml) {
  const scene::SceneDesc s = scene::load_scene_string(yaml);
  return solver::solve(s, solver::resolve_settings(s));
}

}  // namespace

TEST(SeabedFirst, FramesLightTheSeabedAsProbesMeasureIt) {
  // A narrow spot over the seabed in forward-peaked water, on columns a metre
  // wide: its scattered light is sharp at the cone's edge (0.8 m out), which
  // the columns' means spread. At SH order 5 most of each scattering leaves
  // the direct beam, so the seabed's diffuse light is mostly the lamp's first
  // scattering, which frames now compute per point as probes do.
  const std::string yaml = R"(
spectrum: {bands: [500]}
domain: {size: [8, 8, 4], origin: [-4, -4, 0], bottom: seabed}
water: {absorption: 0.05, scattering: 0.3, phase: {type: henyey_greenstein, g: 0.8}}
seabed: {albedo: 0.5}
lights: [{type: spot, position: [0.1, 0.1, 3], direction: [0, 0, -1], inner_deg: 10, outer_deg: 15, power_w: 50}]
solver: {grid: [8, 8, 4], directions: S8, sh_order: 5}
)";
  const solver::SolvedVolume v = solve_yaml(yaml);
  ASSERT_TRUE(v.world_split);
  ASSERT_FALSE(v.bands[0].seabed_first.empty());
  const lightfield::LightField f(v);
  for (const double x : {0.0, 0.4, 0.7, 0.9, 1.2, 1.8, 2.6}) {
    const Diffuse d = seabed_diffuse(f, {0.1 + x, 0.1, 0.0}, 0.5);
    ASSERT_GT(d.probe, 0.0) << "at " << x << " m";
    const double columns = column_mean(v, {0.1 + x, 0.1, 0.0});
    // 8 %: the higher orders still come from the columns (and the probe's own
    // quadrature); the columns alone were 0.45 to 1.5 times the probe here.
    EXPECT_NEAR(d.frame / d.probe, 1.0, 0.08) << "at " << x << " m from the spot's axis: frame " << d.frame
                                              << ", probe " << d.probe << ", columns " << columns;
  }
}

TEST(SeabedFirst, ACablesShadowHidesTheLampsGlowAsProbesMeasureIt) {
  // A point lamp 1 m to one side of a cable, in water that scatters little
  // (albedo 0.09: the seabed's diffuse light is almost all the lamp's first
  // scattering). Where the cable shades the seabed from the lamp it also hides
  // the glow around the lamp, where most of that light comes from; on its lit
  // side it hides little. Probes march each direction of a set pointed at the
  // lamp, blocked by the cable: the frame must agree. (Taken as isotropic, as
  // for daylight, the frame was 1.7-3.7 times the probe in the shadow.)
  const std::string yaml = R"(
spectrum: {bands: [500]}
domain: {size: [4, 4, 2], origin: [-2, -2, 0], bottom: seabed}
water: {absorption: 1.0, scattering: 0.1, phase: {type: henyey_greenstein, g: 0.3}}
seabed: {albedo: 0.5}
objects:
  - {type: cable, points: [[-2, 0, 0.05], [2, 0, 0.05]], radius: 0.05, albedo: 0.05}
lights: [{type: point, position: [0.1, 1.0, 0.8], power_w: 50}]
solver: {grid: [16, 16, 8], directions: S8, sh_order: 3}
)";
  const lightfield::LightField f(solve_yaml(yaml));
  for (const double y : {-0.08, -0.11, -0.14, -0.3, 0.1, 0.2}) {
    const Diffuse d = seabed_diffuse(f, {0.3, y, 0.0}, 0.5);
    // 10 %: the frame draws 32 rays toward the lamp's glow from a table of
    // its spread (no attenuation across the cable's own shadow in the water),
    // the probe its own quadrature.
    EXPECT_NEAR(d.frame / d.probe, 1.0, 0.1) << "at y = " << y << ": frame " << d.frame << ", probe " << d.probe;
  }
}
