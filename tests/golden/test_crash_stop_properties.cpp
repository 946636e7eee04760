// Properties of the crash stop that do not need a reference ship (docs/stopping-validation.md,
// sections 3-5): RK4 convergence of the MARINER's turbine stop, port/starboard mirror
// symmetry of the reversing propeller's side force, the four-quadrant propeller's first
// quadrant against the Oosterveld & van Oossanen (1975) B-series polynomials, the diesel's
// reversal sequence, and the MARINER's track reach against published ranges.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <numbers>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "b_series_polynomials.hpp"
#include "shipman/io/propeller_library.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/maneuver/rudder.hpp"
#include "shipman/model/hull_model.hpp"
#include "shipman/prediction.hpp"
#include "shipman/stopping/crash_stop.hpp"

namespace shipman {
namespace {

std::string mariner_path() { return std::string(SHIPMAN_SOURCE_DIR) + "/data/ships/mariner.toml"; }

// The MARINER's crash stop as a prediction runs it (its approach equilibrium and
// neutral rudder), with `edit` applied to its [stopping] data: test-local overrides.
struct MarinerStop {
  ShipFile file = load_ship_file(mariner_path());
  Prediction prediction;
  HullModel hull;
  explicit MarinerStop(const std::function<void(ShipData&)>& edit = {})
      : prediction(run(file, edit)), hull(prediction_model(prediction)) {}
  static Prediction run(ShipFile& file, const std::function<void(ShipData&)>& edit) {
    if (edit) edit(file.ship);
    PredictionSpec spec;
    spec.crash_stop = true;
    return predict(file.ship, spec, PredictionOptions{});
  }
  CrashStopRun stop(double time_step) const {
    ManeuverContext ctx;
    ctx.model = &hull;
    ctx.gear = file.ship.steering;
    ctx.initial = prediction.initial_state;
    ctx.initial_rudder = prediction.initial_rudder;
    CrashStopOptions options;
    options.time_step = time_step;
    return run_crash_stop(ctx, *file.ship.stopping, options);
  }
  double length() const { return hull.length(); }
};

// ---------------------------------------------------------------------------------------
// (a) Convergence. RK4's global error falls as dt^4 for a smooth right-hand side, but the
// stop's is not smooth: the turbine's torque limit is a min() in n, the blend a smoothstep
// (C1) in u, the cross-flow drag |s| s, and the end is located on the last step's Hermite
// cubic. Measured (docs/stopping-validation.md section 4.1): the head reach changes by
// 0.9 mm, 0.5 mm, 0.3 mm as the default step halves three times, ratios -2.0 and 1.8, not 16.
// What is asserted is what holds: the change at the default step is below 1e-5 of the reach,
// and the finest change is smaller than the coarsest.
TEST(CrashStopProperties, TurbineStopHeadReachConvergesAsTheStepHalves) {
  const MarinerStop m;
  const double dt = crash_stop_time_step(StoppingModel(m.hull, *m.file.ship.stopping), {});
  const auto a = m.stop(dt), b = m.stop(dt / 2), c = m.stop(dt / 4), d = m.stop(dt / 8);
  ASSERT_TRUE(a.measures.stopped && b.measures.stopped && c.measures.stopped && d.measures.stopped);
  const double e1 = a.measures.head_reach - b.measures.head_reach, e2 = b.measures.head_reach - c.measures.head_reach,
               e3 = c.measures.head_reach - d.measures.head_reach;
  std::printf("MARINER turbine stop, dt = %g s: head reach %.10g / %.10g / %.10g / %.10g m; "
              "differences %.3e %.3e %.3e, ratios %.2f %.2f; time to stop %.8g / %.8g s\n",
              dt, a.measures.head_reach, b.measures.head_reach, c.measures.head_reach, d.measures.head_reach, e1, e2,
              e3, e1 / e2, e2 / e3, a.measures.time_to_stop, d.measures.time_to_stop);
  EXPECT_LT(std::abs(e1), 1e-5 * a.measures.head_reach);
  EXPECT_LT(std::abs(e3), std::abs(e1));
  EXPECT_NEAR(a.measures.time_to_stop, d.measures.time_to_stop, 1e-5 * d.measures.time_to_stop);
}

// The diesel stop is not asserted to converge: its shaft reversal moved 409.85 / 410.35 /
// 411.18 / 411.72 s at dt, dt/2, dt/4, dt/8 (brake below 60 % of n0), the differences not
// falling; docs/stopping-validation.md section 4.1 reports it as an open problem.

// ---------------------------------------------------------------------------------------
// (b) Mirror symmetry: with Y0 = N0 = 0 (the MARINER's asymmetry removed) the hull is
// symmetric, so the side force s and -s give mirrored tracks, and s = 0 a straight stop.
TEST(CrashStopProperties, SideForceOfEitherSignGivesMirroredStops) {
  auto symmetric = [](double side) {
    return [side](ShipData& s) {
      s.model_as<AbkowitzData>()->coefficients[Coef::Y0] = 0;
      s.model_as<AbkowitzData>()->coefficients[Coef::N0] = 0;
      s.stopping->hull.propeller_side_force = side;
    };
  };
  const MarinerStop port(symmetric(0.04)), starboard(symmetric(-0.04)), none(symmetric(0));
  const double dt = 0.25;
  const auto p = port.stop(dt), s = starboard.stop(dt), n = none.stop(dt);
  ASSERT_TRUE(p.measures.stopped && s.measures.stopped && n.measures.stopped);
  std::printf("side force +-0.04: lateral deviation %.6g / %.6g m, heading change %.6g / %.6g deg, head reach %.6g / "
              "%.6g m; none: %.3g m\n",
              p.measures.lateral_deviation, s.measures.lateral_deviation, p.measures.heading_change * 180 / std::numbers::pi,
              s.measures.heading_change * 180 / std::numbers::pi, p.measures.head_reach, s.measures.head_reach,
              n.measures.lateral_deviation);
  EXPECT_GT(std::abs(p.measures.lateral_deviation), 1.0);  // the side force does something
  EXPECT_NEAR(p.measures.lateral_deviation, -s.measures.lateral_deviation, 1e-9 * std::abs(p.measures.lateral_deviation) + 1e-9);
  EXPECT_NEAR(p.measures.heading_change, -s.measures.heading_change, 1e-9 * std::abs(p.measures.heading_change) + 1e-12);
  EXPECT_NEAR(p.measures.head_reach, s.measures.head_reach, 1e-9 * p.measures.head_reach);
  EXPECT_NEAR(p.measures.time_to_stop, s.measures.time_to_stop, 1e-9 * p.measures.time_to_stop);
  EXPECT_NEAR(n.measures.lateral_deviation, 0, 1e-9);
  EXPECT_NEAR(n.measures.heading_change, 0, 1e-12);
  // The track is integrated as a state of its own: equal to the head reach to integration accuracy.
  EXPECT_NEAR(n.measures.track_reach, n.measures.head_reach, 1e-7 * n.measures.head_reach);
  // A right-handed screw backing pushes the stern to port: the bow swings to starboard.
  EXPECT_GT(p.measures.heading_change, 0);
}

// ---------------------------------------------------------------------------------------
// (c) The four-quadrant series in the first quadrant against the open-water polynomials of
// the same series (Oosterveld & van Oossanen 1975, Rn = 2e6): B4-70 at P/D 0.8, 1.0, 1.2
// over J in [0, 0.9 P/D]. Tolerance 8 % of K_T(0) and 12 % of K_Q(0): the worst of all the
// bundled screws in tests/golden/reference/b_series_4q_check.py (7.1 % for K_T, B3-65;
// 9.6 % for K_Q outside the B4-70 P/D 0.6 suspect). The two are different fits of the
// same open-water tests (Roddy et al. fit the four-quadrant data, Oosterveld & van
// Oossanen the first quadrant), so they agree only this well.
TEST(CrashStopProperties, FourQuadrantFirstQuadrantMatchesTheBSeriesPolynomials) {
  const FourQuadrantSeries* series = bundled_four_quadrant_library().find("B4-70");
  ASSERT_NE(series, nullptr);
  for (double pd : {0.8, 1.0, 1.2}) {
    const auto c = at_pitch_ratio(*series, pd);
    ASSERT_TRUE(c.has_value());
    const FourQuadrantPropeller prop(*c, 1.0);
    const double kt0 = test::b_series_polynomial(test::kBSeriesKt, 0, pd, 0.70, 4);
    const double kq0 = test::b_series_polynomial(test::kBSeriesKq, 0, pd, 0.70, 4);
    double dkt = 0, dkq = 0;
    for (int i = 0; i <= 180; ++i) {
      const double j = 0.9 * pd * i / 180;
      dkt = std::max(dkt, std::abs(prop.kt(j) - test::b_series_polynomial(test::kBSeriesKt, j, pd, 0.70, 4)));
      dkq = std::max(dkq, std::abs(prop.kq(j) - test::b_series_polynomial(test::kBSeriesKq, j, pd, 0.70, 4)));
    }
    std::printf("B4-70 P/D %.1f: KT(0) series %.4f polynomial %.4f, max|dKT| %.4f = %.1f %% of KT(0); "
                "10KQ(0) %.4f / %.4f, max|d10KQ| %.4f = %.1f %%\n",
                pd, prop.kt(0), kt0, dkt, 100 * dkt / kt0, 10 * prop.kq(0), 10 * kq0, 10 * dkq, 100 * dkq / kq0);
    EXPECT_LT(dkt, 0.08 * kt0) << "P/D " << pd;
    EXPECT_LT(dkq, 0.12 * kq0) << "P/D " << pd;
  }
}

// The C++ copy of the polynomial table equals the check script's (both transcribed once).
TEST(CrashStopProperties, BSeriesPolynomialTableMatchesTheCheckScript) {
  std::ifstream in(std::string(SHIPMAN_SOURCE_DIR) + "/tests/golden/reference/b_series_4q_check.py");
  ASSERT_TRUE(in);
  std::stringstream text;
  text << in.rdbuf();
  const std::string script = text.str();
  auto terms_of = [&](const std::string& name) {
    const auto start = script.find(name + " = [");
    const auto end = script.find("]\n", start);
    const std::string block = script.substr(start, end - start);
    const std::regex tuple(R"(\(\s*([-+0-9.eE]+),\s*(\d),\s*(\d),\s*(\d),\s*(\d)\))");
    std::vector<test::BSeriesTerm> out;
    for (auto it = std::sregex_iterator(block.begin(), block.end(), tuple); it != std::sregex_iterator(); ++it)
      out.push_back({std::stod((*it)[1]), std::stoi((*it)[2]), std::stoi((*it)[3]), std::stoi((*it)[4]),
                     std::stoi((*it)[5])});
    return out;
  };
  auto same = [](const std::vector<test::BSeriesTerm>& a, const auto& b) {
    ASSERT_EQ(a.size(), std::size(b));
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].c, b[i].c) << i;
      EXPECT_EQ(a[i].s, b[i].s) << i;
      EXPECT_EQ(a[i].t, b[i].t) << i;
      EXPECT_EQ(a[i].u, b[i].u) << i;
      EXPECT_EQ(a[i].v, b[i].v) << i;
    }
  };
  same(terms_of("KT_TERMS"), test::kBSeriesKt);
  same(terms_of("KQ_TERMS"), test::kBSeriesKq);
  EXPECT_EQ(std::size(test::kBSeriesKt), 39u);
  EXPECT_EQ(std::size(test::kBSeriesKq), 47u);
}

