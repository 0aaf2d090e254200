// The DOM solver against the Monte Carlo reference on seven small scenes that
// span clear to turbid water, isotropic to Petzold phase functions, point and
// spot lamps and the sun, open and periodic sides. Quantity: scalar
// irradiance E_0 (direct beams included) at two points per scene.
//
// Tolerance = 4 reference standard errors + the discretisation error the DOM
// settings predict: twice the change when the grid is halved and the
// quadrature refined (for a method converging at first order, the error of
// the coarse solve is about twice the coarse-to-fine change), + 1 % for what
// the refinement does not see (the probe's own 16 x 32 directions, float
// sources). The larger versions are in bench/tradeoff.
#include <gtest/gtest.h>

#include <cmath>

#include "murk/core/lightfield/light_field.h"
#include "murk/core/reference/path_tracer.h"
#include "murk/core/scene/scene_loader.h"
#include "murk/core/solver/solver.h"

using namespace murk;

namespace {

struct Case {
  const char* name;
  const char* yaml;
  Eigen::Vector3d a, b;  // probe points
};

const Case kCases[] = {
    {"clear, isotropic, point lamp, open",
     R"(
domain: {size: [4, 4, 3], origin: [-2, -2, 0]}
spectrum: {bands: [450, 550]}
water: {absorption: 0.08, scattering: 0.05, phase: isotropic}
seabed: {albedo: 0.3}
lights: [{type: point, position: [0, 0, 2.5], power_w: 20}]
solver: {grid: [12, 12, 9], directions: S8, sh_order: 1}
)",
     {0.8, 0.4, 0.6},
     {-1.2, 1.0, 2.0}},
    {"coastal, Petzold, point lamp, open",
     R"(
domain: {size: [4, 4, 3], origin: [-2, -2, 0]}
spectrum: {bands: [450, 550]}
water: {preset: coastal}
seabed: {albedo: sand}
lights: [{type: point, position: [0, 0, 2.5], power_w: 20}]
solver: {grid: [12, 12, 9], directions: S8, sh_order: 5}
)",
     {0.8, 0.4, 0.6},
     {-1.2, 1.0, 2.0}},
    {"turbid, HG 0.8, spot lamp, open",
     R"(
domain: {size: [3, 3, 2], origin: [-1.5, -1.5, 0]}
spectrum: {bands: [450, 550]}
water: {absorption: 0.4, scattering: 1.2, phase: {type: henyey_greenstein, g: 0.8}}
seabed: {albedo: 0.2}
lights: [{type: spot, position: [0, 0, 1.8], direction: [0, 0, -1], inner_deg: 30, outer_deg: 45, power_w: 20}]
solver: {grid: [12, 12, 8], directions: S8, sh_order: 5}
)",
     {0.3, 0.2, 0.5},
     {-0.8, 0.6, 1.2}},
    {"sun and sky through a surface, Jerlov IB, periodic",
     R"(
domain: {size: [4, 4, 4], lateral: periodic, top: water_surface}
spectrum: {bands: [450, 550]}
water: {preset: jerlov_ib}
seabed: {albedo: sand}
lights:
  - {type: sun, zenith_deg: 30, azimuth_deg: 120, irradiance: astm_g173}
  - {type: sky, model: cardioid, radiance: 0.02}
solver: {grid: [4, 4, 16], directions: S8, sh_order: 5}
)",
     {1.0, 1.0, 0.5},
     {3.0, 2.0, 3.0}},
    {"clear ocean, Petzold, spot lamp on the vehicle, open",
     R"(
domain: {size: [4, 4, 3], origin: [-2, -2, 0]}
spectrum: {bands: [450, 550]}
water: {preset: clear_ocean}
seabed: {albedo: sand}
vehicle: {position: [0, 0, 2], yaw_deg: 30}
lights: [{type: spot, mount: vehicle, offset: [0.4, 0.3, -0.1], aim: [0.3, 0, -1], inner_deg: 25, outer_deg: 40, power_w: 20}]
solver: {grid: [12, 12, 9], directions: S8, sh_order: 5}
)",
     {0.6, 0.3, 0.3},
     {-1.0, 1.0, 1.0}},
    {"point lamp in a periodic slab, HG 0.6",
     R"(
domain: {size: [3, 3, 3], origin: [-1.5, -1.5, 0], lateral: periodic}
spectrum: {bands: [450, 550]}
water: {absorption: 0.25, scattering: 0.35, phase: {type: henyey_greenstein, g: 0.6}}
seabed: {albedo: 0.3}
lights: [{type: point, position: [0, 0, 2.5], power_w: 20}]
solver: {grid: [9, 9, 9], directions: S8, sh_order: 5}
)",
     {1.4, 1.4, 1.0},
     {-1.2, 1.0, 2.0}},
    {"layers and a plume, Fournier-Forand, point lamp, open",
     R"(
domain: {size: [4, 4, 3], origin: [-2, -2, 0]}
spectrum: {bands: [450, 550]}
water:
  bio_optical: {chlorophyll: 1.0, minerals: 0.5, particle_phase: {type: fournier_forand, backscatter_fraction: 0.0183}}
  layers: [{z_min: 0, z_max: 1, water: {preset: jerlov_5c}}]
  plume: {shape: ellipsoid, profile: gaussian, center: [0.5, 0, 0.3], radii: [1.0, 0.8, 0.4], concentration: 5}
seabed: {albedo: mud}
lights: [{type: point, position: [0, 0, 2.5], power_w: 20}]
solver: {grid: [12, 12, 9], directions: S8, sh_order: 5}
)",
     {0.8, 0.4, 0.6},
     {-1.2, 1.0, 2.0}},
};

