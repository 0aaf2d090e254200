#include "murk/core/scene/scene_loader.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "murk/core/scene/random.h"

using namespace murk::scene;

namespace {

// A minimal valid scene; each broken case adds or replaces a part of it.
const std::string kDomain = "domain: {size: [10, 10, 6], origin: [-5, -5, 0]}\n";
const std::string kWater = "water: {preset: coastal}\n";

std::vector<Diagnostic> errors_of(const std::string& yaml) {
  try {
    load_scene_string(yaml, "test.yaml");
  } catch (const SceneError& e) {
    return e.errors();
  }
  return {};
}

struct BrokenCase {
  const char* what;
  std::string yaml;
  std::string path;     // the exact key path of the (first) error
  std::string message;  // a part of its message
};

std::vector<BrokenCase> broken_cases() {
  return {
      {"unknown top-level key", kDomain + kWater + "lihgts: []\n", "lihgts",
       "unknown key (did you mean \"lights\"?)"},
      {"g outside (-1, 1)",
       kDomain + "water: {absorption: 0.1, scattering: 0.2, phase: {type: henyey_greenstein, g: 1.2}}\n",
       "water.phase.g", "must be in (-1, 1), got 1.2"},
      {"negative absorption", kDomain + "water: {absorption: -0.1, scattering: 0.2}\n",
       "water.absorption", "must be in [0, 10000], got -0.1"},
      {"NaN scattering", kDomain + "water: {absorption: 0.1, scattering: .nan}\n",
       "water.scattering", "must be a finite number"},
      {"wrong type", kDomain + "water: {absorption: lots, scattering: 0.2}\n", "water.absorption",
       "must be a number, got \"lots\""},
      {"per-band list of the wrong length",
       kDomain + "water: {absorption: [0.1, 0.2], scattering: 0.2}\n", "water.absorption",
       "has 2 values but there are 11 bands"},
      {"table that misses the bands",
       kDomain + "water: {absorption: [[450, 0.1], [550, 0.2]], scattering: 0.2}\n",
       "water.absorption", "table covers 450 .. 550 nm"},
      {"empty domain", "domain: {size: [10, 0, 6]}\n" + kWater, "domain.size[1]",
       "must be in (0, 10000], got 0"},
      {"min above max", "domain: {min: [0, 0, 0], max: [1, 1, -1]}\n" + kWater, "domain.max[2]",
       "the domain is empty"},
      {"missing domain", kWater, "domain", "is required"},
      {"band far beyond the water's tables", "spectrum: {bands: [400, 3e48]}\n" + kDomain + kWater,
       "spectrum.bands[1]", "must be in [200, 800], got 3e+48"},
      {"bands spaced so widely their first edge is negative",
       "spectrum: {bands: [200, 700]}\n" + kDomain + kWater, "spectrum.bands",
       "lower edge falls at -50"},
      {"range beyond the water's tables", "spectrum: {start: 400, stop: 900, step: 50}\n" + kDomain + kWater,
       "spectrum.stop", "must be in [200, 800], got 900"},
      {"bands not increasing", "spectrum: {bands: [400, 450, 440]}\n" + kDomain + kWater,
       "spectrum.bands[2]", "strictly increasing, got 440 after 450"},
      {"bad boundary", "domain: {size: [1, 1, 1], lateral: periodc}\n" + kWater, "domain.lateral",
       "(did you mean \"periodic\"?)"},
      {"unknown preset", kDomain + "water: {preset: jerlov_1b}\n", "water.preset",
       "unknown water preset \"jerlov_1b\""},
      {"light outside the domain",
       kDomain + kWater + "lights: [{type: point, position: [0, 0, 7], power_w: 10}]\n",
       "lights[0].position", "outside the domain"},
      {"cable point outside the domain",
       kDomain + kWater +
           "objects: [{type: cable, points: [[0, 0, 0.1], [9, 0, 0.1]], radius: 0.05, albedo: 0.1}]\n",
       "objects[0].points[1]", "outside the domain"},
      {"spot inner cone wider than outer",
       kDomain + kWater +
           "lights: [{type: spot, position: [0, 0, 3], direction: [0, 0, -1], inner_deg: 50, "
           "outer_deg: 40, power_w: 10}]\n",
       "lights[0].inner_deg", "must be in [0, 40], got 50"},
      {"lamp without power", kDomain + kWater + "lights: [{type: point, position: [0, 0, 3]}]\n",
       "lights[0]", "give the lamp's power_w or intensity_w_sr"},
      {"negative power",
       kDomain + kWater + "lights: [{type: point, position: [0, 0, 3], power_w: -5}]\n",
       "lights[0].power_w", "must be in [0, 1e+06], got -5"},
      {"albedo above 1",
       kDomain + kWater + "seabed: {albedo: 1.5}\n", "seabed.albedo", "must be in [0, 1], got 1.5"},
      {"unknown seabed material", kDomain + kWater + "seabed: {albedo: sandd}\n", "seabed.albedo",
       "(did you mean \"sand\"?)"},
      {"sun at the horizon", kDomain + kWater + "lights: [{type: sun, zenith_deg: 90}]\n",
       "lights[0].zenith_deg", "must be in [0, 90), got 90"},
      {"bad quadrature", kDomain + kWater + "solver: {directions: S7}\n", "solver.directions",
       "must be a level-symmetric set"},
      {"product set with an azimuthal count off the quadrants (found by request_fuzzer)",
       kDomain + kWater + "solver: {directions: {polar: 4, azimuthal: 17}}\n", "solver.directions.azimuthal",
       "must be a multiple of 4"},
      {"grid of zero voxels", kDomain + kWater + "solver: {grid: [20, 0, 20]}\n", "solver.grid[1]",
       "must be in [1, 1024], got 0"},
      {"unknown quality", kDomain + kWater + "solver: {quality: ultra}\n", "solver.quality",
       "must be one of fast, default, high"},
      {"seabed with an open bottom",
       "domain: {size: [1, 1, 1], bottom: open}\n" + kWater + "seabed: {albedo: 0.2}\n", "seabed",
       "the domain's bottom is open"},
      {"layer outside the domain",
       kDomain + "water: {preset: coastal, layers: [{z_min: 2, z_max: 9, water: {preset: jerlov_ii}}]}\n",
       "water.layers[0]", "reaches outside the domain's z range"},
      {"two kinds of water", kDomain + "water: {preset: coastal, absorption: 0.1, scattering: 0.1}\n",
       "water", "give only one of preset"},
      {"bio-optical negative chlorophyll", kDomain + "water: {bio_optical: {chlorophyll: -1}}\n",
       "water.bio_optical.chlorophyll", "must be in [0, 100000], got -1"},
      {"Fournier-Forand backscatter out of reach",
       kDomain +
           "water: {absorption: 0.1, scattering: 0.2, phase: {type: fournier_forand, "
           "backscatter_fraction: 0.6}}\n",
       "water.phase.backscatter_fraction", "must be in ["},
      {"vehicle light given a world position",
       kDomain + kWater +
           "lights: [{type: point, mount: vehicle, position: [0, 0, 1], power_w: 1}]\n",
       "lights[0].position", "a vehicle light takes offset"},
      {"YAML syntax", "domain: {size: [1, 1, 1]\n", "", "YAML syntax"},
      {"tabulated phase not ending at 180",
       kDomain +
           "water: {absorption: 0.1, scattering: 0.2, phase: {type: tabulated, table: [[0, 1], [90, 0.5]]}}\n",
       "water.phase.table", "angles must run from >= 0 to 180 degrees"},
  };
}

}  // namespace

