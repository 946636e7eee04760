// Properties that must hold whatever the data (the house style: docs/conventions.md): mirror symmetry,
// rotation invariance, straight running, plant independence of the path, and
// cross-checks between independent computations of the same steady turn.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "../support/reference.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/prediction.hpp"

using namespace shipman;

namespace {

ShipData mariner() { return load_ship_file(test::mariner_path()).ship; }

ShipData symmetric_mariner() {
  ShipData s = mariner();
  s.model_as<AbkowitzData>()->coefficients[Coef::Y0] = 0;
  s.model_as<AbkowitzData>()->coefficients[Coef::N0] = 0;
  return s;
}

PredictionOptions classic() { return classic_1965_options(); }

PredictionSpec turns(std::vector<double> degrees) {
  PredictionSpec spec;
  for (double d : degrees) spec.turning_parameter_rudders.push_back(units::rad(d));
  return spec;
}

}  // namespace

class Mirror : public ::testing::TestWithParam<IntegratorKind> {};

TEST_P(Mirror, PortAndStarboardTurnsMirrorWhenY0AndN0AreZero) {
  PredictionOptions o;
  o.integrator.kind = GetParam();
  const Prediction p = predict(symmetric_mariner(), turns({10, 35}), o);
  EXPECT_EQ(p.initial_rudder, 0.0);
  for (std::size_t i = 0; i + 1 < p.turning_parameters.size(); i += 2) {
    const auto& port = p.turning_parameters[i].run.trajectory;
    const auto& stbd = p.turning_parameters[i + 1].run.trajectory;
    ASSERT_EQ(port.size(), stbd.size());
    for (std::size_t k = 0; k < port.size(); ++k) {
      EXPECT_DOUBLE_EQ(port[k].t, stbd[k].t);
      EXPECT_DOUBLE_EQ(port[k].x.x0, stbd[k].x.x0);
      EXPECT_DOUBLE_EQ(port[k].x.y0, -stbd[k].x.y0);
      EXPECT_DOUBLE_EQ(port[k].x.psi, -stbd[k].x.psi);
      EXPECT_DOUBLE_EQ(port[k].x.u, stbd[k].x.u);
    }
  }
}

TEST_P(Mirror, ZigzagsStartedToEitherSideMirror) {
  PredictionOptions o;
  o.integrator.kind = GetParam();
  PredictionSpec spec;
  spec.zigzags = {{units::rad(20.0), units::rad(20.0), -1, 550}, {units::rad(20.0), units::rad(20.0), 1, 550}};
  const Prediction p = predict(symmetric_mariner(), spec, o);
  const auto& a = p.zigzags[0];
  const auto& b = p.zigzags[1];
  ASSERT_EQ(a.measures.overshoots.size(), b.measures.overshoots.size());
  for (std::size_t i = 0; i < a.measures.overshoots.size(); ++i)
    EXPECT_NEAR(a.measures.overshoots[i], b.measures.overshoots[i], 1e-12);
  ASSERT_EQ(a.run.execute_times.size(), b.run.execute_times.size());
  for (std::size_t i = 0; i < a.run.execute_times.size(); ++i)
    EXPECT_NEAR(a.run.execute_times[i], b.run.execute_times[i], 1e-9);
}

INSTANTIATE_TEST_SUITE_P(BothIntegrators, Mirror,
                         ::testing::Values(IntegratorKind::Classic, IntegratorKind::Adaptive));

TEST(Properties, AsymmetryMakesPortAndStarboardDiffer) {
  // The published MARINER has Y0, N0 != 0: page 4's port and starboard rows differ.
  const Prediction p = predict(mariner(), turns({35}), classic());
  EXPECT_GT(*p.turning_parameters[0].parameters.advance_90 - *p.turning_parameters[1].parameters.advance_90, 10.0);
}

