#include "murk/core/optics/jerlov.h"

#include <gtest/gtest.h>

#include <cmath>

#include "murk/core/optics/water_iop.h"

using namespace murk::optics;
using murk::spectral::Wavelengths;

namespace {
WaterIop preset_at(const std::string& name, double nm) {
  WaterDesc d;
  d.kind = WaterKind::preset;
  d.preset = name;
  const std::vector<double> one{nm};
  return make_water_iop(d, Wavelengths(one));
}
}  // namespace

TEST(Jerlov, SpotValuesOfTheKdTable) {
  // Jerlov 1976 Table XXVII: type IB, K_d(450) = 0.036 1/m, K_d(550) = 0.072 1/m;
  // the measured preset is the same type.
  for (const char* name : {"jerlov_ib", "jerlov_ib_measured"}) {
    const auto ib = jerlov_kd_table(name);
    EXPECT_NEAR(murk::spectral::interpolate(ib, 450.0), 0.036, 1e-12) << name;
    EXPECT_NEAR(murk::spectral::interpolate(ib, 550.0), 0.072, 1e-12) << name;
  }
  EXPECT_TRUE(jerlov_kd_table("coastal").nm.empty());
}

TEST(Jerlov, IssueSeventeensFiguresAreGone) {
  // Issue 17: jerlov_7c had b = 9.2 and a = 0.74 at 450 nm against S&M's 3.3 and 0.542.
  const WaterIop w = preset_at("jerlov_7c", 450.0);
  EXPECT_NEAR(w.sigma_s[0], 3.3, 1e-9);
  EXPECT_NEAR(w.sigma_a[0], 0.542, 1e-9);
}

TEST(Jerlov, TypesGrowMoreTurbidInOrder) {
  // a + b_b (what K_d follows) at 500 nm grows from type to type.
  for (const auto& order : {std::vector<std::string>{"jerlov_i", "jerlov_ia", "jerlov_ib", "jerlov_ii", "jerlov_iii"},
                            std::vector<std::string>{"jerlov_1c", "jerlov_3c", "jerlov_5c", "jerlov_7c", "jerlov_9c"}}) {
    double last = 0.0;
    for (const auto& name : order) {
      const WaterIop w = preset_at(name, 500.0);
      const double k = w.sigma_a[0] + w.sigma_bs()[0];
      EXPECT_GT(k, last) << name;
      last = k;
    }
  }
}

TEST(Jerlov, PetzoldPresetsMatchHisMeasurements) {
  for (const char* name : {"clear_ocean", "coastal", "turbid_harbor"}) {
    PetzoldMeasurement m{};
    ASSERT_TRUE(petzold_measurement(name, m)) << name;
    const WaterIop w = preset_at(name, m.nm);
    EXPECT_NEAR(w.sigma_a[0], m.a, 1e-6 * m.a) << name;
    EXPECT_NEAR(w.sigma_s[0], m.b, 1e-6 * m.b) << name;
    EXPECT_EQ(find_water_preset(name)->iops, nullptr) << name << " is a bio-optical mix";
  }
}

TEST(Jerlov, EveryPresetIsPhysical) {
  const Wavelengths wl = Wavelengths::range(380.0, 760.0, 20.0);
  for (const auto& name : water_preset_names()) {
    WaterDesc d;
    d.kind = WaterKind::preset;
    d.preset = name;
    const WaterIop w = make_water_iop(d, wl);
    for (int b = 0; b < wl.size(); ++b) {
      EXPECT_GT(w.sigma_a[b], 0.0) << name << " band " << b;
      EXPECT_GT(w.sigma_s[b], 0.0) << name << " band " << b;
      EXPECT_GT(w.albedo()[b], 0.0) << name;
      EXPECT_LT(w.albedo()[b], 1.0) << name;
      const double bbf = w.backscatter_fraction()[b];
      EXPECT_GT(bbf, 0.0183 * 0.9) << name;  // at least the particles' share
      EXPECT_LE(bbf, 0.5 + 1e-12) << name;   // at most pure water's
    }
  }
}