TEST(SceneLoader, ReportsTheExactPathOfEachError) {
  const auto cases = broken_cases();
  ASSERT_GE(cases.size(), 20u);
  for (const auto& c : cases) {
    const auto errors = errors_of(c.yaml);
    ASSERT_FALSE(errors.empty()) << c.what << ": the scene loaded\n" << c.yaml;
    EXPECT_EQ(errors.front().path, c.path) << c.what << ": " << errors.front().str();
    EXPECT_NE(errors.front().message.find(c.message), std::string::npos)
        << c.what << ": got \"" << errors.front().str() << "\", wanted \"" << c.message << "\"";
  }
}

TEST(SceneLoader, ReportsEveryErrorAtOnce) {
  const auto errors = errors_of(
      "domain: {size: [1, -1, 1], lateral: sideways}\n"
      "water: {absorption: -1, scattering: 0.1, phase: {type: henyey_greenstein, g: 2}}\n"
      "extra: 1\n");
  std::vector<std::string> paths;
  for (const auto& e : errors) paths.push_back(e.path);
  for (const char* p : {"domain.size[1]", "domain.lateral", "water.absorption", "water.phase.g", "extra"})
    EXPECT_NE(std::find(paths.begin(), paths.end(), p), paths.end()) << "no error at " << p;
}