// ---------------------------------------------------------------------------------------
// (d) The diesel's reversal: fuel cut over 5 s, coasting, the air brake below 30 % of n0,
// the shaft at rest, 5 s of starting air, then fuel astern, in that order and each once.
TEST(CrashStopProperties, DieselPhasesFollowInOrderAndTheShaftReversesAfterTheBrake) {
  const MarinerStop m([](ShipData& s) {
    auto& e = s.stopping->engine;
    e.kind = EngineKind::Diesel;
    e.diesel = DieselData{5, 0.30, 0.25, 5, 0.30, 0.80, 1.0};
    e.rated_power.reset();  // rated at the approach: the brake's 0.30 is of n0
    e.rated_revolutions.reset();
  });
  const auto run = m.stop(0.1);
  ASSERT_TRUE(run.measures.stopped) << run.result.message;
  const double n0 = run.measures.approach_revolutions;
  std::vector<EnginePhase> order;
  std::vector<double> starts;
  const Trajectory& tr = run.trajectory;
  for (std::size_t i = 0; i < tr.size(); ++i)
    if (order.empty() || engine_phase_at(tr, i) != order.back()) {
      order.push_back(engine_phase_at(tr, i));
      starts.push_back(tr[i].t);
    }
  const std::vector<EnginePhase> expected{EnginePhase::Reversing, EnginePhase::Coasting, EnginePhase::Braking,
                                          EnginePhase::Starting, EnginePhase::Astern};
  ASSERT_EQ(order, expected);
  std::printf("diesel phases start at %.1f / %.1f / %.1f / %.1f / %.1f s; shaft reversal %.1f s; stopped %.1f s\n",
              starts[0], starts[1], starts[2], starts[3], starts[4], run.measures.shaft_reversal_time.value_or(-1),
              run.measures.time_to_stop);
  EXPECT_NEAR(starts[1], 5, 0.1 + 1e-9);             // fuel off over 5 s
  EXPECT_NEAR(starts[4] - starts[3], 5, 0.1 + 1e-9); // the restart delay
  for (std::size_t i = 0; i < tr.size(); ++i) {
    const double n = tr.column(i, kColumnRevolutions);
    if (engine_phase_at(tr, i) == EnginePhase::Coasting) {
      EXPECT_GT(n, 0.30 * n0 - 1e-3 * n0);
    }
    if (engine_phase_at(tr, i) == EnginePhase::Braking) {
      EXPECT_LE(n, 0.30 * n0 + 1e-3 * n0);
      EXPECT_GT(n, -1e-3 * n0);
    }
  }
  ASSERT_TRUE(run.measures.shaft_reversal_time.has_value());
  EXPECT_GT(*run.measures.shaft_reversal_time, starts[2]);  // after the brake is applied
  EXPECT_NEAR(*run.measures.shaft_reversal_time, starts[3], 0.1 + 1e-9);  // braking ends at n = 0
  EXPECT_LT(tr.column(tr.size() - 1, kColumnRevolutions), 0);  // running astern at the end
}