double scalar_irradiance(const lightfield::LightField& f, const Eigen::Vector3d& p, int band) {
  return f.probe(p, {}, 16).e_scalar[static_cast<std::size_t>(band)];
}

}  // namespace

class DomValidation : public testing::TestWithParam<int> {};

TEST_P(DomValidation,
       AgreesWithTheReferenceWithinItsStandardErrorAndThePredictedDiscretisationError) {
  {
    const Case& c = kCases[GetParam()];
    const auto s = scene::load_scene_string(c.yaml);
    solver::SolverSettings coarse = solver::resolve_settings(s);
    coarse.tolerance = 1e-5;
    solver::SolverSettings fine = coarse;
    for (int& n : fine.grid) n *= 2;
    fine.sn_order = coarse.sn_order + 4;
    const lightfield::LightField v(solver::solve(s, coarse)), vf(solver::solve(s, fine));
    reference::ReferenceOptions o;
    o.paths = 100000;
    for (const Eigen::Vector3d& p : {c.a, c.b}) {
      const auto mc = reference::reference_probe(s, p, {}, o);
      for (int k = 0; k < 2; ++k) {
        const double dom = scalar_irradiance(v, p, k), dom_fine = scalar_irradiance(vf, p, k);
        const double ref = mc.e_scalar.mean[std::size_t(k)],
                     se = mc.e_scalar.stderr_[std::size_t(k)];
        const double predicted = 2.0 * std::abs(dom - dom_fine) + 0.01 * ref;
        EXPECT_NEAR(dom, ref, 4.0 * se + predicted)
            << c.name << " at " << p.transpose() << " band " << k << ": DOM " << dom
            << ", reference " << ref << " +- " << se << ", predicted discretisation error "
            << predicted;
        EXPECT_GT(se, 0.0) << c.name;
        std::printf(
            "  %-55s (%4.1f,%4.1f,%4.1f) band %d: DOM/ref - 1 = %+6.3f  (ref se %.3f, predicted "
            "%.3f)\n",
            c.name, p.x(), p.y(), p.z(), k, dom / ref - 1.0, se / ref, predicted / ref);
        std::fflush(stdout);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(SevenScenes, DomValidation, testing::Range(0, 7));
