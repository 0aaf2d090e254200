// The veil with periodic sides: a lamp's copies near a point are integrated
// along camera rays (SolvedVolume::veil_cells), the farther ones stay in the
// solve, and the two parts add up to what an open domain holding the copies
// as lamps gives.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "murk/core/lightfield/light_field.h"
#include "murk/core/scene/scene_loader.h"
#include "murk/core/solver/solver.h"

using namespace murk;

namespace {

solver::SolvedVolume solve_text(const std::string& yaml) {
  const scene::SceneDesc s = scene::load_scene_string(yaml);
  solver::SolverSettings st = solver::resolve_settings(s);
  st.threads = 2;
  return solver::solve(s, st);
}

std::string water(double absorption) {
  return "water: {absorption: " + std::to_string(absorption) +
         ", scattering: 0.9, phase: {type: henyey_greenstein, g: 0.8}}\n"
         "seabed: {albedo: 0.3}\nspectrum: {bands: [500]}\n";
}

// A 2 m periodic box with one lamp, and the open 10 m box with its 5 x 5 copies.
solver::SolvedVolume periodic_box(int veil_cells, double absorption = 0.6, int sh_order = 1) {
  return solve_text(water(absorption) + R"(
domain: {size: [2, 2, 2], origin: [-1, -1, 0], lateral: periodic}
lights: [{type: point, position: [0.3, -0.2, 1.6], power_w: 20}]
solver: {grid: [6, 6, 6], directions: S8, sh_order: )" +
                    std::to_string(sh_order) + ", veil_cells: " + std::to_string(veil_cells) + "}\n");
}

solver::SolvedVolume open_box_with_copies(double absorption) {
  std::string lights = "lights:\n";
  for (int i = -2; i <= 2; ++i)
    for (int j = -2; j <= 2; ++j)
      lights += "  - {type: point, position: [" + std::to_string(0.3 + 2 * i) + ", " +
                std::to_string(-0.2 + 2 * j) + ", 1.6], power_w: 20}\n";
  return solve_text(water(absorption) + lights + R"(
domain: {size: [10, 10, 2], origin: [-5, -5, 0]}
solver: {grid: [30, 30, 6], directions: S8, sh_order: 1}
)");
}

Eigen::Vector3d dir(double x, double y, double z) { return Eigen::Vector3d(x, y, z).normalized(); }

}  // namespace

TEST(LampVeil, PeriodicCopiesAlongARayMatchTheOpenDomainsLamps) {
  // Rays from near the box's corner that run into the neighbouring cells: the
  // veil must switch to each cell's copies where the ray crosses a side. The
  // open box holds the same 25 lamps; in this absorbing water (K' = 2.3 1/m)
  // the copies that one has and the other lacks for some piece of a ray are
  // at least 4 m away, below 1e-4 of the light, so the two veils differ by
  // the quadrature's pieces only (the periodic ray is cut at the sides).
  const solver::SolvedVolume periodic = periodic_box(2, 2.0), open = open_box_with_copies(2.0);
  ASSERT_TRUE(periodic.world_split);
  ASSERT_EQ(periodic.veil_cells, 2);
  const lightfield::LightField fp(periodic), fo(open);
  const Eigen::Vector3d camera(0.8, 0.7, 1.0);
  for (const Eigen::Vector3d& d : {dir(1, 0.5, -0.3), dir(-0.4, 1, 0.2), dir(0.7, -0.9, -0.1),
                                   dir(-1, -1, 0.05), dir(0.2, 0.1, -1)}) {
    const double t = 2.5;
    std::vector<float> a(std::size_t(fp.band_stride()), 0.0f), b(std::size_t(fo.band_stride()), 0.0f);
    fp.add_lamp_veil(camera, d, t, a);
    fo.add_lamp_veil(camera, d, t, b);
    ASSERT_GT(b[0], 0.0f);
    EXPECT_NEAR(a[0] / b[0], 1.0, 1e-3) << "along " << d.transpose() << ": periodic " << a[0]
                                         << ", open with copies " << b[0];
  }
}

