#include "murk/core/solver/solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "murk/core/lightfield/light_field.h"
#include "murk/core/optics/interface.h"
#include "murk/core/scene/scene_loader.h"
#include "murk/core/solver/volume_file.h"

using namespace murk;
using solver::SolvedVolume;

namespace {

SolvedVolume solve_yaml(const std::string& yaml, double tolerance = 1e-7,
                        solver::Acceleration accel = solver::Acceleration::automatic,
                        bool split_world_lamps = true) {
  const scene::SceneDesc s = scene::load_scene_string(yaml, "test.yaml");
  solver::SolverSettings st = solver::resolve_settings(s);
  st.tolerance = tolerance;
  st.acceleration = accel;
  st.threads = 2;
  st.split_world_lamps = split_world_lamps;
  return solver::solve(s, st);
}

void expect_balanced(const SolvedVolume& v, double tol, const std::string& what) {
  for (const auto& b : v.report.bands) {
    if (b.skipped) continue;
    EXPECT_LT(std::abs(b.balance_error()), tol)
        << what << " band " << b.nm << ": emitted " << b.emitted << " absorbed " << b.absorbed_water
        << " surfaces " << b.absorbed_surfaces << " escaped " << b.escaped;
    EXPECT_TRUE(std::isfinite(b.emitted) && std::isfinite(b.absorbed_water) &&
                std::isfinite(b.escaped))
        << what;
  }
}

// Chandrasekhar's H function for isotropic scattering of albedo w, by the usual
// fixed-point iteration on a Gauss-Legendre grid on [0, 1].
double chandrasekhar_h(double w, double mu) {
  const int n = 200;
  std::vector<double> x, wt;
  optics::gauss_legendre(n, x, wt);
  for (int i = 0; i < n; ++i) {
    x[i] = 0.5 * (x[i] + 1.0);
    wt[i] *= 0.5;
  }
  std::vector<double> h(n, 1.0);
  auto h_at = [&](double m) {
    double s = 0.0;
    for (int j = 0; j < n; ++j) s += wt[j] * x[j] * h[j] / (m + x[j]);
    // The stable form: 1/H(mu) = sqrt(1 - w) + (w/2) int_0^1 x H(x) / (mu + x) dx.
    return 1.0 / (std::sqrt(1.0 - w) + 0.5 * w * s);
  };
  for (int it = 0; it < 500; ++it) {
    std::vector<double> next(n);
    for (int i = 0; i < n; ++i) next[i] = h_at(x[i]);
    h = next;
  }
  return h_at(mu);
}

const char* kAbsorbingBox = R"(
domain: {size: [6, 6, 6], origin: [-3, -3, 0], bottom: open}
water: {absorption: 0.3, scattering: 0.0, phase: isotropic}
lights: [{type: point, position: [0.1, -0.2, 3.05], power_w: 100, spectrum: [[380, 1], [780, 1]]}]
solver: {grid: 12, directions: S4, sh_order: 1}
)";

}  // namespace

TEST(Solver, BeerLambertFromAPointLight) {
  const SolvedVolume v = solve_yaml(kAbsorbingBox);
  const lightfield::LightField field(v);
  const Eigen::Vector3d lamp(0.1, -0.2, 3.05);
  const auto& desc = std::get<scene::LampDesc>(v.scene.lights[0].light);
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(1.3, 0.4, 1.1), Eigen::Vector3d(-2.5, 2.2, 5.7),
                                   Eigen::Vector3d(0.1, -0.2, 0.2)}) {
    const double r = (p - lamp).norm();
    const auto probe = field.probe(p, {}, 4);
    for (int k = 0; k < field.bands(); ++k) {
      const double exact = desc.intensity_w_sr[k] * std::exp(-0.3 * r) / (r * r);
      EXPECT_NEAR(probe.direct_scalar[k] / exact, 1.0, 1e-5)
          << "at " << p.transpose() << " band " << k;
      EXPECT_NEAR(probe.e_scalar[k], probe.direct_scalar[k], 1e-12)
          << "no scattering, no diffuse light";
    }
  }
  expect_balanced(v, 1e-9, "absorbing box");
  // Nothing scatters: every watt is absorbed or leaves.
  for (const auto& b : v.report.bands) EXPECT_EQ(b.method, "single scattering");
}

