// Integrators: the classic step's order of operations, Dormand-Prince accuracy, located
// events, and convergence on the real maneuver (docs/model.md section 5).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "../support/reference.hpp"
#include "shipman/core/units.hpp"
#include "shipman/integrate/classic_euler.hpp"
#include "shipman/integrate/dopri5.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/prediction.hpp"

using namespace shipman;

TEST(ClassicEuler, OrderOfOperationsOfThe1965Step) {
  const StateVector x{10.0, 0.0, 0.0, 0.0, 5.0, -1.0};
  const StateVector n = classic_euler_step(x, 1.0, [](double, double, double) {
    return std::array<double, 3>{1.0, 2.0, 0.1};
  });
  EXPECT_DOUBLE_EQ(n[kU], 11.0);
  EXPECT_DOUBLE_EQ(n[kV], 2.0);
  EXPECT_DOUBLE_EQ(n[kR], 0.1);
  EXPECT_DOUBLE_EQ(n[kPsi], 0.1);  // heading from the NEW yaw rate
  // position from the new u, v and the new heading
  EXPECT_DOUBLE_EQ(n[kX0], 5.0 + 11.0 * std::cos(0.1) - 2.0 * std::sin(0.1));
  EXPECT_DOUBLE_EQ(n[kY0], -1.0 + 11.0 * std::sin(0.1) + 2.0 * std::cos(0.1));
}

TEST(DenseDopri5, HarmonicOscillatorAndDenseOutput) {
  // x'' = -x in components 0 and 1: x = cos t.
  DenseDopri5 s(1e-11, 1e-11, 0.5);
  const DenseDopri5::System f = [](const StateVector& x, StateVector& d, double) {
    d = {x[1], -x[0], 0, 0, 0, 0};
  };
  s.initialize({1, 0, 0, 0, 0, 0}, 0.0, 0.1);
  double worst = 0, worst_dense = 0;
  while (s.current_time() < 60) {
    const auto [t0, t1] = s.do_step(f);
    worst = std::max(worst, std::abs(s.current_state()[0] - std::cos(t1)));
    const double tm = 0.5 * (t0 + t1);
    worst_dense = std::max(worst_dense, std::abs(s.state_at(tm)[0] - std::cos(tm)));
  }
  EXPECT_LT(worst, 1e-8);
  EXPECT_LT(worst_dense, 1e-8);
}

namespace {

const ShipFile& mariner() {
  static const ShipFile f = load_ship_file(test::mariner_path());
  return f;
}

TurningParameters turn35(const PredictionOptions& o) {
  PredictionSpec spec;
  spec.turning_parameter_rudders = {units::rad(35.0)};
  return predict(mariner().ship, spec, o).turning_parameters.front().parameters;
}

}  // namespace

TEST(Simulator, AdaptiveLocatesTheHeadingEventExactly) {
  const Prediction p = predict(mariner().ship, [] {
    PredictionSpec s;
    s.turning_circle_rudders = {units::rad(-20.0)};
    s.turning_heading_change = units::rad(200.0);
    return s;
  }(), PredictionOptions{});
  const Trajectory& tr = p.turning_circles.front().run.trajectory;
  EXPECT_NEAR(units::deg(tr.back().x.psi), 200.0, 1e-7);  // the run ends exactly at the event
}

TEST(Convergence, ClassicStepConvergesAtFirstOrderToTheAdaptiveResult) {
  PredictionOptions accurate;
  accurate.integrator.rel_tol = accurate.integrator.abs_tol = 1e-11;
  const double reference = *turn35(accurate).tactical_diameter;
  double previous_error = 0;
  for (double dt : {0.5, 0.25, 0.125}) {
    PredictionOptions o;
    o.integrator.kind = IntegratorKind::Classic;
    o.integrator.classic_step = dt;
    // Interpolated events so that the comparison measures the integration error only.
    TurningParameters q = turn35(o);
    const double error = std::abs(*q.tactical_diameter - reference);
    if (previous_error > 0) {
      const double ratio = previous_error / error;
      EXPECT_GT(ratio, 1.6) << "dt " << dt;  // first order: halving dt halves the error
      EXPECT_LT(ratio, 2.6) << "dt " << dt;
    }
    previous_error = error;
  }
}

