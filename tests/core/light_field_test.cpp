#include "murk/core/lightfield/light_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "murk/core/optics/water_iop.h"
#include "murk/core/reference/path_tracer.h"
#include "murk/core/scene/scene_loader.h"

using namespace murk;

namespace {
solver::SolvedVolume solve_text(const std::string& yaml, bool split = true) {
  const scene::SceneDesc s = scene::load_scene_string(yaml);
  solver::SolverSettings st = solver::resolve_settings(s);
  st.split_vehicle_lamps = split;
  return solver::solve(s, st);
}

Eigen::Vector3d dir(double x, double y, double z) {
  return Eigen::Vector3d(x, y, z).normalized();
}

// The ratio-of-RMS difference between two sets of band values.
double relative_rms(const std::vector<std::vector<float>>& a,
                    const std::vector<std::vector<float>>& b) {
  double d = 0.0, n = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t k = 0; k < a[i].size(); ++k) {
      d += (double(a[i][k]) - double(b[i][k])) * (double(a[i][k]) - double(b[i][k]));
      n += double(b[i][k]) * double(b[i][k]);
    }
  return std::sqrt(d / n);
}
}  // namespace

TEST(LightField, VeilMatchesTheSingleScatteringIntegral) {
  // Two vehicle lamps (a spot and a point) in Petzold-like coastal water with
  // no seabed: the first scattering along camera rays, against the integral
  // sum over lamps of b p(mu) I F(cone) e^{-K'(s + r)} / r^2 ds by a
  // 200000-step midpoint rule with the phase function evaluated exactly.
  const std::string yaml = R"(
domain: {size: [12, 12, 8], origin: [-6, -6, 0], bottom: open}
water: {preset: coastal}
vehicle: {position: [0.3, -0.2, 4], yaw_deg: 30, pitch_deg: 5}
lights:
  - {type: spot, mount: vehicle, offset: [0.4, 0.3, -0.15], aim: [0.3, -0.1, -1], inner_deg: 25, outer_deg: 40, power_w: 20, spectrum: white_led}
  - {type: point, mount: vehicle, offset: [-0.2, 0, 0.1], power_w: 5}
solver: {grid: [4, 4, 4], directions: S4, sh_order: 1}
)";
  const auto vol = solve_text(yaml);
  ASSERT_TRUE(vol.vehicle_split);
  const lightfield::LightField field(vol);
  const auto& sc = vol.scene;
  const optics::WaterIop iop = optics::make_water_iop(sc.water, sc.wavelengths);
  const Eigen::Vector3d camera =
      sc.vehicle.position + scene::world_from_vehicle(sc.vehicle) * Eigen::Vector3d(0.3, 0, -0.1);
  const Eigen::Vector3d rays[] = {dir(0, 0, -1),   dir(0.4, 0.1, -1), dir(-0.3, 0.6, -1),
                                  dir(1, 0, -0.2), dir(0.2, -1, 0.1), dir(-1, -0.2, 0.3)};
  std::vector<float> out(std::size_t(field.band_stride()));
  for (const auto& d : rays) {
    const lightfield::RayStop stop = field.trace(camera, d);
    ASSERT_GT(stop.t, 0.5);
    std::fill(out.begin(), out.end(), 0.0f);
    field.add_lamp_veil(camera, d, stop.t, out);
    for (int k = 0; k < field.bands(); k += 3) {
      const double kt = vol.bands[k].medium.sigma_t[0];
      double expected = 0.0;
      const int n = 200000;
      const double dt = stop.t / n;
      for (const auto& l : sc.lights) {
        const auto& lamp = std::get<scene::LampDesc>(l.light);
        const Eigen::Vector3d pos = scene::world_position(lamp, sc.vehicle);
        const Eigen::Vector3d axis =
            (scene::world_from_vehicle(sc.vehicle) * lamp.direction).normalized();
        for (int i = 0; i < n; ++i) {
          const double t = (i + 0.5) * dt;
          const Eigen::Vector3d to = camera + t * d - pos;
          const double r = to.norm();
          const double mu = std::clamp(-to.dot(d) / r, -1.0, 1.0);
          expected += lamp.falloff(to.dot(axis) / r) * lamp.intensity_w_sr[k] * iop.sigma_s[k] *
                      iop.phase[k].eval_angle(std::acos(mu)) * std::exp(-kt * (t + r)) / (r * r) *
                      dt;
        }
      }
      ASSERT_GT(expected, 0.0);
      EXPECT_NEAR(double(out[k]) / expected, 1.0, 2e-3) << "band " << k << " ray " << d.transpose();
    }
  }
}

