#include "murk/core/spectral/band_vector.h"

#include <gtest/gtest.h>

using namespace murk::spectral;

TEST(Wavelengths, DefaultIsElevenBandsFrom400To600) {
  const Wavelengths wl = Wavelengths::default_bands();
  ASSERT_EQ(wl.size(), 11);
  for (int i = 0; i < 11; ++i) {
    EXPECT_DOUBLE_EQ(wl[i], 400.0 + 20.0 * i);
    EXPECT_NEAR(wl.width(i), 20.0, 1e-12) << "band " << i;
  }
  EXPECT_DOUBLE_EQ(wl.lower_edge(0), 390.0);
  EXPECT_DOUBLE_EQ(wl.upper_edge(10), 610.0);
}

TEST(Wavelengths, UnevenBandsSplitHalfway) {
  const std::vector<double> c{450, 500, 600};
  const Wavelengths wl(c);
  EXPECT_DOUBLE_EQ(wl.upper_edge(0), 475.0);
  EXPECT_DOUBLE_EQ(wl.lower_edge(2), 550.0);
  EXPECT_DOUBLE_EQ(wl.lower_edge(0), 425.0);
  EXPECT_DOUBLE_EQ(wl.upper_edge(2), 650.0);
}

TEST(Wavelengths, RejectsNonIncreasingBands) {
  const std::vector<double> c{450, 440};
  EXPECT_THROW(Wavelengths{c}, std::invalid_argument);
  EXPECT_THROW(Wavelengths{std::vector<double>{}}, std::invalid_argument);
}

TEST(Wavelengths, RejectsBandsWhoseFirstEdgeIsNotPositive) {
  // 200 and 700 nm put the first edge at 200 - 250 = -50 nm, where no
  // spectrum can be integrated; 400 and 700 put it at 250 nm.
  EXPECT_THROW(Wavelengths{std::vector<double>({200, 700})}, std::invalid_argument);
  EXPECT_NO_THROW(Wavelengths{std::vector<double>({400, 700})});
}

TEST(BandVector, ElementwiseArithmetic) {
  BandVector a(3, 2.0), b(3, 0.5);
  b[2] = 4.0;
  const BandVector c = a * b + 1.0;
  EXPECT_DOUBLE_EQ(c[0], 2.0);
  EXPECT_DOUBLE_EQ(c[2], 9.0);
  EXPECT_DOUBLE_EQ((a / b)[2], 0.5);
  EXPECT_DOUBLE_EQ(c.sum(), 2.0 + 2.0 + 9.0);
  EXPECT_DOUBLE_EQ(c.max_value(), 9.0);
  EXPECT_THROW(a += BandVector(2, 1.0), std::invalid_argument);
}

TEST(SpectralTable, BandAverageIsExactForLinearPieces) {
  // f = nm on [400, 600]: the mean over a band is its centre.
  SpectralTable t{{300, 700}, {300, 700}};
  const Wavelengths wl = Wavelengths::default_bands();
  const BandVector avg = band_average(t, wl);
  for (int i = 0; i < wl.size(); ++i) EXPECT_NEAR(avg[i], wl[i], 1e-9) << "band " << i;
  // A kink inside a band: |nm - 500| averaged over [490, 510] is 5.
  SpectralTable v{{400, 500, 600}, {100, 0, 100}};
  EXPECT_NEAR(band_average(v, wl)[5], 5.0, 1e-12);
}
