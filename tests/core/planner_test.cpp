#include "murk/core/solver/planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "murk/core/scene/quality.h"
#include "murk/core/scene/scene_loader.h"

using namespace murk;

namespace {

// A periodic slab, 10 m deep, with the given water and a sun overhead.
std::string slab(double absorption, double scattering, const std::string& quality, const std::string& layers = "") {
  return "name: slab\nspectrum: {bands: [500]}\n"
         "domain: {size: [2.5, 2.5, 10], origin: [0, 0, 0], lateral: periodic, bottom: open}\n"
         "water: {absorption: " + std::to_string(absorption) + ", scattering: " + std::to_string(scattering) +
         ", phase: {type: henyey_greenstein, g: 0.75}" + layers + "}\n" +
         "lights:\n  - {type: sun, zenith_deg: 0, azimuth_deg: 0}\n"
         "solver: {quality: " + quality + "}\n";
}

solver::SolverSettings settings_of(const std::string& yaml) {
  return solver::resolve_settings(scene::load_scene_string(yaml, "test.yaml"));
}

}  // namespace

TEST(Planner, NoVoxelIsOpticallyDeeperThanThePresetsTarget) {
  for (const char* q : {"fast", "default", "high"}) {
    const auto s = settings_of(slab(0.5, 2.0, q));
    const auto& preset = scene::quality_preset(scene::load_scene_string(slab(0.5, 2.0, q), "t").solver.quality);
    // 10 m deep: K' times the layer's depth, with 1e-9 for the rounding of the ceiling.
    EXPECT_LE(s.extinction_max * 10.0 / s.grid[2], preset.voxel_optical_depth + 1e-9) << q;
    EXPECT_TRUE(s.laterally_uniform) << q;
  }
}

TEST(Planner, ALaterallyUniformSlabSolvesOneColumnWithPolarAnglesToSpare) {
  for (const char* q : {"fast", "default", "high"}) {
    const auto& preset = scene::quality_preset(scene::load_scene_string(slab(0.5, 2.0, q), "t").solver.quality);
    const auto s = settings_of(slab(0.5, 2.0, q));
    ASSERT_TRUE(s.laterally_uniform) << q;
    EXPECT_EQ(s.grid[0], 1) << q;
    EXPECT_EQ(s.grid[1], 1) << q;
    // The 3-D grid's voxels go to its layers: its sides in proportion to the
    // 10 m depth, times the layers the optical depth asks for.
    const long side = std::lround(preset.grid_long_axis * 2.5 / 10.0);
    const long layers = std::max<long>(preset.grid_long_axis, std::lround(std::ceil(s.extinction_max * 10.0 / preset.voxel_optical_depth)));
    EXPECT_EQ(s.grid[2], std::min<long>(1024, side * side * layers)) << q;
    EXPECT_EQ(s.quadrature, scene::QuadratureKind::product) << q;
    EXPECT_EQ(s.polar, 2 * s.sn_order) << q << ": twice the level-symmetric set's polar levels";
    EXPECT_GE(s.azimuthal / 2 - 1, s.sh_order) << q << ": the azimuths carry the SH order";
    EXPECT_LT((s.azimuthal - 4) / 2 - 1, s.sh_order) << q << ": and no more than it needs";
  }
}

TEST(Planner, TheSlabRuleLeavesTheScenesOwnGridAndDirections) {
  const auto s = settings_of(slab(0.5, 2.0, "high, grid: [4, 4, 100], directions: S12"));
  EXPECT_TRUE(s.laterally_uniform);
  EXPECT_EQ(s.grid, (std::array<int, 3>{4, 4, 100}));
  EXPECT_EQ(s.quadrature, scene::QuadratureKind::level_symmetric);
  EXPECT_EQ(s.sn_order, 12);
}

TEST(Planner, ALampMakesTheSlabThreeDimensional) {
  std::string yaml = slab(0.5, 2.0, "default");
  const std::string lights = "lights:\n";
  yaml.insert(yaml.find(lights) + lights.size(), "  - {type: point, position: [1.25, 1.25, 5], power_w: 10}\n");
  const auto s = settings_of(yaml);
  EXPECT_FALSE(s.laterally_uniform);
  EXPECT_GT(s.grid[0], 1);
  EXPECT_EQ(s.quadrature, scene::QuadratureKind::level_symmetric);
}

TEST(Planner, MostlyMultiplyScatteredLightGetsMoreDirectionsAndAHigherOrder) {
  const scene::QualityPreset& high = scene::quality_preset(scene::Quality::high);
  ASSERT_LE(high.diffuse_albedo, 1.0) << "high applies the multiple scattering rule (docs/validation.md)";
  const double albedo_above = 0.5 * (high.diffuse_albedo + 1.0), albedo_below = 0.5 * high.diffuse_albedo;
  const auto above = settings_of(slab(0.1 * (1 - albedo_above), 0.1 * albedo_above, "high"));
  EXPECT_TRUE(above.diffuse);
  EXPECT_NEAR(above.albedo_max, albedo_above, 1e-9);
  EXPECT_EQ(above.sn_order, high.diffuse_sn_order);
  EXPECT_EQ(above.sh_order, high.diffuse_sh_order);
  const auto below = settings_of(slab(0.1 * (1 - albedo_below), 0.1 * albedo_below, "high"));
  EXPECT_FALSE(below.diffuse);
  EXPECT_EQ(below.sn_order, high.sn_order);
  EXPECT_EQ(below.sh_order, high.sh_order);
}