TEST(LightField, SplitVolumesDoNotCountTheFirstScatteringTwice) {
  // A vehicle spot 0.3 m from the camera over a seabed, in isotropically
  // scattering water (which SH order 3 represents exactly, so only the grid
  // separates the two): the in-scattered light along camera rays from a split
  // volume (first scattering exact along each ray, higher orders from the
  // solve) against the same volume solved whole (every order on the grid).
  // Counting the first scattering twice would add its share, ~60 %, at every
  // resolution. The difference is instead the grid's error in the first order
  // near the lamp, where it falls off as 1/r^2 inside a voxel or two: measured
  // 60, 35, 16, 15 and 8 % on 8, 12, 16, 24 and 32 voxels across.
  auto scene = [](int n) {
    return "domain: {size: [4, 4, 3], origin: [-2, -2, 0], lateral: periodic}\n"
           "spectrum: {bands: [450, 550]}\n"
           "water: {absorption: 0.15, scattering: 0.4, phase: isotropic}\n"
           "seabed: {albedo: 0.3}\n"
           "vehicle: {position: [0.1, 0.05, 1.6]}\n"
           "lights: [{type: spot, mount: vehicle, offset: [0.3, 0, -0.1], aim: [0.2, 0, -1], "
           "inner_deg: 30, "
           "outer_deg: 45, intensity_w_sr: 5}]\n"
           "solver: {grid: [" +
           std::to_string(n) + ", " + std::to_string(n) + ", " + std::to_string(n * 3 / 4) +
           "], directions: S6, sh_order: 3, tolerance: 1e-5}\n";
  };
  auto difference = [&](int n, double& first_share) {
    const std::string yaml = scene(n);
    const lightfield::LightField split(solve_text(yaml, true)), whole(solve_text(yaml, false));
    const Eigen::Vector3d camera(0.1, 0.05, 1.5);
    std::vector<std::vector<float>> a, b;
    double ss = 0.0, all = 0.0;
    for (int i = -3; i <= 3; ++i)
      for (int j = -3; j <= 3; ++j) {
        const Eigen::Vector3d d = dir(0.15 * i, 0.15 * j, -1);
        const double t = split.trace(camera, d).t;
        std::vector<float> x(std::size_t(split.band_stride())), y = x, v = x;
        split.in_scattered(camera, d, t, x);
        whole.in_scattered(camera, d, t, y);
        split.add_lamp_veil(camera, d, t, v);
        a.push_back(x);
        b.push_back(y);
        ss += double(v[0]);
        all += double(x[0]);
      }
    first_share = ss / all;
    return relative_rms(a, b);
  };
  double share8 = 0, share24 = 0;
  const double d8 = difference(8, share8), d24 = difference(24, share24);
  EXPECT_GT(share24, 0.4) << "the first scattering is most of the veil";
  EXPECT_LT(d24, 0.4 * d8) << "8 voxels: " << d8 << ", 24: " << d24;
  EXPECT_LT(d24, 0.2) << "8 voxels: " << d8 << ", 24: " << d24;
}