// ---------------------------------------------------------------------------------------
// (d') The turbine's two phases: reversing while the steam valves move (reversal_time, 10 s
// for the MARINER), astern from then on; the step is cut at 10 s, so the change is sampled
// there and not up to a step (0.104 s) late.
TEST(CrashStopProperties, TurbineIsReversingForItsReversalTimeThenAstern) {
  const MarinerStop m;
  const auto run = m.stop(0.104);
  ASSERT_TRUE(run.measures.stopped) << run.result.message;
  const double t_r = m.file.ship.stopping->engine.turbine.reversal_time;
  ASSERT_EQ(t_r, 10.0);
  std::vector<EnginePhase> order;
  double astern_from = -1;
  for (std::size_t i = 0; i < run.trajectory.size(); ++i) {
    const EnginePhase phase = engine_phase_at(run.trajectory, i);
    const double t = run.trajectory[i].t;
    if (order.empty() || phase != order.back()) {
      order.push_back(phase);
      if (phase == EnginePhase::Astern) astern_from = t;
    }
    if (t < t_r - 1e-9) EXPECT_EQ(phase, EnginePhase::Reversing) << "at t = " << t;
  }
  EXPECT_EQ(order, (std::vector<EnginePhase>{EnginePhase::Reversing, EnginePhase::Astern}));
  EXPECT_NEAR(astern_from, t_r, 1e-6);

  // Steam reversed at once (reversal_time 0): astern from the first sample.
  const MarinerStop at_once([](ShipData& s) { s.stopping->engine.turbine.reversal_time = 0; });
  const auto sudden = at_once.stop(0.104);
  ASSERT_TRUE(sudden.measures.stopped) << sudden.result.message;
  for (std::size_t i = 0; i < sudden.trajectory.size(); ++i)
    EXPECT_EQ(engine_phase_at(sudden.trajectory, i), EnginePhase::Astern) << "at t = " << sudden.trajectory[i].t;
  EXPECT_LT(sudden.measures.track_reach, run.measures.track_reach);  // the astern torque from t = 0
}

