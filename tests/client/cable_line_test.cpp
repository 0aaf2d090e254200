#include <gtest/gtest.h>

#include <numbers>

#include "murk/client/tracker/cable_line.h"

using murk::tracker::CableLine;
using murk::tracker::line_angle_between;

TEST(CableLine, ThroughTwoPointsContainsThemAndPointsFromAToB) {
  const cv::Point2d o(160, 120), a(10, 50), b(300, 200);
  const CableLine l = CableLine::through(a, b, o);
  EXPECT_NEAR(l.signed_distance(a), 0.0, 1e-9);
  EXPECT_NEAR(l.signed_distance(b), 0.0, 1e-9);
  EXPECT_GT(l.along(b), l.along(a));
  EXPECT_NEAR(std::abs(l.rho), std::abs((o - a).cross(b - a)) / cv::norm(b - a), 1e-9);
}

TEST(CableLine, AHalfTurnIsTheSameLine) {
  const CableLine l{{0, 0}, 12.0, 0.3};
  const CableLine w = l.wrapped_near(0.3 + std::numbers::pi);
  EXPECT_NEAR(w.theta, 0.3 + std::numbers::pi, 1e-12);
  EXPECT_NEAR(w.rho, -12.0, 1e-12);
  for (double t : {-50.0, 0.0, 80.0}) EXPECT_NEAR(w.signed_distance(l.at(t)), 0.0, 1e-9);
  EXPECT_NEAR(line_angle_between(0.1, 0.1 + std::numbers::pi), 0.0, 1e-12);
  EXPECT_NEAR(line_angle_between(0.0, 0.5 * std::numbers::pi), 0.5 * std::numbers::pi, 1e-12);
  EXPECT_NEAR(line_angle_between(0.1, std::numbers::pi - 0.1), 0.2, 1e-12);
}

TEST(CableLine, ClipsToARectangle) {
  const CableLine vertical{{0, 0}, 50.0, 0.0};  // x = 50
  const auto span = vertical.clip(0, 0, 100, 80);
  ASSERT_TRUE(span.has_value());
  EXPECT_NEAR(vertical.at(span->first).y, 0.0, 1e-9);
  EXPECT_NEAR(vertical.at(span->second).y, 80.0, 1e-9);
  EXPECT_FALSE(CableLine({0, 0}, 150.0, 0.0).clip(0, 0, 100, 80).has_value());
  const CableLine diagonal = CableLine::through({0, 0}, {100, 80}, {50, 40});
  const auto d = diagonal.clip(0, 0, 100, 80);
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(d->second - d->first, std::hypot(100, 80), 1e-9);
}