TEST(Solver, BeerLambertFromAPointLightAndItsCopiesInAPeriodicSlab) {
  // A lamp in a 3 m periodic slab is an infinite lattice of lamps 3 m apart:
  // the direct light at a point is the sum over every copy (here summed by
  // brute force far beyond where it matters).
  const SolvedVolume v = solve_yaml(R"(
domain: {size: [3, 3, 3], origin: [-1.5, -1.5, 0], lateral: periodic, bottom: open}
water: {absorption: 0.3, scattering: 0.0, phase: isotropic}
lights: [{type: point, position: [0.1, -0.2, 2.5], power_w: 100, spectrum: [[380, 1], [780, 1]]}]
spectrum: {bands: [450, 550]}
solver: {grid: [6, 6, 6], directions: S4, sh_order: 1}
)");
  const lightfield::LightField field(v);
  const Eigen::Vector3d lamp(0.1, -0.2, 2.5);
  const auto& desc = std::get<scene::LampDesc>(v.scene.lights[0].light);
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(1.3, 0.4, 1.1), Eigen::Vector3d(-1.4, 1.45, 0.2)}) {
    double lattice = 0.0;
    for (int i = -80; i <= 80; ++i)
      for (int j = -80; j <= 80; ++j) {
        const double r = (p - lamp - Eigen::Vector3d(3.0 * i, 3.0 * j, 0.0)).norm();
        lattice += std::exp(-0.3 * r) / (r * r);
      }
    const auto probe = field.probe(p, {}, 4);
    for (int k = 0; k < field.bands(); ++k) {
      const double exact = desc.intensity_w_sr[k] * lattice;
      // The light field sums copies out to kFrameLampImageDepth (7) optical
      // depths; in this small absorbing slab the rest add 2-4e-4.
      EXPECT_NEAR(probe.direct_scalar[k] / exact, 1.0, 6e-4)
          << "at " << p.transpose() << " band " << k;
      EXPECT_NEAR(probe.e_scalar[k], probe.direct_scalar[k], 1e-12)
          << "no scattering, no diffuse light";
    }
  }
  expect_balanced(v, 1e-9, "periodic absorbing slab");
}

TEST(Solver, PeriodicSlabMatchesAnOpenSlabFilledWithTheLampsCopies) {
  // The same scattering water twice: a 2 m periodic slab with one lamp, and an
  // open 10 m slab with the lamp's 5 x 5 copies. In the middle 2 m the two
  // differ by the copies further out and the light lost through the open
  // sides (both below 1 % here) and by their discretisations (the periodic
  // solve carries the copies' light across its sides, the open one inside).
  // Twice: with the lamps' first scattering in the solve, and left to the
  // veil, which in the periodic slab then integrates the copies within 2
  // cells (veil_cells), the open slab's 25 lamps.
  const std::string water = R"(
water: {absorption: 0.6, scattering: 0.9, phase: {type: henyey_greenstein, g: 0.6}}
seabed: {albedo: 0.3}
spectrum: {bands: [500]}
)";
  std::string copies = "lights:\n";
  for (int i = -2; i <= 2; ++i)
    for (int j = -2; j <= 2; ++j)
      copies += "  - {type: point, position: [" + std::to_string(2 * i) + ", " +
                std::to_string(2 * j) + ", 1.6], power_w: 20}\n";
  for (const bool veil : {false, true}) {
    const SolvedVolume periodic = solve_yaml(water + R"(
domain: {size: [2, 2, 2], origin: [-1, -1, 0], lateral: periodic}
lights: [{type: point, position: [0, 0, 1.6], power_w: 20}]
solver: {grid: [6, 6, 6], directions: S8, sh_order: 3, veil_cells: 2}
)",
                                             1e-6, solver::Acceleration::automatic, veil);
    const SolvedVolume open = solve_yaml(water + copies + R"(
domain: {size: [10, 10, 2], origin: [-5, -5, 0]}
solver: {grid: [30, 30, 6], directions: S8, sh_order: 3}
)",
                                         1e-6, solver::Acceleration::automatic, veil);
    ASSERT_EQ(periodic.world_split, veil);
    ASSERT_EQ(periodic.veil_cells, veil ? 2 : 0);
    const lightfield::LightField fp(periodic), fo(open);
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.5, 0.3, 0.4), Eigen::Vector3d(-0.8, 0.9, 1.2),
                                     Eigen::Vector3d(0.95, -0.95, 1.9)}) {
      const auto a = fp.probe(p, {}, 8), b = fo.probe(p, {}, 8);
      EXPECT_NEAR(a.direct_scalar[0] / b.direct_scalar[0], 1.0, 0.01)
          << "direct at " << p.transpose();
      EXPECT_NEAR(a.e_scalar[0] / b.e_scalar[0], 1.0, 0.02)
          << (veil ? "veiled" : "in the solve") << ": E_0 at " << p.transpose() << ": periodic "
          << a.e_scalar[0] << ", open with copies " << b.e_scalar[0];
    }
  }
}