// ---------------------------------------------------------------------------------------
// (e) Informative: the MARINER's own open-water K_T at its approach advance ratio against
// the B4-70 series at P/D 0.96 the stop uses. Not a validation: the MARINER's screw is not
// a B-series screw (A_E/A_0 0.52 against 0.70). Measured: J = 0.80, K_T 0.143 (table)
// against 0.108 (series), -24 %; the series' J0 is near 0.99 for this P/D, so the
// approach point lies on its steep, low-thrust end and n0 is higher than the table's.
// Asserted: the approach the stop computes is a self-propulsion point of the series
// (net thrust = R(u0)), and the difference is printed for docs/stopping-validation.md.
TEST(CrashStopProperties, MarinerFourQuadrantApproachAndItsOpenWaterTable) {
  const MarinerStop m;
  const StoppingModel model(m.hull, *m.file.ship.stopping);
  const auto& p = m.file.ship.stopping->propeller;
  const double u0 = model.approach_speed(), n0 = model.approach().revolutions;
  const double j = (1 - p.wake_fraction) * u0 / (n0 * p.diameter);
  const FourQuadrantPropeller prop(p.coefficients, p.diameter);
  const auto& ow = m.file.ship.model_as<AbkowitzData>()->propulsion->open_water;
  double kt_table = NAN;
  for (std::size_t i = 0; i + 1 < ow.J.size(); ++i)
    if (j >= ow.J[i] && j <= ow.J[i + 1]) kt_table = ow.KT[i] + (ow.KT[i + 1] - ow.KT[i]) * (j - ow.J[i]) / (ow.J[i + 1] - ow.J[i]);
  ASSERT_FALSE(std::isnan(kt_table)) << "J = " << j;
  const double kt_4q = prop.kt(j);
  std::printf("MARINER approach J = %.4f, n0 = %.4f rev/s (%.1f rpm): KT open-water table %.4f, B4-70 P/D %.2f "
              "series %.4f (%+.1f %%)\n",
              j, n0, 60 * n0, kt_table, p.pitch_ratio, kt_4q, 100 * (kt_4q / kt_table - 1));
  const double net = p.count * (1 - p.thrust_deduction) * model.propeller_thrust(u0, n0);
  EXPECT_NEAR(net, model.resistance(u0), 1e-9 * model.resistance(u0));
  // The series' thrust is K_T(J) rho n^2 D^4 (four_quadrant.hpp).
  const double rho = m.file.ship.stopping->water_density;
  EXPECT_NEAR(model.propeller_thrust(u0, n0), kt_4q * rho * n0 * n0 * std::pow(p.diameter, 4),
              1e-9 * model.propeller_thrust(u0, n0));
}