TEST(Properties, StartHeadingRotatesTheTrackAndChangesNothingElse) {
  const ShipData ship = mariner();
  Prediction p = predict(ship, {}, PredictionOptions{});
  const HullModel model = prediction_model(p);
  ManeuverContext ctx;
  ctx.model = &model;
  ctx.gear = ship.steering;
  ctx.initial_rudder = p.initial_rudder;
  ctx.initial = {ship.approach_speed, 0, 0, 0, 0, 0};
  const TurningRun a = run_turning_circle(ctx, units::rad(-25), units::rad(200), 2000);
  const double theta = units::rad(37.0);
  ctx.initial.psi = theta;
  const TurningRun b = run_turning_circle(ctx, units::rad(-25), units::rad(200), 2000);
  const State ea = a.trajectory.back().x, eb = b.trajectory.back().x;
  EXPECT_NEAR(a.trajectory.back().t, b.trajectory.back().t, 1e-6);
  EXPECT_NEAR(eb.psi - theta, ea.psi, 1e-9);
  EXPECT_NEAR(eb.u, ea.u, 1e-9);
  EXPECT_NEAR(eb.v, ea.v, 1e-9);
  const double c = std::cos(theta), s = std::sin(theta);
  EXPECT_NEAR(c * ea.x0 - s * ea.y0, eb.x0, 1e-5);
  EXPECT_NEAR(s * ea.x0 + c * ea.y0, eb.y0, 1e-5);
}

TEST(Properties, StraightRunningStaysStraight) {
  ShipData ship = symmetric_mariner();
  ship.model_as<AbkowitzData>()->propulsion.reset();
  ship.model_as<AbkowitzData>()->coefficients[Coef::XU] = -120e-5;  // no X0: the approach is an equilibrium
  for (auto kind : {IntegratorKind::Classic, IntegratorKind::Adaptive}) {
    PredictionOptions o;
    o.integrator.kind = kind;
    const Prediction p = predict(ship, {}, o);
    const HullModel model = prediction_model(p);
    ManeuverContext ctx;
    ctx.model = &model;
    ctx.gear = ship.steering;
    ctx.integrator = o.integrator;
    ctx.initial = {ship.approach_speed, 0, 0, 0, 0, 0};
    const TurningRun r = run_turning_circle(ctx, 0.0, 1.0, 1000);
    const State e = r.trajectory.back().x;
    EXPECT_EQ(e.v, 0.0);
    EXPECT_EQ(e.r, 0.0);
    EXPECT_EQ(e.y0, 0.0);
    EXPECT_NEAR(e.u, ship.approach_speed, 1e-12);
    EXPECT_NEAR(e.x0, ship.approach_speed * 1000, 1e-6);
  }
}

TEST(Properties, PathIsNearlyIndependentOfThePlantWhenYduAndNduAreZero) {
  // The report's finding (section 10): trajectories are independent of the plant.
  // In this model the path depends on the plant only through the rudder rate in time and
  // the udot terms; measured (docs/maneuvers.md): advance, tactical diameter and radius of
  // the 35 deg turns differ by under 1 ft (0.06 % of L) between turbine, diesel and
  // constant rpm. Asserted: 0.2 % of L.
  ShipData turbine = mariner();
  ShipData diesel = mariner();
  ShipData constant = mariner();
  diesel.model_as<AbkowitzData>()->propulsion->plant.torque_exponent = 0;
  constant.model_as<AbkowitzData>()->propulsion->plant.constant_rpm = true;
  constant.model_as<AbkowitzData>()->propulsion->max_extrapolation = 0.1;  // constant rpm at 7 kn needs J = 0.39
  const double L = turbine.particulars.length_between_perpendiculars;
  const auto base = predict(turbine, turns({35}), PredictionOptions{}).turning_parameters[0].parameters;
  for (const ShipData* other : {&diesel, &constant}) {
    const Prediction p = predict(*other, turns({35}), PredictionOptions{});
    const auto q = p.turning_parameters[0].parameters;
    EXPECT_NEAR(*q.advance_90, *base.advance_90, 0.002 * L);
    EXPECT_NEAR(*q.tactical_diameter, *base.tactical_diameter, 0.002 * L);
    EXPECT_NEAR(*q.steady_radius, *base.steady_radius, 0.002 * L);
    // ... while the speed loss is not independent at all.
    EXPECT_GT(std::abs(*q.steady_speed - *base.steady_speed), 0.05);
  }
}

