#include "murk/core/optics/published_iops.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iterator>

#include "murk/core/optics/jerlov.h"
#include "murk/core/optics/pure_water.h"
#include "murk/core/optics/tables/solonenko_mobley_2015_tables.h"
#include "murk/core/optics/tables/williamson_hollins_2022_tables.h"
#include "murk/core/optics/water_iop.h"

using namespace murk::optics;
using murk::spectral::Wavelengths;

namespace {

// A preset's a and b at exactly these wavelengths (one band per wavelength).
WaterIop preset_at(const std::string& name, const std::vector<double>& nm) {
  WaterDesc d;
  d.kind = WaterKind::preset;
  d.preset = name;
  return make_water_iop(d, Wavelengths(nm));
}

// Issue 17's acceptance: within 2 % of the published table at every tabulated
// wavelength in 400-700 nm. The presets interpolate the table linearly, so at
// its own wavelengths they should equal it to rounding; 2 % is the stated bar.
constexpr double kTableTolerance = 0.02;

void expect_matches(const std::string& preset, const double* table_nm, std::size_t n, const double* a,
                    const double* b) {
  std::vector<double> nm;
  std::vector<std::size_t> row;
  for (std::size_t i = 0; i < n; ++i)
    if (table_nm[i] >= 400.0 && table_nm[i] <= 700.0) {
      nm.push_back(table_nm[i]);
      row.push_back(i);
    }
  const WaterIop w = preset_at(preset, nm);
  for (std::size_t k = 0; k < nm.size(); ++k) {
    const int band = static_cast<int>(k);
    // A NaN cell has no published a (the printed row is corrupt); nothing to meet.
    if (!std::isnan(a[row[k]])) {
      EXPECT_NEAR(w.sigma_a[band], a[row[k]], kTableTolerance * a[row[k]]) << preset << " a at " << nm[k] << " nm";
    }
    EXPECT_NEAR(w.sigma_s[band], b[row[k]], kTableTolerance * b[row[k]]) << preset << " b at " << nm[k] << " nm";
  }
}

}  // namespace

TEST(PublishedIops, JerlovPresetsAreSolonenkoMobleysTable) {
  const char* presets[10] = {"jerlov_i",  "jerlov_ia", "jerlov_ib", "jerlov_ii", "jerlov_iii",
                             "jerlov_1c", "jerlov_3c", "jerlov_5c", "jerlov_7c", "jerlov_9c"};
  for (int k = 0; k < 10; ++k)
    expect_matches(presets[k], murk::optics::tables::kSM2015WavelengthsNm,
                   std::size(murk::optics::tables::kSM2015WavelengthsNm), murk::optics::tables::kSM2015A[k],
                   murk::optics::tables::kSM2015B[k]);
}

TEST(PublishedIops, MeasuredPresetsAreWilliamsonHollinsTable) {
  const char* presets[6] = {"jerlov_ib_measured", "jerlov_ii_measured", "jerlov_iii_measured",
                            "jerlov_1c_measured", "jerlov_3c_measured", "jerlov_5c_measured"};
  for (int k = 0; k < 6; ++k)
    expect_matches(presets[k], murk::optics::tables::kWH2022WavelengthsNm,
                   std::size(murk::optics::tables::kWH2022WavelengthsNm), murk::optics::tables::kWH2022A[k],
                   murk::optics::tables::kWH2022B[k]);
}

TEST(PublishedIops, PureWaterIsNotCountedTwice) {
  // The tables are total IOPs. Type I at 600 nm is almost pure water: a = 0.228
  // against Pope & Fry's 0.2224; adding pure water again would double it.
  const WaterIop w = preset_at("jerlov_i", {600.0});
  EXPECT_NEAR(w.sigma_a[0], 0.228, 1e-9);
  EXPECT_LT(w.sigma_a[0], 1.1 * pure_water_absorption(600.0)) << "pure water added to a total a";
}