// ---------------------------------------------------------------------------------------
// 5. Plausibility: the MARINER's track reach from 15 kn against published ranges. Cockcroft
// & Lameijer, A Guide to the Collision Avoidance Rules, Rule 8 commentary: stopping
// distances are "between 5 and 15 ship lengths according to speed, displacement, type of
// engine". The test asserts that band; the narrower 6-10 L for a steam-turbine cargo ship
// of about 16,000 t is a judgement, not a published figure (docs/stopping-validation.md).
// The sensitivities: less astern power stops longer (more is capped by the torque limit),
// more shaft inertia longer.
TEST(CrashStopProperties, MarinerTrackReachLiesInThePublishedRangeAndRespondsToPowerAndInertia) {
  const MarinerStop base;
  ASSERT_TRUE(base.prediction.crash_stop && base.prediction.crash_stop->measures.stopped);
  const double length = base.length();
  const double reach = base.prediction.crash_stop->measures.track_reach / length;
  auto reach_with = [&](const std::function<void(StoppingData&)>& edit) {
    const MarinerStop m([&](ShipData& s) { edit(*s.stopping); });
    EXPECT_TRUE(m.prediction.crash_stop && m.prediction.crash_stop->measures.stopped);
    return m.prediction.crash_stop->measures.track_reach / length;
  };
  const double j0 = base.file.ship.stopping->engine.shaft_inertia;
  const double p03 = reach_with([](StoppingData& d) { d.engine.turbine.astern_power = 0.30; });
  const double p05 = reach_with([](StoppingData& d) { d.engine.turbine.astern_power = 0.50; });
  const double jhalf = reach_with([&](StoppingData& d) { d.engine.shaft_inertia = 0.5 * j0; });
  const double jtwice = reach_with([&](StoppingData& d) { d.engine.shaft_inertia = 2 * j0; });
  std::printf("MARINER track reach %.3f L (time %.1f s); astern power 0.30: %.3f L, 0.50: %.3f L; "
              "shaft inertia x0.5: %.3f L, x2: %.3f L\n",
              reach, base.prediction.crash_stop->measures.time_to_stop, p03, p05, jhalf, jtwice);
  EXPECT_GE(reach, 5.0);
  EXPECT_LE(reach, 15.0);
  EXPECT_GT(p03, reach);
  // Above 0.40 the astern torque limit (0.60 of the approach torque) binds: no gain.
  EXPECT_LE(p05, reach + 1e-9);
  EXPECT_LE(jhalf, reach + 1e-9);
  EXPECT_GE(jtwice, reach - 1e-9);
}