TEST(CrossCheck, SteadyTurnEqualsTheEquilibriumOfTheModel) {
  // Solve f1 = f2 = f3 = 0 for (u, v, r) at 35 deg by Newton; compare with the end of a
  // long simulated turn.
  const ShipData ship = mariner();
  PredictionSpec spec = turns({35});
  spec.turning_heading_change = units::rad(3000.0);  // long enough for the speed to settle
  const Prediction p = predict(ship, spec, PredictionOptions{});
  const HullModel model = prediction_model(p);
  const double delta = units::rad(35.0);
  const State end = p.turning_parameters[0].run.trajectory.back().x;
  Eigen::Vector3d x(end.u * 1.05, end.v * 0.9, end.r * 0.9);
  for (int it = 0; it < 50; ++it) {
    auto g = [&](const Eigen::Vector3d& y) {
      const auto a = model.accelerations(y(0), y(1), y(2), delta);
      return Eigen::Vector3d(a[0], a[1], a[2]);
    };
    Eigen::Matrix3d J;
    const Eigen::Vector3d g0 = g(x);
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d h = x;
      const double step = 1e-7 * std::max(1e-3, std::abs(x(k)));
      h(k) += step;
      J.col(k) = (g(h) - g0) / step;
    }
    x -= J.lu().solve(g0);
  }
  EXPECT_NEAR(x(0), end.u, 2e-4);
  EXPECT_NEAR(x(1), end.v, 2e-4);
  EXPECT_NEAR(x(2), end.r, 1e-6);
}

TEST(CrossCheck, FirstSpiralStepEqualsTheTurningCircleAtTheSameRudder) {
  const ShipData ship = mariner();
  PredictionSpec spec = turns({25});
  spec.spiral = standard_1965_spec().spiral;
  const Prediction p = predict(ship, spec, PredictionOptions{});
  const auto& first = p.spiral->points.front();
  ASSERT_NEAR(units::deg(first.rudder), 25.0, 1e-12);
  const State end = p.turning_parameters[0].run.trajectory.back().x;
  EXPECT_NEAR(units::deg(first.steady_yaw_rate), units::deg(end.r), 2e-4);
  EXPECT_NEAR(first.speed, end.speed(), 2e-3);
}

TEST(Spiral, StableShipHasNoLoopAndUnstableHullShowsOne) {
  auto loop_width = [](const ShipData& ship) {
    const Prediction p = predict(ship, [] {
      PredictionSpec s;
      s.spiral = standard_1965_spec().spiral;
      return s;
    }(), PredictionOptions{});
    // Largest difference in yaw rate between the down and up sweeps at one rudder angle.
    const auto& pts = p.spiral->points;
    const std::size_t n = pts.size();
    double width = 0;
    for (std::size_t i = 0; i < n / 2; ++i) {
      const auto& down = pts[i];
      const auto& up = pts[n - 1 - i];
      EXPECT_NEAR(down.rudder, up.rudder, 1e-12);
      width = std::max(width, std::abs(units::deg(down.steady_yaw_rate - up.steady_yaw_rate)));
    }
    return width;
  };
  EXPECT_LT(loop_width(mariner()), 0.01);
  for (const auto& row : test::reference_table("stability_variants.csv")) {
    if (row.at("variant").find("unstable") == std::string::npos) continue;
    ShipData ship = mariner();
    ship.model_as<AbkowitzData>()->coefficients[Coef::YV] = test::num(row, "YV_1e5") * 1e-5;
    ship.model_as<AbkowitzData>()->coefficients[Coef::NV] = test::num(row, "NV_1e5") * 1e-5;
    ship.model_as<AbkowitzData>()->coefficients[Coef::YR] = test::num(row, "YR_minus_m_1e5") * 1e-5;
    ship.model_as<AbkowitzData>()->coefficients[Coef::NR] = test::num(row, "NR_minus_mxG_1e5") * 1e-5;
    EXPECT_GT(loop_width(ship), 0.2) << "stability_variants.csv " << row.at("variant");
  }
}