TEST(LightField, MovedVehicleLightMatchesASolveAtTheNewPose) {
  // In a laterally uniform, periodic slab with nothing on the seabed the light
  // around the vehicle does not depend on where it is or where it heads: the
  // vehicle lamps' field moved from one solve must equal a solve at the new
  // pose. Turning by 90 degrees about the domain's centre maps the grid, the
  // quadrature and the direct-light rays onto themselves (equal to float
  // rounding); a shift by whole voxels keeps the lamp's place in its voxel
  // but changes the boundary patches its direct-light rays aim at (equal to
  // that sampling, ~0.1 %). The seabed's light from the lamp's first
  // scattering is integrated per point on sets pointed at the lamp, whose
  // azimuths do not turn with it: the surfaces' radiance is equal to that
  // quadrature (~0.03 %) when turned.
  auto scene = [](double x, double y, double yaw) {
    return "domain: {size: [4, 4, 2], origin: [-2, -2, 0], lateral: periodic}\n"
           "spectrum: {bands: [500]}\n"
           "water: {preset: coastal}\n"
           "seabed: {albedo: 0.3}\n"
           "vehicle: {position: [" +
           std::to_string(x) + ", " + std::to_string(y) +
           ", 1.5], yaw_deg: " + std::to_string(yaw) +
           "}\n"
           "lights: [{type: spot, mount: vehicle, offset: [0.4, 0.2, -0.1], aim: [0.3, 0.1, -1], "
           "inner_deg: 30, "
           "outer_deg: 45, intensity_w_sr: 5}]\n"
           "solver: {grid: [8, 8, 4], directions: S4, sh_order: 3, tolerance: 1e-6}\n";
  };
  const lightfield::LightField here(solve_text(scene(0, 0, 0)));
  auto compare = [&](double x, double y, double yaw, double tolerance, double surface_tolerance) {
    const auto there = solve_text(scene(x, y, yaw));
    const lightfield::LightField moved = here.moved(there.scene.vehicle), solved(there);
    const Eigen::Vector3d camera = there.scene.vehicle.position + Eigen::Vector3d(0.13, 0.31, -0.1);
    std::vector<std::vector<float>> a, b, ea, eb;
    for (const auto& d :
         {dir(0, 0, -1), dir(0.5, 0.2, -1), dir(-0.4, 0.7, -1), dir(0.9, -0.6, -0.5)}) {
      const lightfield::RayStop stop = moved.trace(camera, d);
      std::vector<float> l(std::size_t(moved.band_stride())), m = l, u = l, v = l;
      moved.in_scattered(camera, d, stop.t, l);
      solved.in_scattered(camera, d, stop.t, m);
      moved.end_radiance(stop, d, u);
      solved.end_radiance(stop, d, v);
      a.push_back(l);
      b.push_back(m);
      ea.push_back(u);
      eb.push_back(v);
    }
    EXPECT_LT(relative_rms(a, b), tolerance) << "moved by " << x << ", " << y << ", turned " << yaw;
    EXPECT_LT(relative_rms(ea, eb), surface_tolerance)
        << "moved by " << x << ", " << y << ", turned " << yaw;
  };
  compare(0, 0, 90, 1e-5, 1e-3);
  compare(1.0, -0.5, 0, 3e-3, 3e-3);
}

TEST(LightField, WorldLampVeilCarriesThePeakedFirstScatteringToTheReference) {
  // A world spot 0.8 m above a camera that looks down into 1.2 m of turbid
  // Petzold water over mud. What the camera sees is the lamp's light scattered
  // back, at 150-180 degrees, where the delta-M truncated phase function of
  // SH order 3 is far from Petzold's. Left in the SH source, the first
  // scattering makes these radiances 13-77 % too dark (measured); computed
  // along the rays with the exact phase function (world_split), 5-22 %. What
  // remains is the higher orders' backscatter, which SH 3 truncates too (it
  // grows on a finer grid: 7-29 % on 32 x 32 x 16), hence the 25 % allowance.
  // Straight down is left out: there the reference's paths that scatter back
  // past the lamp make it heavy-tailed.
  const std::string yaml = R"(
domain: {size: [4, 4, 2], origin: [-2, -2, 0]}
spectrum: {bands: [500]}
water: {absorption: 0.3, scattering: 3.0, phase: petzold}
seabed: {albedo: mud}
lights: [{type: spot, position: [0, 0, 2.0], direction: [0, 0, -1], inner_deg: 30, outer_deg: 45, power_w: 20}]
solver: {grid: [16, 16, 8], directions: S8, sh_order: 3, tolerance: 1e-5}
)";
  const scene::SceneDesc sc = scene::load_scene_string(yaml);
  solver::SolverSettings st = solver::resolve_settings(sc);
  const solver::SolvedVolume split = solver::solve(sc, st);
  st.split_world_lamps = false;
  const solver::SolvedVolume whole = solver::solve(sc, st);
  ASSERT_TRUE(split.world_split);
  ASSERT_FALSE(whole.world_split);
  const lightfield::LightField with_veil(split), all_sh(whole);
  const Eigen::Vector3d camera(0.1, 0.05, 1.2);
  const std::vector<Eigen::Vector3d> from = {dir(0.1, 0.2, -1), dir(0.3, 0.1, -1),
                                             dir(-0.2, 0.5, -1), dir(0.7, -0.4, -1)};
  reference::ReferenceOptions o;
  o.paths = 200000;
  const auto mc = reference::reference_probe(sc, camera, from, o);
  double worst_veil = 0.0, worst_sh = 0.0;
  for (std::size_t i = 0; i < from.size(); ++i) {
    const double ref = mc.radiance[i].mean[0], se = mc.radiance[i].stderr_[0];
    const double veil = with_veil.radiance(camera, from[i])[0],
                 sh = all_sh.radiance(camera, from[i])[0];
    std::printf("  from (%5.2f, %5.2f, %5.2f): reference %.4g +- %.2g, veil %+.3f, SH only %+.3f\n",
                from[i].x(), from[i].y(), from[i].z(), ref, se, veil / ref - 1.0, sh / ref - 1.0);
    EXPECT_NEAR(veil / ref, 1.0, 4.0 * se / ref + 0.25) << "from " << from[i].transpose();
    worst_veil = std::max(worst_veil, std::abs(veil / ref - 1.0));
    worst_sh = std::max(worst_sh, std::abs(sh / ref - 1.0));
  }
  EXPECT_LT(worst_veil, 0.5 * worst_sh)
      << "the exact first scattering should halve the worst error";
}