TEST(PublishedIops, EveryTableHoldsItsOwnWaterTermAndPureWater) {
  // b's water share must fit inside b (the particles' share is b - b_w >= 0),
  // and a total a cannot fall below pure water by more than the sources'
  // different pure-water spectra (S&M average three, W&H use Buiteveld 1994;
  // murk's is Pope & Fry, whose 0.624 at 700 nm is 7 % above S&M's total a of
  // the clearest types there): 10 % bounds that gap.
  for (IopSource s : {IopSource::solonenko_mobley_2015, IopSource::williamson_hollins_2022})
    for (const auto& type : published_types(s)) {
      const PublishedIops* p = published_iops(s, type);
      ASSERT_NE(p, nullptr);
      for (std::size_t i = 0; i < p->b.nm.size(); ++i) {
        EXPECT_LE(water_scattering_at(*p, p->b.nm[i]), p->b.value[i] * 1.001) << type << " at " << p->b.nm[i];
        if (p->a.nm[i] >= 400.0) {
          EXPECT_GT(p->a.value[i], 0.90 * pure_water_absorption(p->a.nm[i])) << type << " at " << p->a.nm[i];
        }
        EXPECT_FALSE(std::isnan(p->a.value[i])) << type << " at " << p->a.nm[i];
      }
    }
}

TEST(PublishedIops, CorruptRowsSayWhatStandsInstead) {
  const PublishedIops* p = published_iops(IopSource::solonenko_mobley_2015, "5C");
  ASSERT_NE(p, nullptr);
  const IopValue a = absorption_at(*p, 650.0);
  EXPECT_NEAR(a.value, 0.367, 1e-12);  // Williamson & Hollins' substitute
  EXPECT_NE(a.note.find("substitute"), std::string::npos) << a.note;
  EXPECT_TRUE(absorption_at(*p, 500.0).note.empty());
  EXPECT_NE(absorption_at(*p, 510.0).note.find("interpolated"), std::string::npos);
}

TEST(PublishedIops, BeyondTheTableTheWaterFollowsItsOwnLaw) {
  // Past 700 nm pure water's absorption climbs steeply; holding a at its 700 nm
  // value would make red bands too clear. 9C: a(700) = 0.651, b(700) = 2.07.
  const PublishedIops* p = published_iops(IopSource::solonenko_mobley_2015, "9C");
  ASSERT_NE(p, nullptr);
  const IopValue a750 = absorption_at(*p, 750.0);
  EXPECT_NEAR(a750.value - pure_water_absorption(750.0), 0.651 - pure_water_absorption(700.0), 1e-9);
  EXPECT_GT(a750.value, 3.0 * 0.651);
  EXPECT_FALSE(a750.note.empty());
  const double b750 = scattering_at(*p, 750.0).value;
  EXPECT_NEAR(b750, 2.07 - water_scattering_at(*p, 700.0) + water_scattering_at(*p, 750.0), 1e-9);
  // Where a source's a falls below murk's pure water (type I at 700 nm: 0.582
  // against Pope & Fry's 0.624), nothing negative is carried on.
  const PublishedIops* clear = published_iops(IopSource::solonenko_mobley_2015, "I");
  EXPECT_NEAR(absorption_at(*clear, 750.0).value, pure_water_absorption(750.0), 1e-12);
}

TEST(PublishedIops, ParticlesScatterLikePetzoldsAverageParticle) {
  // Type 9C is nearly all particles: its b_b/b is Petzold's (S&M's HydroLight
  // phase) plus the water term's share at pure water's 0.5.
  const WaterIop w = preset_at("jerlov_9c", {500.0});
  const PublishedIops* p = published_iops(IopSource::solonenko_mobley_2015, "9C");
  const double b = 3.67, b_w = water_scattering_at(*p, 500.0);
  EXPECT_NEAR(w.backscatter_fraction()[0],
              (0.5 * b_w + PhaseFunction::petzold().backscatter_fraction() * (b - b_w)) / b, 1e-6);
  // Type I is mostly water: its b_b/b is near pure water's 0.5.
  const WaterIop clear = preset_at("jerlov_i", {500.0});
  EXPECT_GT(clear.backscatter_fraction()[0], 0.3);
}