TEST(LampVeil, TheSplitMovesTheProbesByTheSeriesErrorAloneWhichFallsWithTheOrder) {
  // How many copies the veil takes changes which part of the first scattering
  // the solve holds, not the light. The two parts are computed differently:
  // probes scatter the veiled copies' light with the exact phase function less
  // its delta-M peak, the solve the others' with its truncated series. So the
  // probes move by the series' error on the copies that change sides, which
  // must fall with the SH order (HG 0.8: at order 1 the series is negative
  // toward the back, and E_u moves by 5.5 %, at order 3 by 2.0 %, at 5 by 1.0 %;
  // measured).
  double moved[3] = {0.0, 0.0, 0.0};
  for (int i = 0; i < 3; ++i) {
    const int order = 2 * i + 1;
    const solver::SolvedVolume v0 = periodic_box(0, 0.6, order), v1 = periodic_box(1, 0.6, order),
                               v2 = periodic_box(2, 0.6, order);
    const lightfield::LightField f0(v0), f1(v1), f2(v2);
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.9, 0.9, 0.5), Eigen::Vector3d(-0.5, 0.6, 1.2)}) {
      const auto a = f0.probe(p, {}, 8), b = f1.probe(p, {}, 8), c = f2.probe(p, {}, 8);
      for (double r : {a.e_scalar[0] / c.e_scalar[0], b.e_scalar[0] / c.e_scalar[0], a.e_up[0] / c.e_up[0],
                       b.e_up[0] / c.e_up[0]})
        moved[i] = std::max(moved[i], std::abs(r - 1.0));
    }
    std::printf("  SH order %d: the probes move by up to %.4f with the split\n", order, moved[i]);
  }
  EXPECT_LT(moved[0], 0.08) << "at SH order 1, beyond the series' error on the copies that change sides";
  EXPECT_LT(moved[1], 0.04) << "at SH order 3, beyond the series' error on the copies that change sides";
  EXPECT_LT(moved[1], moved[0]) << "the series' error should fall with the order";
  EXPECT_LT(moved[2], moved[1]) << "the series' error should fall with the order";
  EXPECT_LT(moved[2], 0.025) << "at SH order 5, beyond the series' error on the copies that change sides";
}

TEST(LampVeil, ARayCrossingASideSeesTheNextCellsCopies) {
  // In uniform water the veil is the same wherever a ray is moved by whole
  // cells. So the veil of a ray that crosses the side at s is the veil of its
  // first s metres plus, attenuated by those s metres, the veil of the rest
  // started again from the wrapped crossing point.
  for (const int cells : {0, 1}) {
    const solver::SolvedVolume v = periodic_box(cells);
    const lightfield::LightField f(v);
    const Eigen::Vector3d p(0.6, 0.2, 1.0), d = dir(1, 0.3, -0.2);
    const double s = (1.0 - p.x()) / d.x(), t = 3.0;  // crosses x = 1 at s, ends in the next cell
    const int n = f.band_stride();
    std::vector<float> whole(n, 0.0f), first(n, 0.0f), rest(n, 0.0f), trans(n, 0.0f);
    f.add_lamp_veil(p, d, t, whole);
    f.add_lamp_veil(p, d, s, first);
    Eigen::Vector3d q = p + s * d;
    q.x() -= 2.0;
    f.add_lamp_veil(q, d, t - s, rest);
    f.transmittance(p, d, s, trans);
    const double expected = first[0] + trans[0] * rest[0];
    ASSERT_GT(rest[0], 0.1f * whole[0]) << "the test needs the second cell's copies to matter";
    EXPECT_NEAR(double(whole[0]) / expected, 1.0, 1e-3)
        << "veil cells " << cells << ": whole ray " << whole[0] << ", in two pieces " << expected;
  }
}

TEST(LampVeil, TheSolvedCopiesScatterTheirLightAsItArrives) {
  // Clear HG 0.85 water at SH order 3 in a 2.7 m periodic box, a camera looking
  // down. Each copy the veil leaves to the solve arrives nearly horizontally,
  // from every side; the solve scatters it with the truncated series, the veil
  // with the exact phase function, and they differ by that truncation only.
  // So moving copies from the solve to the veil (1 cell to 3) moves the
  // radiance little: 0.98-1.01 here (measured). When the load kept one mean
  // direction per voxel, those copies' flows cancelled and their light was
  // scattered as if isotropic: 1.02-1.08 here, and a frame of the campaign's
  // seed 2 went from 10.6 to 3.9 % error between 1 and 4 cells (now 2.7, 2.4 %).
  auto box = [](int cells) {
    return solve_text(R"(
water: {absorption: 0.08, scattering: 0.09, phase: {type: henyey_greenstein, g: 0.85}}
seabed: {albedo: 0.12}
spectrum: {bands: [500]}
domain: {size: [2.7, 2.7, 4], origin: [-1.35, -1.35, 0], lateral: periodic}
lights: [{type: point, position: [0.4, 0.3, 1.0], power_w: 100}]
solver: {grid: [9, 9, 12], directions: S8, sh_order: 3, veil_cells: )" +
                      std::to_string(cells) + "}\n");
  };
  const solver::SolvedVolume one = box(1), three = box(3);
  ASSERT_EQ(one.veil_cells, 1);
  ASSERT_EQ(three.veil_cells, 3);
  const lightfield::LightField f1(one), f3(three);
  const Eigen::Vector3d camera(-0.2, -0.4, 3.7);
  for (const Eigen::Vector3d& d : {dir(0, 0, -1), dir(0.4, 0.2, -1), dir(-0.5, 0.3, -1), dir(0.2, -0.6, -1)}) {
    const double a = f1.radiance(camera, d)[0], b = f3.radiance(camera, d)[0];
    std::printf("  along (%5.2f, %5.2f, %5.2f): 1 cell / 3 cells %.4f\n", d.x(), d.y(), d.z(), a / b);
    EXPECT_NEAR(a / b, 1.0, 0.03) << "looking along " << d.transpose() << ": 1 cell " << a << ", 3 cells " << b;
  }
}