TEST(Solver, SunlightOnAnObjectsPeriodicCopiesStaysWhereItHit) {
  // A cable along x across a periodic box, under a slanted sun: nothing
  // varies along x, so neither may the light. The sun's rays cross the sides
  // before they reach the seabed, and so hit the cable's copies outside the
  // box; what the cable reflects belongs to the box's own voxel there. (It
  // went to the voxel nearest the copy, an edge column, which then held up to
  // 4.6 times the light of the others.)
  const SolvedVolume v = solve_yaml(R"(
spectrum: {bands: [500]}
domain: {size: [3, 3, 12], lateral: periodic, top: water_surface, bottom: seabed}
water: {absorption: 0.09, scattering: 0.05, phase: {type: henyey_greenstein, g: 0.5}}
seabed: {albedo: 0.1}
objects:
  - {type: cable, points: [[0, 1.5, 0.05], [3, 1.5, 0.05]], radius: 0.05, albedo: 0.5}
lights: [{type: sun, zenith_deg: 25, azimuth_deg: 30, irradiance: 1.5}]
solver: {grid: [12, 12, 24], directions: S8, sh_order: 1}
)",
                                    1e-6);
  const lightfield::LightField f(v);
  // Rows away from the cable, whose contact shadow frames sample.
  for (const double y : {0.1, 0.5, 2.5, 2.9}) {
    std::vector<double> along_x;
    for (const double x : {0.1, 0.8, 1.5, 2.2, 2.9})
      along_x.push_back(f.radiance({x, y, 6.0}, {0.0, 0.0, -1.0})[0]);
    for (const double l : along_x)
      // 1e-3: the sweeps' tolerance and float sums; the bug was a factor of 3.
      EXPECT_NEAR(l / along_x[2], 1.0, 1e-3) << "looking down at y = " << y;
  }
}

TEST(Solver, StoredLightLeavesOutWhatObjectsReflect) {
  // Frames draw an object's reflected light on its surface, so the stored
  // sources, which frames march through, must not hold it again as a glow in
  // the voxels before the object. In nearly clear water, a ray straight down
  // past a white cable's side gathers almost nothing more than past a black
  // one: only what the water scatters of the white one's light.
  struct Seen { double beside, cable; };
  auto seen = [](double albedo) {
    const SolvedVolume v = solve_yaml(R"(
spectrum: {bands: [500]}
domain: {size: [2, 2, 4], lateral: periodic, bottom: seabed}
water: {absorption: 0.1, scattering: 0.002}
seabed: {albedo: 0.1}
objects:
  - {type: cable, points: [[0, 1, 0.3], [2, 1, 0.3]], radius: 0.08, albedo: )" +
                                      std::to_string(albedo) + R"(}
lights: [{type: sun, zenith_deg: 0, irradiance: 1.5}]
solver: {grid: [8, 8, 16], directions: S8, sh_order: 1}
)",
                                      1e-6);
    const lightfield::LightField f(v);
    const Eigen::Vector3d p(1.0, 1.12, 3.0), d(0.0, 0.0, -1.0);
    std::vector<float> l(std::size_t(f.band_stride()), 0.0f);
    f.add_stored_light(p, d, f.trace(p, d).t, l);
    return Seen{double(l[0]), f.radiance({1.0, 1.0, 3.0}, d)[0]};
  };
  const Seen black = seen(0.0), white = seen(1.0);
  // The water scatters 1e-5 of the cable's radiance into the ray; the glow
  // was 6 % of it.
  EXPECT_LT(white.beside - black.beside, 1e-3 * white.cable)
      << "beside the cable: black " << black.beside << ", white " << white.beside
      << "; the white cable's radiance " << white.cable;
}

