#include "murk/core/solver/quadrature.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace murk::solver;

namespace {
std::vector<Quadrature> all_sets() {
  std::vector<Quadrature> q;
  for (int n = 2; n <= 16; n += 2) q.push_back(level_symmetric(n));
  for (auto [p, a] : {std::pair{2, 4}, {4, 8}, {8, 16}, {16, 32}, {24, 8}}) q.push_back(product_set(p, a));
  return q;
}
}  // namespace

TEST(Quadrature, WeightsSumToFourPi) {
  for (const auto& q : all_sets()) {
    EXPECT_NEAR(q.integrate([](const Eigen::Vector3d&) { return 1.0; }), 4 * M_PI, 1e-6) << q.name;
    for (const auto& o : q.ordinates) {
      EXPECT_NEAR(o.omega.norm(), 1.0, 1e-12) << q.name;
      EXPECT_GT(o.weight, 0.0) << q.name;
    }
  }
}

TEST(Quadrature, LevelSymmetricHasNTimesNPlus2Directions) {
  for (int n = 2; n <= 16; n += 2) EXPECT_EQ(level_symmetric(n).size(), std::size_t(n * (n + 2))) << "S" << n;
  EXPECT_THROW(level_symmetric(7), std::invalid_argument);
  EXPECT_THROW(product_set(3, 8), std::invalid_argument);
}

TEST(Quadrature, LowMomentsAreExact) {
  // Odd moments vanish by symmetry; the second moment of any axis is 4 pi / 3 and,
  // from S4 (product sets from 4 polar nodes) up, the fourth is 4 pi / 5.
  for (const auto& q : all_sets()) {
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_NEAR(q.integrate([&](const Eigen::Vector3d& w) { return w[axis]; }), 0.0, 1e-9) << q.name;
      EXPECT_NEAR(q.integrate([&](const Eigen::Vector3d& w) { return w[axis] * w[axis] * w[axis]; }), 0.0, 1e-9)
          << q.name;
    }
    for (int axis = 0; axis < 3; ++axis)
      EXPECT_NEAR(q.integrate([&](const Eigen::Vector3d& w) { return w[axis] * w[axis]; }), 4 * M_PI / 3, 1e-6)
          << q.name << " axis " << axis;
    if (q.name != "S2" && q.name != "product 2x4") {
      EXPECT_NEAR(q.integrate([](const Eigen::Vector3d& w) { return std::pow(w.z(), 4); }), 4 * M_PI / 5, 1e-5)
          << q.name;
    }
  }
}

TEST(Quadrature, OctantReflectionsMapTheSetOntoItself) {
  for (const auto& q : all_sets()) {
    for (const auto& o : q.ordinates) {
      for (int axis = 0; axis < 3; ++axis) {
        Eigen::Vector3d r = o.omega;
        r[axis] = -r[axis];
        bool found = false;
        for (const auto& p : q.ordinates)
          if ((p.omega - r).norm() < 1e-9 && std::abs(p.weight - o.weight) < 1e-12) found = true;
        EXPECT_TRUE(found) << q.name << ": no mirror of an ordinate in axis " << axis;
      }
    }
  }
}

TEST(Quadrature, HalfRangeSetIntegratesEachHemisphereExactly) {
  // The upper hemisphere's moments of mu: 2 pi / (k + 1), exact up to k = polar - 1
  // for Gauss-Legendre on [0, 1]; full-range nodes are not exact even for the
  // planar irradiance of a uniform sky (k = 1): that was the probes' +0.3 %.
  for (int polar : {4, 8, 16}) {
    const Quadrature q = half_range_product_set(polar, 2 * polar);
    EXPECT_NEAR(q.integrate([](const Eigen::Vector3d&) { return 1.0; }), 4 * M_PI, 1e-9) << q.name;
    for (int k = 0; k < polar; ++k) {
      const double up = q.integrate([&](const Eigen::Vector3d& w) { return w.z() > 0 ? std::pow(w.z(), k) : 0.0; });
      EXPECT_NEAR(up, 2 * M_PI / (k + 1), 1e-9) << q.name << " moment " << k;
    }
  }
  const Quadrature full = product_set(16, 32);
  const double e_down = full.integrate([](const Eigen::Vector3d& w) { return w.z() > 0 ? w.z() : 0.0; });
  EXPECT_GT(std::abs(e_down / M_PI - 1.0), 1e-3) << "full-range Gauss-Legendre is exact for a uniform sky's flux";
}

TEST(Quadrature, TheFewestAzimuthsCarryTheOrder) {
  for (int l = 0; l <= 15; ++l) {
    const int az = product_set_azimuths(l);
    EXPECT_EQ(az % 4, 0) << l;
    EXPECT_GE(product_set_sh_order(64, az), l) << l << ": " << az << " azimuths";
    EXPECT_LT(product_set_sh_order(64, az - 4), l) << l << ": " << az - 4 << " would do";
  }
}
