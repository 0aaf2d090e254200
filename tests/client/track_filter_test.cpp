// The Kalman filter on (rho, theta): it learns a steady drift and predicts
// it, its uncertainty grows without measurements, and the gate rejects a
// measurement far from the prediction.
#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "murk/client/tracker/track_filter.h"

using namespace murk::tracker;

TEST(TrackFilter, LearnsASteadyDriftAndPredictsIt) {
  const TrackParams p;
  TrackFilter f(p, 320.0);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 1.0);
  const cv::Point2d o(160, 120);
  auto truth = [&](double t) { return CableLine{o, -30.0 + 20.0 * t, 0.1 + 0.05 * t}; };  // 20 px/s, 0.05 rad/s
  f.start(truth(0.0), 0.0);
  for (int i = 1; i <= 30; ++i) {
    const double t = 0.1 * i;
    f.predict(t);
    CableLine m = truth(t);
    m.rho += 1.5 * noise(rng);
    m.theta += 0.01 * noise(rng);
    ASSERT_LT(f.distance2(m), p.gate) << "t=" << t;
    f.correct(m);
  }
  // Half a second ahead without measurements.
  f.predict(3.5);
  EXPECT_NEAR(f.line().rho, truth(3.5).rho, 3.0);
  EXPECT_NEAR(f.line().theta, truth(3.5).theta, 0.02);
  const double s_before = f.offset_sigma();
  f.predict(4.0);
  EXPECT_GT(f.offset_sigma(), s_before) << "uncertainty must grow without measurements";
}

TEST(TrackFilter, GateRejectsAFarMeasurementAndAcceptsAHalfTurn) {
  const TrackParams p;
  TrackFilter f(p, 320.0);
  const cv::Point2d o(160, 120);
  f.start({o, 10.0, 0.05}, 0.0);
  for (int i = 1; i <= 5; ++i) {
    f.predict(0.1 * i);
    f.correct({o, 10.0, 0.05});
  }
  f.predict(0.6);
  EXPECT_LT(f.distance2({o, 10.0, 0.05}), 1.0);
  EXPECT_LT(f.distance2({o, -10.0, 0.05 + std::numbers::pi}), 1.0) << "the same line, the other way round";
  EXPECT_GT(f.distance2({o, 80.0, 0.05}), p.gate);
  EXPECT_GT(f.distance2({o, 10.0, 0.5}), p.gate);
}