TEST(LightField, ASpotsSideScatteredLightReachesTheSeabedAsTheWaterScattersIt) {
  // A spot 0.6 m over a black seabed in clear Fournier-Forand water: outside
  // its cone the seabed is lit by side scattering alone, mostly once. Probes
  // scatter a lamp's light with the exact phase function less its delta-M
  // peak; with the solve's truncated series (SH order 3) E_d here was 1.23
  // times the reference (measured), since the series is not the water's phase
  // function at any one angle. Nearer the cone's edge the peak's own spread
  // matters, which delta-M keeps in the beam (0.88 at 0.9 m off the axis);
  // 1.5 and 1.9 m off are 0.98 and 0.99 (1.01 and 1.02 against this seeded
  // reference), hence 5 % beside two of its standard errors.
  const std::string yaml = R"(
domain: {size: [4, 4, 3], origin: [-2, -2, 0], lateral: open, top: open}
spectrum: {bands: [500]}
water: {absorption: 0.03, scattering: 0.05, phase: fournier_forand}
seabed: {albedo: 0}
lights: [{type: spot, position: [0, 0, 0.6], direction: [0, 0, -1], inner_deg: 30, outer_deg: 50, power_w: 100}]
solver: {quality: default}
)";
  const scene::SceneDesc sc = scene::load_scene_string(yaml);
  const solver::SolvedVolume v = solver::solve(sc, solver::resolve_settings(sc));
  const lightfield::LightField field(v);
  reference::ReferenceOptions o;
  o.paths = 400000;  // the reference within 3-4 %, so that the series' 1.23 fails by far
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.0, 1.5, 1e-3), Eigen::Vector3d(0.0, 1.9, 1e-3)}) {
    const auto mc = reference::reference_probe(sc, p, {}, o);
    const double ref = mc.e_down.mean[0], se = mc.e_down.stderr_[0];
    const double murk = field.probe(p, {}).e_down[0];
    std::printf("  E_d at %.1f m off the axis: murk %.4g, reference %.4g +- %.2g\n", p.y(), murk, ref, se);
    EXPECT_NEAR(murk / ref, 1.0, 2.0 * se / ref + 0.05) << "E_d outside the cone at " << p.transpose();
  }
}