TEST(SceneLoader, ErrorsCarryLineNumbers) {
  const auto errors = errors_of(kDomain + "water:\n  preset: coastal\n  colour: blue\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].path, "water.colour");
  EXPECT_EQ(errors[0].line, 4);
}

TEST(SceneLoader, SpectralValuesResolveOntoTheBands) {
  const SceneDesc s = load_scene_string(
      "spectrum: {start: 400, stop: 500, step: 50}\n" + kDomain +
      "water: {absorption: [[400, 0.1], [500, 0.3]], scattering: [0.1, 0.2, 0.3],"
      " phase: {type: two_term_hg, g_forward: 0.9, g_backward: -0.3, weight_forward: 0.95}}\n");
  ASSERT_EQ(s.wavelengths.size(), 3);
  EXPECT_NEAR(s.water.absorption[1], 0.2, 1e-12);  // interpolated at 450 nm
  EXPECT_DOUBLE_EQ(s.water.scattering[2], 0.3);
  EXPECT_EQ(s.water.phase.kind, murk::optics::PhaseKind::two_term_hg);
}

TEST(SceneLoader, LampPowerBecomesBandIntensity) {
  // A 4 pi W isotropic lamp with a flat spectrum would give 1 W/sr in the
  // visible; the bands hold their share of it.
  const SceneDesc s = load_scene_string(
      kDomain + kWater +
      "lights: [{type: point, position: [0, 0, 3], power_w: 12.566370614359172,"
      " spectrum: [[380, 1], [780, 1]]}]\n");
  const auto& lamp = std::get<LampDesc>(s.lights.at(0).light);
  // 11 bands of 20 nm = 220 nm of the 400 nm visible range.
  EXPECT_NEAR(lamp.intensity_w_sr.sum(), 220.0 / 400.0, 1e-6);
}

TEST(SceneLoader, SpotSolidAngleMatchesAHardCone) {
  LampDesc lamp;
  lamp.spot = true;
  lamp.inner_deg = lamp.outer_deg = 30.0;
  EXPECT_NEAR(lamp_solid_angle(lamp), 2 * M_PI * (1 - std::cos(M_PI / 6)), 1e-3);
  lamp.inner_deg = 20.0;
  const double omega = lamp_solid_angle(lamp);
  EXPECT_GT(omega, 2 * M_PI * (1 - std::cos(M_PI / 9)));
  EXPECT_LT(omega, 2 * M_PI * (1 - std::cos(M_PI / 6)));
}

TEST(SceneLoader, VehicleLightsFollowTheVehicle) {
  const SceneDesc s = load_scene_string(
      kDomain + kWater +
      "vehicle: {position: [1, 0, 2], yaw_deg: 90}\n"
      "lights: [{type: spot, mount: vehicle, offset: [0.5, 0, 0], aim: [0, 0, -1],"
      " outer_deg: 40, power_w: 10}]\n");
  const auto& lamp = std::get<LampDesc>(s.lights.at(0).light);
  const Vec3 p = world_position(lamp, s.vehicle);
  EXPECT_NEAR(p.x(), 1.0, 1e-12);  // yaw 90: vehicle forward is world +y
  EXPECT_NEAR(p.y(), 0.5, 1e-12);
  EXPECT_NEAR(p.z(), 2.0, 1e-12);
}

TEST(SceneLoader, ExampleScenesLoad) {
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(MURK_SOURCE_DIR "/scenes")) {
    if (entry.path().extension() != ".yaml") continue;
    ++n;
    try {
      const SceneDesc s = load_scene_file(entry.path().string());
      EXPECT_FALSE(s.lights.empty()) << entry.path();
    } catch (const SceneError& e) {
      ADD_FAILURE() << e.report();
    }
  }
  EXPECT_GE(n, 3);
}

TEST(SceneGeometry, RipplesAreSeededAndBounded) {
  HeightfieldDesc hf;
  hf.amplitude_m = 0.05;
  hf.wavelength_m = 0.5;
  hf.seed = 7;
  HeightfieldDesc other = hf;
  other.seed = 8;
  double max_h = 0.0, diff = 0.0;
  for (int i = 0; i < 1000; ++i) {
    const double x = 0.013 * i, y = 0.007 * i;
    const double h = hf.height_at(x, y);
    EXPECT_LE(std::abs(h), hf.amplitude_m + 1e-12) << "x=" << x;
    EXPECT_EQ(h, hf.height_at(x, y));  // deterministic
    max_h = std::max(max_h, std::abs(h));
    diff += std::abs(h - other.height_at(x, y));
  }
  EXPECT_GT(max_h, 0.5 * hf.amplitude_m);  // the ripples are really there
  EXPECT_GT(diff, 0.0);                    // and the seed changes them
}