TEST(Solver, BeerLambertForACollimatedBeamThroughTheSurface) {
  for (const char* top : {"open", "water_surface"}) {
    const std::string yaml = std::string(R"(
domain: {size: [4, 4, 10], lateral: periodic, top: )") +
                             top + R"(, bottom: open}
water: {absorption: [[380, 0.05], [780, 0.5]], scattering: 0.0, phase: isotropic}
lights: [{type: sun, zenith_deg: 50, azimuth_deg: 30, irradiance: 1.0}]
solver: {grid: [4, 4, 10], directions: S4, sh_order: 1}
)";
    const SolvedVolume v = solve_yaml(yaml);
    const lightfield::LightField field(v);
    const bool surface = std::string(top) == "water_surface";
    const double th = 50.0 * M_PI / 180;
    const double cos_w = surface ? std::sqrt(1 - std::pow(std::sin(th) / 1.34, 2)) : std::cos(th);
    const double t = surface ? 1.0 - optics::fresnel_reflectance(std::cos(th), 1.0, 1.34) : 1.0;
    for (double z : {9.5, 5.0, 0.3}) {
      const auto probe = field.probe(Eigen::Vector3d(1.7, 2.2, z), {}, 4);
      for (int k = 0; k < field.bands(); ++k) {
        const double a = v.bands[k].medium.sigma_a[0];
        const double e0 =
            1.0 * v.scene.wavelengths.width(k);  // W/m^2 in the band, normal to the beam
        const double exact = e0 * std::cos(th) * t * std::exp(-a * (10.0 - z) / cos_w);
        EXPECT_NEAR(probe.direct_down[k] / exact, 1.0, 1e-5) << top << " z=" << z << " band " << k;
      }
    }
    expect_balanced(v, 1e-9, top);
  }
}

TEST(Solver, EnergyBalanceOnEveryExampleScene) {
  for (const auto& entry : std::filesystem::directory_iterator(MURK_SOURCE_DIR "/scenes")) {
    if (entry.path().extension() != ".yaml") continue;
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    scene::SceneDesc s = scene::load_scene_string(text.str(), entry.path().string());
    solver::SolverSettings st = solver::resolve_settings(s);
    // Small grids keep the test fast; the balance does not depend on resolution.
    for (int& n : st.grid) n = std::min(n, 12);
    st.tolerance = 1e-7;
    st.threads = 2;
    const SolvedVolume v = solver::solve(s, st);
    expect_balanced(v, 1e-4, entry.path().filename().string());
  }
}

TEST(Solver, SemiInfiniteIsotropicSlabMatchesChandrasekhar) {
  // Plane albedo of a semi-infinite isotropically scattering medium under a
  // normal collimated beam: A = 1 - H(1) sqrt(1 - w) (Chandrasekhar 1960).
  const double w = 0.9;
  const double expected = 1.0 - chandrasekhar_h(w, 1.0) * std::sqrt(1.0 - w);
  std::vector<double> errors;
  for (int nz : {60, 120, 240}) {
    std::ostringstream yaml;
    // Wide cells: the lateral faces carry (almost) nothing, as in a plane-parallel slab.
    yaml << "domain: {size: [1000, 1000, 40], lateral: periodic, bottom: open}\n"
         << "water: {absorption: " << 1.0 - w << ", scattering: " << w << ", phase: isotropic}\n"
         << "lights: [{type: sun, zenith_deg: 0, irradiance: 1.0}]\n"
         << "spectrum: {bands: [500]}\n"
         << "solver: {grid: [1, 1, " << nz
         << "], directions: {polar: 32, azimuthal: 4}, sh_order: 1, delta_m: false}\n";
    const SolvedVolume v = solve_yaml(yaml.str(), 1e-8);
    const auto& b = v.report.bands[0];
    const double reflected =
        b.escaped / b.emitted;  // 40 optical depths: nothing leaves through the bottom
    errors.push_back(std::abs(reflected - expected));
    EXPECT_NEAR(reflected, expected, 0.01) << "nz=" << nz << " H(1)=" << chandrasekhar_h(w, 1.0);
    std::printf("semi-infinite slab, w=%.2f, %d layers: plane albedo %.6f, Chandrasekhar %.6f\n", w,
                nz, reflected, expected);
  }
  // Refining the layers shrinks the error (the step scheme is first order).
  EXPECT_LT(errors[1], errors[0]);
  EXPECT_LT(errors[2], errors[1]);
}