TEST(Convergence, DefaultIntegratorIsConvergedToACentimetre) {
  // Tightening the default tolerance (1e-9) tenfold, or halving the largest step, changes
  // every turning parameter by less than 1 cm and 1 ms, and the zig-zag overshoots by less
  // than 1e-4 deg.
  const PredictionOptions base;
  PredictionOptions tight = base;
  tight.integrator.rel_tol = tight.integrator.abs_tol = base.integrator.rel_tol / 10;
  PredictionOptions halved = base;
  halved.integrator.max_step = base.integrator.max_step / 2;
  PredictionSpec spec;
  spec.turning_parameter_rudders = {units::rad(10.0), units::rad(35.0)};
  spec.zigzags = {{units::rad(20.0), units::rad(20.0), -1, 550.0}};
  const Prediction a = predict(mariner().ship, spec, base);
  for (const PredictionOptions& other : {tight, halved}) {
    const Prediction b = predict(mariner().ship, spec, other);
    for (std::size_t i = 0; i < a.turning_parameters.size(); ++i) {
      const auto& p = a.turning_parameters[i].parameters;
      const auto& q = b.turning_parameters[i].parameters;
      EXPECT_NEAR(*p.advance_90, *q.advance_90, 0.01);
      EXPECT_NEAR(*p.transfer_90, *q.transfer_90, 0.01);
      EXPECT_NEAR(*p.tactical_diameter, *q.tactical_diameter, 0.01);
      EXPECT_NEAR(*p.max_advance, *q.max_advance, 0.01);
      EXPECT_NEAR(*p.max_transfer, *q.max_transfer, 0.01);
      EXPECT_NEAR(*p.time_90, *q.time_90, 0.001);
      EXPECT_NEAR(*p.time_180, *q.time_180, 0.001);
      EXPECT_NEAR(*p.steady_radius, *q.steady_radius, 0.01);
    }
    const auto& za = a.zigzags.front().measures.overshoots;
    const auto& zb = b.zigzags.front().measures.overshoots;
    ASSERT_EQ(za.size(), zb.size());
    for (std::size_t i = 0; i < za.size(); ++i) EXPECT_NEAR(units::deg(za[i]), units::deg(zb[i]), 1e-4);
  }
}

namespace {

// The MARINER's model and gear, straight ahead at its approach speed with the rudder at the
// prediction's initial angle.
struct MarinerRun {
  Prediction p = predict(mariner().ship, PredictionSpec{}, PredictionOptions{});
  HullModel model = prediction_model(p);
};

}  // namespace

// A measured rudder angle is replayed as the simulator's input, bypassing the steering gear
// (for identification from trial records). Replaying the gear's own schedule of a 35 deg turn
// reproduces the turn sample for sample with the classic step, which reads the rudder at the
// step ends only; the recorded rudder is the replayed angle.
TEST(Simulator, ReplayedRudderBypassesTheSteeringGear) {
  const MarinerRun m;
  IntegratorOptions classic;
  classic.kind = IntegratorKind::Classic;
  Simulator geared(m.model, mariner().ship.steering, classic);
  geared.reset(m.p.initial_state, m.p.initial_rudder);
  geared.order_rudder(units::rad(35.0));
  geared.run_until(300);
  RudderSchedule schedule(mariner().ship.steering, m.p.initial_rudder);
  schedule.order(0, units::rad(35.0));
  SteeringGear frozen = mariner().ship.steering;
  frozen.rate = 1e-6;  // the gear would hardly move: the replay, not the gear, must turn the ship
  Simulator replayed(m.model, frozen, classic);
  replayed.reset(m.p.initial_state, m.p.initial_rudder);
  replayed.replay_rudder([&](double t) { return schedule.angle(t); });
  replayed.run_until(300);
  const Trajectory &a = geared.trajectory(), &b = replayed.trajectory();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(b[i].rudder, schedule.angle(b[i].t));
    EXPECT_EQ(a[i].x.psi, b[i].x.psi) << "at t = " << a[i].t;
    EXPECT_EQ(a[i].x.y0, b[i].x.y0) << "at t = " << a[i].t;
  }
  EXPECT_LT(units::deg(b.back().x.psi), -90.0);  // it turned to port
}

// The fixed-step integrator is classical Runge-Kutta 4: on the MARINER turning from its
// straight course with the rudder held at 10 deg (a smooth input: the fixed steps do not cut
// at the gear's breakpoints), halving the step divides the heading error at 200 s (against
// the adaptive integrator at 1e-12) by 16, the fourth order.
TEST(Simulator, FixedStepRk4IsFourthOrder) {
  const MarinerRun m;
  auto heading = [&](IntegratorOptions o) {
    Simulator sim(m.model, mariner().ship.steering, o);
    sim.reset(m.p.initial_state, units::rad(10.0));
    sim.run_until(200);
    return sim.state().psi;
  };
  IntegratorOptions exact;
  exact.rel_tol = exact.abs_tol = 1e-13;
  exact.max_step = 0.25;
  const double reference = heading(exact);
  std::vector<double> errors;
  for (const double dt : {2.0, 1.0, 0.5}) {
    IntegratorOptions rk4;
    rk4.kind = IntegratorKind::FixedRk4;
    rk4.classic_step = dt;
    errors.push_back(std::abs(heading(rk4) - reference));
  }
  std::printf("RK4 heading error at 200 s, dt 2 / 1 / 0.5 s: %.3e %.3e %.3e rad; ratios %.2f %.2f\n", errors[0],
              errors[1], errors[2], errors[0] / errors[1], errors[1] / errors[2]);
  for (std::size_t i = 0; i + 1 < errors.size(); ++i) {
    EXPECT_GT(errors[i] / errors[i + 1], 12.0) << "halving " << i;
    EXPECT_LT(errors[i] / errors[i + 1], 20.0) << "halving " << i;
  }
}
