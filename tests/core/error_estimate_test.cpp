// The solve's a-posteriori error estimate: its grid share shrinks as the grid
// is refined and is the size of the error a much finer solve shows, and it
// says when it cannot be made.

#include "murk/core/lightfield/error_estimate.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "murk/core/lightfield/light_field.h"
#include "murk/core/scene/scene_loader.h"

namespace murk::lightfield {
namespace {

// A lamp over a sandy seabed in an open box of coastal water (the small test scene without its cable).
scene::SceneDesc lamp_box(int n) {
  const std::string nz = std::to_string(3 * n / 4);
  return scene::load_scene_string("domain: {size: [4, 4, 3], origin: [-2, -2, 0]}\n"
                                  "water: {preset: coastal}\n"
                                  "seabed: {albedo: sand}\n"
                                  "lights: [{type: point, position: [0, 0, 2.5], power_w: 50}]\n"
                                  "solver: {quality: default, directions: S4, grid: [" +
                                      std::to_string(n) + ", " + std::to_string(n) + ", " + nz + "]}\n",
                                  "lamp_box");
}

solver::SolvedVolume solved(const scene::SceneDesc& s) {
  solver::SolverSettings st = solver::resolve_settings(s);
  st.grid = s.solver.grid.value();  // the grid as written, not refined by the planner
  return solver::solve(s, st);
}

TEST(ErrorEstimate, ShrinksAsTheGridIsRefined) {
  const ErrorEstimate coarse = estimate_error(solved(lamp_box(8)));
  const ErrorEstimate fine = estimate_error(solved(lamp_box(16)));
  ASSERT_TRUE(coarse.done && fine.done) << coarse.why_not << fine.why_not;
  EXPECT_NEAR(coarse.nm, 500.0, 30.0) << "the band compared should be the one nearest 500 nm";
  auto grid_share = [](const ErrorEstimate& e) { return std::max(e.grid_seabed, e.grid_water); };
  EXPECT_GT(grid_share(coarse), 0.0);
  // First order: doubling the grid should about halve the grid's share; 0.8
  // leaves room for the pre-asymptotic range of so coarse a grid.
  EXPECT_LT(grid_share(fine), 0.8 * grid_share(coarse))
      << "grid 8: " << coarse.grid_seabed << " / " << coarse.grid_water << ", grid 16: " << fine.grid_seabed << " / "
      << fine.grid_water;
  EXPECT_GT(coarse.directions_water, 0.0) << "S2 against S4 should change the light somewhere";
}

TEST(ErrorEstimate, IsTheSizeOfTheErrorAgainstAMuchFinerGrid) {
  // The estimate at grid 12 against the change a 36-voxel grid (three times
  // finer, near the converged answer) makes to the same irradiances: within a
  // factor 3 either way, the spread a first-order estimate is good for.
  const ErrorEstimate at12 = estimate_error(solved(lamp_box(12)));
  ASSERT_TRUE(at12.done) << at12.why_not;
  const solver::SolvedVolume v12 = solved(lamp_box(12)), v36 = solved(lamp_box(36));
  const LightField f12(v12), f36(v36);
  const int band = [&] {
    for (int b = 0; b < v12.scene.wavelengths.size(); ++b)
      if (v12.scene.wavelengths[b] == at12.nm) return b;
    return -1;
  }();
  ASSERT_GE(band, 0);
  double diff = 0.0, norm = 0.0;
  for (double x : {-4.0 / 3.0, 0.0, 4.0 / 3.0})
    for (double y : {-4.0 / 3.0, 0.0, 4.0 / 3.0}) {
      const Eigen::Vector3d p(x, y, 0.02);
      const double e12 = f12.probe(p, {}, 12).e_down[std::size_t(band)];
      const double e36 = f36.probe(p, {}, 12).e_down[std::size_t(band)];
      diff += std::abs(e12 - e36);
      norm += std::abs(e36);
    }
  const double actual = diff / norm;
  EXPECT_GT(at12.grid_seabed, actual / 3.0) << "estimate " << at12.grid_seabed << ", against grid 36 " << actual;
  EXPECT_LT(at12.grid_seabed, actual * 3.0) << "estimate " << at12.grid_seabed << ", against grid 36 " << actual;
}

TEST(ErrorEstimate, SaysWhenItCannotAndGoesIntoTheReport) {
  solver::SolvedVolume tiny = solved(lamp_box(3));
  const ErrorEstimate e = add_error_estimate(tiny);
  EXPECT_FALSE(e.done);
  EXPECT_NE(e.why_not.find("too coarse"), std::string::npos) << e.why_not;
  ASSERT_FALSE(tiny.report.decisions.empty());
  EXPECT_EQ(tiny.report.decisions.back().what, "error estimate");

  solver::SolvedVolume v = solved(lamp_box(8));
  const ErrorEstimate made = add_error_estimate(v);
  ASSERT_TRUE(made.done);
  EXPECT_NE(v.report.text().find("error estimate"), std::string::npos) << v.report.text();
  EXPECT_NE(v.report.text().find(made.exceeds_target() ? "OVER" : "within"), std::string::npos) << v.report.text();
}

}  // namespace
}  // namespace murk::lightfield