TEST(Solver, QuadratureRefinementConvergesToChandrasekhar) {
  const double w = 0.9;
  const double expected = 1.0 - chandrasekhar_h(w, 1.0) * std::sqrt(1.0 - w);
  std::vector<double> errors;
  for (int polar : {2, 4, 8}) {
    std::ostringstream yaml;
    yaml << "domain: {size: [1000, 1000, 40], lateral: periodic, bottom: open}\n"
         << "water: {absorption: " << 1.0 - w << ", scattering: " << w << ", phase: isotropic}\n"
         << "lights: [{type: sun, zenith_deg: 0, irradiance: 1.0}]\n"
         << "spectrum: {bands: [500]}\n"
         << "solver: {grid: [1, 1, 400], directions: {polar: " << polar
         << ", azimuthal: 4}, sh_order: 1}\n";
    const SolvedVolume v = solve_yaml(yaml.str(), 1e-8);
    const auto& b = v.report.bands[0];
    errors.push_back(std::abs(b.escaped / b.emitted - expected));
    std::printf("semi-infinite slab, %d polar nodes: error %.2e\n", polar, errors.back());
  }
  EXPECT_LT(errors[1], errors[0]);
  EXPECT_LT(errors[2], errors[1]);
}

TEST(Solver, ClipsAnOpenDomainToWhereLightReaches) {
  const std::string yaml = R"(
domain: {size: [120, 120, 6], origin: [-60, -60, 0]}
water: {preset: jerlov_9c}
lights: [{type: point, position: [0, 0, 5], power_w: 100}]
spectrum: {bands: [450, 550]}
solver: {grid: [60, 60, 4], directions: S4, sh_order: 3}
)";
  const scene::SceneDesc s = scene::load_scene_string(yaml, "wide.yaml");
  solver::SolverSettings st = solver::resolve_settings(s);
  st.tolerance = 1e-7;
  const SolvedVolume clipped = solver::solve(s, st);
  st.plan = false;
  const SolvedVolume full = solver::solve(s, st);
  EXPECT_LT(clipped.grid.count() * 2, full.grid.count());
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& a = clipped.report.bands[k];
    const auto& b = full.report.bands[k];
    EXPECT_NEAR(a.absorbed_water / a.emitted, b.absorbed_water / b.emitted, 1e-4) << "band " << k;
    EXPECT_NEAR(a.absorbed_surfaces / a.emitted, b.absorbed_surfaces / b.emitted, 1e-4)
        << "band " << k;
  }
  expect_balanced(clipped, 1e-5, "clipped");
}

TEST(Solver, AccelerationCutsTheOrdersAtHighAlbedo) {
  const char* slab = R"(
domain: {size: [1, 1, 20], lateral: periodic, bottom: open}
water: {absorption: 0.01, scattering: 0.99, phase: {type: henyey_greenstein, g: 0.5}}
lights: [{type: sun, zenith_deg: 20, irradiance: 1.0}]
spectrum: {bands: [500]}
solver: {grid: [1, 1, 40], directions: S8, sh_order: 3, max_orders: 5000}
)";
  const SolvedVolume plain = solve_yaml(slab, 1e-4, solver::Acceleration::none);
  const SolvedVolume fast = solve_yaml(slab, 1e-4, solver::Acceleration::gmres);
  const auto& p = plain.report.bands[0];
  const auto& f = fast.report.bands[0];
  EXPECT_TRUE(p.converged);
  EXPECT_TRUE(f.converged);
  EXPECT_LT(f.sweeps * 5, p.sweeps) << "gmres " << f.sweeps << " vs source iteration " << p.sweeps;
  EXPECT_NEAR(f.escaped / f.emitted, p.escaped / p.emitted, 2e-3);
  expect_balanced(fast, 2e-4, "albedo 0.99 slab, gmres");
}