TEST(LightField, AHorizontalRayInPeriodicWaterEnds) {
  // A camera looking along a periodic side never leaves the box: the march
  // stops where the water has absorbed the ray, however far that is.
  const solver::SolvedVolume v = solve_text(R"(
spectrum: {bands: [450, 500, 550]}
domain: {size: [8.4, 4.9, 2.3], lateral: periodic, top: water_surface, bottom: seabed}
water: {absorption: 0.16, scattering: 0.23, phase: petzold}
seabed: {albedo: 0.46}
lights:
  - {type: sun, zenith_deg: 50, azimuth_deg: 30, irradiance: 1.5}
  - {type: sky, model: cardioid, radiance: 0.05}
solver: {quality: fast}
)");
  const lightfield::LightField f(v);
  const Eigen::Vector3d p(4.5, 2.46, 1.99);
  for (const Eigen::Vector3d& d : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0),
                                   Eigen::Vector3d(1, 0, std::cos(std::numbers::pi / 2))}) {
    const lightfield::RayStop stop = f.trace(p, d);
    std::vector<float> l(std::size_t(f.band_stride()), 0.0f);
    f.add_stored_light(p, d, stop.t, l);
    EXPECT_TRUE(std::isfinite(l[1]) && l[1] > 0.0f) << d.transpose() << ": " << l[1] << ", ray to " << stop.t;
    EXPECT_LE(stop.t, 1e3 * v.grid.extent().norm()) << d.transpose();
  }
  // Clear "water" (no absorption, no scattering) absorbs nothing: the ray still ends.
  const solver::SolvedVolume clear = solve_text(R"(
spectrum: {bands: [500]}
domain: {size: [4, 4, 2], lateral: periodic, top: open, bottom: seabed}
water: {absorption: 0, scattering: 0}
seabed: {albedo: 0.5}
lights: [{type: sun, zenith_deg: 30, irradiance: 1.5}]
solver: {quality: fast}
)");
  const lightfield::LightField fc(clear);
  const Eigen::Vector3d d(1, 0, std::cos(std::numbers::pi / 2));
  const lightfield::RayStop stop = fc.trace({2, 2, 1}, d);
  std::vector<float> l(std::size_t(fc.band_stride()), 0.0f);
  fc.add_stored_light({2, 2, 1}, d, stop.t, l);
  EXPECT_EQ(stop.end, lightfield::RayEnd::none);
  EXPECT_TRUE(std::isfinite(l[0]));
}

TEST(LightField, ASlabsOneColumnSeesWhatItsThreeDimensionalGridSees) {
  // The slab rule solves a laterally uniform slab in one column. A 3-D grid
  // with the same layers and directions must see the same light anywhere in
  // the box, looking anywhere: the columns it adds hold nothing new.
  const std::string slab = R"(
spectrum: {bands: [500]}
domain: {size: [3, 2, 6], lateral: periodic, top: water_surface, bottom: seabed}
water: {absorption: 0.1, scattering: 0.4, phase: {type: henyey_greenstein, g: 0.6}}
seabed: {albedo: 0.4}
lights:
  - {type: sun, zenith_deg: 30, azimuth_deg: 40, irradiance: 1.5}
  - {type: sky, radiance: 0.05}
)";
  const solver::SolvedVolume one = solve_text(slab + "solver: {quality: default}\n");
  ASSERT_EQ(one.grid.nx, 1);
  ASSERT_EQ(one.grid.ny, 1);
  const std::string layers = std::to_string(one.grid.nz);
  const solver::SolvedVolume grid = solve_text(
      slab + "solver: {quality: default, grid: [6, 4, " + layers + "], directions: {polar: 16, azimuthal: 8}}\n");
  const lightfield::LightField f1(one), f3(grid);
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.4, 0.3, 5.0), Eigen::Vector3d(2.1, 1.7, 3.0),
                                   Eigen::Vector3d(1.5, 1.0, 0.6)})
    for (const Eigen::Vector3d& d : {dir(0, 0, -1), dir(1, 0.3, -1), dir(0, 0, 1), dir(-1, 0.5, 0.4), dir(1, 1, 0.05)}) {
      const double a = f1.radiance(p, d)[0], b = f3.radiance(p, d)[0];
      // The positive closure's depth weights see the lateral crossing rates,
      // which in this slab's thin voxels move them little (measured 2e-5; in
      // 1e's thick ones, 0.5 points: docs/validation.md, the slab rule).
      EXPECT_NEAR(a / b, 1.0, 1e-3) << "at " << p.transpose() << " from " << d.transpose();
    }
}