TEST(SceneGeometry, RipplesSlopeIsTheHeightsDerivative) {
  HeightfieldDesc hf;
  hf.amplitude_m = 0.05;
  hf.wavelength_m = 0.5;
  hf.direction_deg = 30.0;
  hf.seed = 7;
  const double e = 1e-6;
  for (int i = 0; i < 200; ++i) {
    const double x = 0.031 * i, y = -0.017 * i;
    double hx, hy;
    EXPECT_EQ(hf.height_and_slope(x, y, hx, hy), hf.height_at(x, y));
    // Central differences, good to ~1e-9 here; the slopes are of order 0.6.
    EXPECT_NEAR(hx, (hf.height_at(x + e, y) - hf.height_at(x - e, y)) / (2 * e), 1e-6) << "x=" << x;
    EXPECT_NEAR(hy, (hf.height_at(x, y + e) - hf.height_at(x, y - e)) / (2 * e), 1e-6) << "y=" << y;
  }
}

TEST(SceneGeometry, PlumeProfiles) {
  PlumeDesc p;
  p.center = Vec3(1, 2, 0.5);
  p.radii = Vec3(2, 1, 0.5);
  p.concentration_g_m3 = 4.0;
  EXPECT_DOUBLE_EQ(p.concentration_at(p.center), 4.0);
  EXPECT_NEAR(p.concentration_at(Vec3(3, 2, 0.5)), 4.0 * std::exp(-0.5), 1e-12);  // one radius out
  p.profile = PlumeProfile::uniform;
  EXPECT_DOUBLE_EQ(p.concentration_at(Vec3(2.9, 2, 0.5)), 4.0);
  EXPECT_DOUBLE_EQ(p.concentration_at(Vec3(1, 3.1, 0.5)), 0.0);
}

TEST(SceneGeometry, PlumeColumnIsTheConcentrationsLineIntegral) {
  // Against a fine midpoint rule, for segments through, beside and far from
  // the plume, each shape and profile with a closed form.
  SplitMix64 rng(17);
  for (auto shape : {PlumeShape::ellipsoid, PlumeShape::box})
    for (auto profile : {PlumeProfile::gaussian, PlumeProfile::uniform}) {
      PlumeDesc p;
      p.shape = shape;
      p.profile = profile;
      p.center = Vec3(1, 0, 0.3);
      p.radii = Vec3(1.5, 1.0, 0.5);
      p.concentration_g_m3 = 5.0;
      for (int k = 0; k < 40; ++k) {
        const Vec3 a(8 * rng.uniform() - 4, 8 * rng.uniform() - 4, 4 * rng.uniform());
        const Vec3 b(8 * rng.uniform() - 4, 8 * rng.uniform() - 4, 4 * rng.uniform());
        const auto col = p.column(a, b);
        if (shape == PlumeShape::box && profile == PlumeProfile::gaussian) {
          EXPECT_FALSE(col.has_value());
          continue;
        }
        ASSERT_TRUE(col.has_value());
        const int n = 200000;
        double sum = 0.0;
        for (int i = 0; i < n; ++i) sum += p.concentration_at(a + (i + 0.5) / n * (b - a));
        const double expected = sum * (b - a).norm() / n;
        // The midpoint rule's error at a uniform profile's edges is one step's worth.
        const double tol = profile == PlumeProfile::uniform ? 4 * 5.0 * (b - a).norm() / n : 1e-9 + 1e-7 * expected;
        EXPECT_NEAR(*col, expected, tol) << "shape " << int(shape) << " profile " << int(profile) << " segment " << k;
      }
    }
}

TEST(SceneLoader, CablesCarryUniqueIds) {
  const std::string cables = "objects:\n"
                             "  - {type: cable, id: export-1, points: [[-4, 0, 0.05], [4, 0, 0.05]], radius: 0.05, albedo: 0.1}\n"
                             "  - {type: cable, points: [[0, -4, 0.05], [0, 4, 0.05]], radius: 0.05, albedo: 0.1}\n";
  const SceneDesc s = load_scene_string(kDomain + kWater + cables);
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(std::get<CableDesc>(s.objects[0].shape).id, "export-1");
  EXPECT_EQ(std::get<CableDesc>(s.objects[1].shape).id, "") << "an id is optional";
  const std::string twice = "objects:\n"
                            "  - {type: cable, id: a, points: [[-4, 0, 0.05], [4, 0, 0.05]], radius: 0.05, albedo: 0.1}\n"
                            "  - {type: cable, id: a, points: [[0, -4, 0.05], [0, 4, 0.05]], radius: 0.05, albedo: 0.1}\n";
  const auto e = errors_of(kDomain + kWater + twice);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].path, "objects[1].id");
  EXPECT_NE(e[0].message.find("repeats \"a\""), std::string::npos) << e[0].message;
}