TEST(Solver, PeriodicSidesConvergeAtTheWatersRate) {
  // Albedo 0.17 between periodic sides: each sweep scatters or hands over the
  // light once, so the changes fall fast. Plain diamond difference hands an
  // error on a grazing axis on with weight near -1, undamped, and took 45 times
  // the sweeps here (voxel_closure.h).
  const SolvedVolume v = solve_yaml(R"(
domain: {size: [13.2, 19.5, 6.3], lateral: periodic, bottom: seabed}
water: {absorption: 0.166, scattering: 0.0336, phase: {type: henyey_greenstein, g: 0.8}}
seabed: {albedo: 0.2}
lights: [{type: point, position: [6, 9, 3.5], power_w: 100}]
spectrum: {bands: [500]}
solver: {grid: [11, 16, 5], directions: S4, sh_order: 3, max_orders: 1000}
)",
                                    1e-4, solver::Acceleration::none);
  const auto& b = v.report.bands[0];
  EXPECT_TRUE(b.converged);
  EXPECT_LE(b.sweeps, 20) << "measured 8 with the positive closure, 358 with plain diamond difference";
  expect_balanced(v, 1e-4, "periodic, albedo 0.17");
}

TEST(Solver, SourceIterationStopsAtSinglePrecisionsFloor) {
  // Clear water between periodic sides converges slowly, and a tolerance of
  // 1e-9 is below what single precision resolves: the iteration stops when the
  // changes stop falling, says it did not converge, and keeps the balance.
  const SolvedVolume v = solve_yaml(R"(
domain: {size: [8, 2, 8], lateral: periodic, bottom: seabed}
water: {absorption: 0.02, scattering: 0.04, phase: {type: henyey_greenstein, g: 0.1}}
seabed: {albedo: 0.1}
lights: [{type: point, position: [4, 1.4, 4], power_w: 100}]
spectrum: {bands: [500]}
solver: {grid: [16, 4, 16], directions: S8, sh_order: 1, max_orders: 3000}
)",
                                    1e-9, solver::Acceleration::none);
  const auto& b = v.report.bands[0];
  EXPECT_FALSE(b.converged) << "1e-9 is below single precision's floor";
  EXPECT_LT(b.sweeps, 1000) << "the floor was found (" << b.sweeps << " sweeps)";
  ASSERT_FALSE(b.residuals.empty());
  EXPECT_TRUE(std::isfinite(b.residuals.back()));
  EXPECT_LT(b.residuals.back(), 1e-4) << "the state is as converged as float allows";
  expect_balanced(v, 1e-4, "clear periodic water");
}

TEST(Solver, ExtremesStayFinite) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"albedo 1 - 1e-6",
       "water: {absorption: 1e-6, scattering: 0.999999, phase: isotropic}\n"
       "solver: {grid: 6, directions: S4, sh_order: 1, max_orders: 3000}\n"},
      {"albedo 0",
       "water: {absorption: 0.5, scattering: 0, phase: isotropic}\nsolver: {grid: 6, directions: "
       "S4}\n"},
      {"g 0.99",
       "water: {absorption: 0.1, scattering: 0.5, phase: {type: henyey_greenstein, g: 0.99}}\n"
       "solver: {grid: 6, directions: S8}\n"},
      {"petzold",
       "water: {absorption: 0.1, scattering: 0.5, phase: petzold}\nsolver: {grid: 6, directions: "
       "S8}\n"},
      {"voxel tau 1e-9",
       "water: {absorption: 1e-9, scattering: 1e-9, phase: isotropic}\nsolver: {grid: 6, "
       "directions: S4}\n"},
      {"voxel tau 1e4",
       "water: {absorption: 5000, scattering: 5000, phase: isotropic}\nsolver: {grid: 4, "
       "directions: S4}\n"},
      {"1x1x1 grid", "water: {preset: coastal}\nsolver: {grid: 1, directions: S4}\n"},
      {"flat grid", "water: {preset: coastal}\nsolver: {grid: [16, 16, 1], directions: S4}\n"},
      {"band without scattering",
       "spectrum: {bands: [450, 550]}\nwater: {absorption: 0.1, scattering: [0.3, 0], phase: "
       "isotropic}\n"
       "solver: {grid: 6, directions: S4}\n"},
  };
  for (const auto& [what, body] : cases) {
    for (const char* light :
         {"lights: [{type: point, position: [1, 1, 1], power_w: 50}]\n",          // a voxel corner
          "lights: [{type: point, position: [0, 1.3, 1.1], power_w: 50}]\n",      // on the boundary
          "lights: [{type: point, position: [0.7, 0.9, 1.2], power_w: 0}]\n"}) {  // no power
      const std::string yaml = "domain: {size: [3, 3, 3]}\nseabed: {albedo: 1.0}\n" + body + light;
      SCOPED_TRACE(what + std::string(" / ") + light);
      const SolvedVolume v = solve_yaml(yaml, 1e-6);
      expect_balanced(v, 1e-4, what);
      const lightfield::LightField field(v);
      const auto probe = field.probe(Eigen::Vector3d(1.5, 1.5, 0.5), {Eigen::Vector3d(0, 0, 1)}, 4);
      for (int k = 0; k < field.bands(); ++k) {
        EXPECT_TRUE(std::isfinite(probe.e_scalar[k]));
        EXPECT_GE(probe.e_scalar[k], 0.0);
        EXPECT_GE(probe.radiance[0][k], 0.0);
      }
    }
  }
}

