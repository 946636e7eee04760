// Analysis on synthetic trajectories with known answers (the house style: docs/conventions.md).

#include <gtest/gtest.h>

#include <cmath>

#include "shipman/analysis/trajectory_analysis.hpp"

using namespace shipman;

namespace {

constexpr double kPi = 3.141592653589793;

/// A circle of radius R at speed U turning to starboard from the origin, the rudder held at `rudder`.
Trajectory circle(double R, double U, double dt, double t_end, double rudder = -0.6) {
  Trajectory tr;
  const double w = U / R;
  for (double t = 0; t <= t_end + 1e-9; t += dt) {
    Sample s;
    s.t = t;
    s.rudder = rudder;
    const double psi = w * t;
    s.x = {U, 0, w, psi, R * std::sin(psi), R * (1 - std::cos(psi))};
    s.xdot = {0, 0, 0, w, U * std::cos(psi), U * std::sin(psi)};
    tr.push(s);
  }
  return tr;
}

}  // namespace

TEST(TurningAnalysis, CircleOfRadiusR) {
  const double R = 500, U = 5;
  const Trajectory tr = circle(R, U, 2.0, 2 * kPi * R / U * 1.3);
  const TurningParameters p = turning_parameters(tr, -0.6, EventLocation::Interpolated);
  EXPECT_NEAR(*p.advance_90, R, 1e-4);
  EXPECT_NEAR(*p.transfer_90, R, 1e-4);
  EXPECT_NEAR(*p.tactical_diameter, 2 * R, 1e-4);
  EXPECT_NEAR(*p.max_advance, R, 1e-4);
  EXPECT_NEAR(*p.max_transfer, 2 * R, 1e-4);
  EXPECT_NEAR(*p.time_90, kPi / 2 * R / U, 1e-6);
  EXPECT_NEAR(*p.time_180, kPi * R / U, 1e-6);
  EXPECT_NEAR(*p.steady_radius, R, 1e-9);
  EXPECT_NEAR(*p.steady_drift, 0, 1e-12);
  // At the first sample reached the events are late by less than a step.
  const TurningParameters q = turning_parameters(tr, -0.6, EventLocation::FirstSample);
  EXPECT_GE(*q.time_90, *p.time_90);
  EXPECT_LT(*q.time_90 - *p.time_90, 2.0);
}

TEST(TurningAnalysis, ATurnWhoseRudderNeverReachedItsCommandMeasuresNothing) {
  const double R = 500, U = 5;
  const Trajectory tr = circle(R, U, 2.0, 2 * kPi * R / U * 1.3, 0.0);  // the rudder stayed at 0
  const TurningParameters p = turning_parameters(tr, -0.6, EventLocation::Interpolated);
  EXPECT_FALSE(p.rudder_arrival);
  EXPECT_FALSE(p.time_90);
  EXPECT_FALSE(p.advance_90);
  EXPECT_FALSE(p.tactical_diameter);
  EXPECT_FALSE(p.max_advance);
  EXPECT_FALSE(p.steady_radius);
  const TurningParameters q = turning_parameters(circle(R, U, 2.0, 2 * kPi * R / U * 1.3), -0.6,
                                                 EventLocation::Interpolated);
  ASSERT_TRUE(q.rudder_arrival);
  EXPECT_EQ(*q.rudder_arrival, 0.0);
}

TEST(TurningAnalysis, EventsNotReachedAreEmpty) {
  const Trajectory tr = circle(500, 5, 2.0, 100);  // 57 deg only
  const TurningParameters p = turning_parameters(tr, -0.6, EventLocation::Interpolated);
  EXPECT_FALSE(p.time_90);
  EXPECT_FALSE(p.advance_90);
  EXPECT_FALSE(p.tactical_diameter);
}

TEST(ZigzagAnalysis, SinusoidalHeading) {
  // psi = A sin(w t), psi_c = 20 deg, A = 30 deg: overshoots of 10 deg, period 2 pi / w.
  const double A = 30 * kPi / 180, w = 2 * kPi / 300, psic = 20 * kPi / 180;
  Trajectory tr;
  for (double t = 0; t <= 800; t += 1.0) {
    Sample s;
    s.t = t;
    s.x.u = 5;
    s.x.psi = A * std::sin(w * t);
    s.x.r = A * w * std::cos(w * t);
    s.xdot[kPsi] = s.x.r;
    s.xdot[kR] = -A * w * w * std::sin(w * t);
    s.xdot[kX0] = 5;
    tr.push(s);
  }
  const double t1 = std::asin(psic / A) / w;
  const std::vector<double> executes = {0, t1, kPi / w + t1, 2 * kPi / w + t1};
  const ZigzagMeasures m = zigzag_measures(tr, executes, psic, EventLocation::Interpolated);
  ASSERT_EQ(m.overshoots.size(), 3u);
  for (double o : m.overshoots) EXPECT_NEAR(o * 180 / kPi, 10.0, 1e-6);
  EXPECT_NEAR(*m.period, 2 * kPi / w, 1e-9);
  EXPECT_NEAR(m.overshoot_times[0], kPi / 2 / w, 1e-3);
  EXPECT_NEAR(m.reach_times[0], t1, 1e-12);
}