TEST(Planner, TheAlbedoIsTheLargestOfAnyLayer) {
  const scene::QualityPreset& high = scene::quality_preset(scene::Quality::high);
  // Clear, absorbing water above a scattering layer at albedo 0.99.
  const std::string layer =
      ", layers: [{z_min: 0, z_max: 2, water: {absorption: 0.001, scattering: 0.099, "
      "phase: {type: henyey_greenstein, g: 0.75}}}]";
  const auto s = settings_of(slab(0.5, 0.05, "high", layer));
  EXPECT_NEAR(s.albedo_max, 0.99, 1e-9) << "the layer's albedo, not the water above it";
  EXPECT_TRUE(s.diffuse);
  EXPECT_EQ(s.sn_order, high.diffuse_sn_order);
}

TEST(Planner, TheScenesSolverKeysOverrideTheRule) {
  ASSERT_TRUE(settings_of(slab(0.001, 0.099, "high")).diffuse);
  const auto set = settings_of(slab(0.001, 0.099, "high, directions: S4, sh_order: 1"));
  EXPECT_TRUE(set.diffuse) << "the rule is still recorded";
  EXPECT_EQ(set.sn_order, 4);
  EXPECT_EQ(set.sh_order, 1);
}

TEST(Planner, BelowItsAlbedoEachPresetKeepsItsDirectionsAndOrder) {
  for (const char* q : {"fast", "default", "high"}) {
    const auto& preset = scene::quality_preset(scene::load_scene_string(slab(0.1, 0.1, q), "t").solver.quality);
    const double albedo = std::min(0.5, 0.5 * preset.diffuse_albedo);
    const auto s = settings_of(slab(0.1 * (1 - albedo), 0.1 * albedo, q));
    EXPECT_FALSE(s.diffuse) << q;
    EXPECT_EQ(s.sn_order, preset.sn_order) << q;
    EXPECT_EQ(s.sh_order, preset.sh_order) << q;
  }
}

TEST(Planner, TheRuleStaysWithinThePresetsWorkPerSweep) {
  const scene::QualityPreset& high = scene::quality_preset(scene::Quality::high);
  // voxels x ordinates x SH coefficients, against the preset's own on its largest grid.
  const double budget = high.max_voxels * high.sn_order * (high.sn_order + 2) * (high.sh_order + 1) * (high.sh_order + 1);
  for (int n : {16, 48, 64, 96, 128}) {
    const auto s = settings_of(slab(0.001, 0.099, "high, grid: [" + std::to_string(n) + ", " + std::to_string(n) + ", " +
                                                      std::to_string(n) + "]"));
    ASSERT_TRUE(s.diffuse);
    const double voxels = double(n) * n * n;
    const double work = voxels * s.sn_order * (s.sn_order + 2) * (s.sh_order + 1) * (s.sh_order + 1);
    if (s.sn_order > high.sn_order) {
      EXPECT_LE(work, budget) << n << "^3 voxels, S" << s.sn_order;
    }
    // The finer pair, where it fits, is the one taken.
    const int finer_sn = s.sn_order + 4, finer_l = s.sh_order + 2;
    if (finer_sn <= high.diffuse_sn_order) {
      EXPECT_GT(voxels * finer_sn * (finer_sn + 2) * (finer_l + 1) * (finer_l + 1), budget) << n << "^3 voxels";
    }
  }
  EXPECT_EQ(settings_of(slab(0.001, 0.099, "high, grid: [16, 16, 16]")).sn_order, high.diffuse_sn_order);
  EXPECT_EQ(settings_of(slab(0.001, 0.099, "high, grid: [128, 128, 128]")).sn_order, high.sn_order)
      << "2e6 voxels: no room for more directions";
}

TEST(Planner, TheRulesGridIsPlannedAtTheRulesOrder) {
  const scene::QualityPreset& high = scene::quality_preset(scene::Quality::high);
  // c = 1 1/m over 10 m at albedo 0.95, open sides (a 3-D grid, whose layers
  // the slab rule does not set): the layers follow K', which grows with the order.
  const auto open = [](std::string yaml) { return yaml.replace(yaml.find("periodic"), 8, "open"); };
  const auto rule = settings_of(open(slab(0.05, 0.95, "high")));
  ASSERT_FALSE(rule.laterally_uniform);
  ASSERT_TRUE(rule.diffuse);
  ASSERT_EQ(rule.sh_order, high.diffuse_sh_order);
  const auto set = settings_of(open(slab(0.05, 0.95, "high, sh_order: " + std::to_string(high.diffuse_sh_order))));
  EXPECT_NEAR(rule.extinction_max, set.extinction_max, 1e-12) << "K' at the order the solve uses";
  EXPECT_EQ(rule.grid[2], set.grid[2]);
  EXPECT_LE(rule.voxel_optical_depth, high.voxel_optical_depth + 1e-9);
  const auto preset_order = settings_of(open(slab(0.05, 0.95, "high, sh_order: " + std::to_string(high.sh_order))));
  EXPECT_GT(rule.grid[2], preset_order.grid[2]) << "a higher order cuts less of the peak: more layers";
}