TEST(Solver, ThickPeriodicSlab) {
  // Optical thickness 30, albedo 0.8, lit from above: almost nothing reaches the bottom.
  const SolvedVolume v = solve_yaml(R"(
domain: {size: [2, 2, 30], lateral: periodic, bottom: open}
water: {absorption: 0.2, scattering: 0.8, phase: {type: henyey_greenstein, g: 0.8}}
lights: [{type: sun, zenith_deg: 30, irradiance: 1.0}]
spectrum: {bands: [500]}
solver: {grid: [2, 2, 60], directions: S8, sh_order: 5}
)",
                                    1e-6);
  expect_balanced(v, 1e-4, "thick slab");
  const lightfield::LightField field(v);
  const auto deep = field.probe(Eigen::Vector3d(1, 1, 0.2), {}, 8);
  const auto top = field.probe(Eigen::Vector3d(1, 1, 29.8), {}, 8);
  EXPECT_LT(deep.e_down[0], 1e-4 * top.e_down[0]);
  EXPECT_GE(deep.e_down[0], 0.0);
}

TEST(VolumeFile, RoundTripsAndRejectsCorruption) {
  const SolvedVolume v = solve_yaml(kAbsorbingBox);
  const std::string path = testing::TempDir() + "/murk_roundtrip.murkvol";
  solver::write_volume(v, path);
  const SolvedVolume r = solver::read_volume(path);
  ASSERT_EQ(r.bands.size(), v.bands.size());
  EXPECT_EQ(r.bands[3].source, v.bands[3].source);
  EXPECT_EQ(r.bands[3].seabed_direct, v.bands[3].seabed_direct);
  EXPECT_EQ(r.report.text(), v.report.text());
  EXPECT_EQ(r.grid.nx, v.grid.nx);
  // Flip one payload byte: the checksum catches it.
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(200);
    char c;
    f.read(&c, 1);
    f.seekp(200);
    c = static_cast<char>(c ^ 0x5a);
    f.write(&c, 1);
  }
  EXPECT_THROW(solver::read_volume(path), std::runtime_error);
  // A truncated file is rejected too.
  std::filesystem::resize_file(path, 100);
  EXPECT_THROW(solver::read_volume(path), std::runtime_error);
}

TEST(Solver, CancellationStopsTheSolve) {
  const scene::SceneDesc s = scene::load_scene_file(MURK_SOURCE_DIR "/scenes/paper_coastal.yaml");
  solver::SolverSettings st = solver::resolve_settings(s);
  std::atomic<bool> cancel{true};
  solver::SolveControl control;
  control.cancel = &cancel;
  EXPECT_THROW(solver::solve(s, st, control), solver::SolveCancelled);
}

TEST(Solver, ResultsDoNotDependOnTheThreadCount) {
  // One band, so two threads share its ordinates.
  const std::string yaml = R"(
domain: {size: [6, 6, 4], origin: [-3, -3, 0]}
spectrum: {bands: [520]}
water: {preset: coastal}
lights: [{type: point, position: [0.2, 0.1, 3.2], power_w: 20}]
solver: {grid: [24, 24, 16], directions: S8, sh_order: 3}
)";
  const scene::SceneDesc s = scene::load_scene_string(yaml);
  solver::SolverSettings st = solver::resolve_settings(s);
  st.threads = 1;
  const SolvedVolume one = solver::solve(s, st);
  st.threads = 2;
  const SolvedVolume two = solver::solve(s, st);
  EXPECT_EQ(one.bands[0].source, two.bands[0].source);
  EXPECT_EQ(one.bands[0].seabed_diffuse, two.bands[0].seabed_diffuse);
  EXPECT_EQ(one.report.bands[0].absorbed_water, two.report.bands[0].absorbed_water);
}