// ---------------------------------------------------------------------------------------
// (f) The stop's rudder is moved by the ship's steering gear, as every maneuver's rudder is
// (one simulator, one rudder schedule: maneuver/rudder.hpp). With a servo gear it approaches
// the order exponentially after the rate-limited phase; a constant-rate ramp, which the stop
// used whatever the gear, would have arrived earlier and differs by degrees while the servo
// closes the last rate x T of the travel.
TEST(CrashStopProperties, TheRudderFollowsTheServoSteeringGear) {
  const double order = 20 * std::numbers::pi / 180;
  const MarinerStop m([&](ShipData& s) {
    s.steering.model = SteeringModel::Servo;
    s.steering.servo_time_constant = 4.0;
    s.stopping->rudder = order;
  });
  const auto run = m.stop(0.104);
  ASSERT_TRUE(run.measures.stopped) << run.result.message;
  const SteeringGear& gear = m.file.ship.steering;
  RudderSchedule servo(gear, m.prediction.initial_rudder);
  servo.order(0, order);
  SteeringGear ramp_gear = gear;
  ramp_gear.model = SteeringModel::ConstantRate;
  RudderSchedule ramp(ramp_gear, m.prediction.initial_rudder);
  ramp.order(0, order);
  double largest_gap = 0;
  for (const Sample& s : run.trajectory.samples()) {
    EXPECT_NEAR(s.rudder, servo.angle(s.t), 1e-12) << "at t = " << s.t;
    EXPECT_NEAR(s.rudder_rate, servo.rate(s.t), 1e-12) << "at t = " << s.t;
    largest_gap = std::max(largest_gap, std::abs(s.rudder - ramp.angle(s.t)));
  }
  EXPECT_GT(largest_gap, 1.0 * std::numbers::pi / 180);  // the servo's lag behind the ramp
  EXPECT_NEAR(run.trajectory.back().rudder, order, 1e-3 * order);  // there by the end of the stop
}

}  // namespace
}  // namespace shipman
