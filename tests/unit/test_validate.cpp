// Validation in the library (issue 10, item 2): a ship, maneuvers or options built in code
// are checked by the same functions as the files and the CLI, and predict() refuses bad
// ones with an InputError naming the key.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "../support/reference.hpp"
#include "shipman/core/errors.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/names.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/model/validate.hpp"
#include "shipman/prediction.hpp"
#include "shipman/work_estimate.hpp"
#include <cmath>

using namespace shipman;

namespace {

ShipData mariner() { return load_ship_file(test::mariner_path()).ship; }

/// The message of the InputError predict() throws, "" when it runs.
std::string predict_error(const ShipData& ship, const PredictionSpec& spec = {}, const PredictionOptions& o = {}) {
  try {
    (void)predict(ship, spec, o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool has_key(const std::vector<InputProblem>& problems, const std::string& key) {
  for (const auto& p : problems)
    if (p.key == key) return true;
  return false;
}

}  // namespace

TEST(Validate, MarinerAndItsManeuversAreValid) {
  const ShipFile f = load_ship_file(test::mariner_path());
  EXPECT_TRUE(validate(f.ship).empty());
  EXPECT_TRUE(validate(f.maneuvers, f.ship).empty());
  EXPECT_TRUE(validate(PredictionOptions{}).empty());
  EXPECT_TRUE(validate(classic_1965_options()).empty());
}

TEST(Validate, PredictRefusesASingularMassMatrix) {
  ShipData ship = mariner();
  // YVDOT NRDOT - YRDOT NVDOT = 0: the sway-yaw block is singular.
  ship.model_as<AbkowitzData>()->coefficients[Coef::YRDOT] = ship.model_as<AbkowitzData>()->coefficients[Coef::YVDOT];
  ship.model_as<AbkowitzData>()->coefficients[Coef::NVDOT] = ship.model_as<AbkowitzData>()->coefficients[Coef::NRDOT];
  const std::string m = predict_error(ship);
  EXPECT_NE(m.find("coefficients.YRDOT: the sway-yaw mass matrix must be positive definite"), std::string::npos) << m;
  // A diagonal term <= 0, named by its key.
  ship = mariner();
  ship.model_as<AbkowitzData>()->coefficients[Coef::NRDOT] = -ship.model_as<AbkowitzData>()->coefficients[Coef::NRDOT];
  const std::string n = predict_error(ship);
  EXPECT_NE(n.find("coefficients.NRDOT: NRDOT = Iz' - Nrdot' must be positive"), std::string::npos) << n;
}

TEST(Validate, TheRigidBodyOfHydrodynamicOnlyCoefficients) {
  // rigid_body = "separate" needs m', x'G, I'z; x'G is a ratio and must lie in the hull.
  ShipData ship = mariner();
  ship.model_as<AbkowitzData>()->rigid_body.terms = RigidBodyTerms::Separate;
  ship.model_as<AbkowitzData>()->rigid_body.iz.reset();  // the MARINER file's iz_prime, informational there
  const std::string missing = predict_error(ship);
  for (const char* key : {"model.mass_prime: missing", "model.xg_prime: missing", "model.iz_prime: missing"})
    EXPECT_NE(missing.find(key), std::string::npos) << missing;
  ship.model_as<AbkowitzData>()->rigid_body.mass = 798e-5;
  ship.model_as<AbkowitzData>()->rigid_body.iz = 39.2e-5;
  ship.model_as<AbkowitzData>()->rigid_body.xg = -2300;  // -0.023 typed in the coefficients' scale 1e-5
  const std::string outside = predict_error(ship);
  EXPECT_NE(outside.find("model.xg_prime: x'G = xG/L must lie within the hull"), std::string::npos) << outside;
  // The mass terms are then m' less the hydrodynamic ones: the MARINER's XUDOT 840e-5 is
  // m' + 42e-5, so as a hydrodynamic X'udot it leaves m' - XUDOT < 0.
  ship.model_as<AbkowitzData>()->rigid_body.xg = -0.023;
  EXPECT_NE(predict_error(ship).find("coefficients.XUDOT: m' - XUDOT"), std::string::npos);
}

TEST(Validate, PredictRefusesARudderRateOfZero) {
  ShipData ship = mariner();
  ship.steering.rate = 0;
  const std::string m = predict_error(ship);
  EXPECT_NE(m.find("steering.rate: must be positive, found 0 rad/s"), std::string::npos) << m;
  EXPECT_EQ(m.find("wrong sign"), std::string::npos) << m;
}

TEST(Validate, EveryProblemIsReportedAtOnce) {
  ShipData ship = mariner();
  ship.steering.rate = -1;
  ship.steering.time_lag = -2;
  ship.approach_speed = 0;
  ship.model_as<AbkowitzData>()->coefficients[Coef::XUDOT] = 0;
  const auto problems = validate(ship);
  EXPECT_TRUE(has_key(problems, "steering.rate"));
  EXPECT_TRUE(has_key(problems, "steering.time_lag"));
  EXPECT_TRUE(has_key(problems, "approach.speed"));
  EXPECT_TRUE(has_key(problems, "coefficients.XUDOT"));
  for (const auto& p : problems) EXPECT_EQ(p.line, 0);
}

TEST(Validate, ManeuversAgainstTheSteeringGear) {
  const ShipData ship = mariner();
  PredictionSpec spec;
  spec.turning_circle_rudders = {units::rad(60.0)};
  spec.pull_out_rudders = {0.0};
  spec.zigzags.push_back({units::rad(20.0), 0.0, -1, 550});
  const auto problems = validate(spec, ship);
  EXPECT_TRUE(has_key(problems, "maneuvers.turning_circle_rudder_deg[0]"));
  EXPECT_TRUE(has_key(problems, "maneuvers.pull_out_rudder_deg[0]"));
  EXPECT_TRUE(has_key(problems, "maneuvers.zigzag[0].heading_deg"));
  const std::string m = predict_error(ship, spec);
  EXPECT_NE(m.find("maneuvers.turning_circle_rudder_deg[0]: rudder angle 60 deg exceeds steering.max_angle (40 deg)"),
            std::string::npos) << m;
}

TEST(Validate, OptionBoundsAreOneSet) {
  PredictionOptions o;
  o.integrator.classic_step = 0;
  o.integrator.rel_tol = 1;
  o.integrator.max_step = -5;
  const auto problems = validate(o);
  EXPECT_TRUE(has_key(problems, "options.step_s"));
  EXPECT_TRUE(has_key(problems, "options.rtol"));
  EXPECT_TRUE(has_key(problems, "options.max_step_s"));
  EXPECT_EQ(tolerance_problem(0), "expected a tolerance from 1e-14 to 1e-2, found 0");
  EXPECT_EQ(classic_step_problem(1), "");
  EXPECT_NE(predict_error(mariner(), {}, o).find("options.step_s"), std::string::npos);
}

TEST(Validate, EnumNamesReadBothWays) {
  for (const auto& e : EnumNames<Interpolation>::table) {
    EXPECT_EQ(parse_name<Interpolation>(e.name), e.value);
    EXPECT_EQ(interpolation_name(e.value), e.name);  // propulsion's own name agrees
  }
  EXPECT_EQ(name_of(IntegratorKind::Classic), "classic");
  EXPECT_EQ(name_of(EventLocation::FirstSample), "first_step_reached");
  EXPECT_EQ(parse_name<SteeringModel>("servo"), SteeringModel::Servo);
  EXPECT_FALSE(parse_name<SpeedScaling>("forward-speed"));
}

// Item 3 of issue 11: every number is finite and in range wherever it comes from; an
// embedder calling validate() gets the same checks as the file readers and the CLI.
TEST(Validate, NonFiniteManeuverValuesAreRefused) {
  const ShipData ship = mariner();
  PredictionSpec spec;
  spec.turning_circle_rudders = {NAN};
  spec.pull_out_rudders = {INFINITY};
  spec.zigzags.push_back({units::rad(20.0), INFINITY, -1, 550});
  spec.zigzags.push_back({units::rad(20.0), units::rad(20.0), -1, INFINITY});
  spec.turning_time_limit = INFINITY;
  const auto problems = validate(spec, ship);
  EXPECT_TRUE(has_key(problems, "maneuvers.turning_circle_rudder_deg[0]"));
  EXPECT_TRUE(has_key(problems, "maneuvers.pull_out_rudder_deg[0]"));
  EXPECT_TRUE(has_key(problems, "maneuvers.zigzag[0].heading_deg"));
  EXPECT_TRUE(has_key(problems, "maneuvers.zigzag[1].duration_s"));
  EXPECT_TRUE(has_key(problems, "maneuvers.turning_time_limit_s"));
}

TEST(Validate, ZigzagHeadingBelowHalfATurn) {
  PredictionSpec spec;
  spec.zigzags.push_back({units::rad(20.0), units::rad(180.0), -1, 550});
  EXPECT_TRUE(has_key(validate(spec, mariner()), "maneuvers.zigzag[0].heading_deg"));
  spec.zigzags[0].heading = units::rad(179.0);
  EXPECT_FALSE(has_key(validate(spec, mariner()), "maneuvers.zigzag[0].heading_deg"));
}

TEST(Validate, SpiralStepCountsCannotOverflow) {
  PredictionSpec spec;
  SpiralSpec s;
  s.dsm = {units::rad(25.0), units::rad(10.0), units::rad(-10.0), units::rad(-25.0)};
  s.dsmd = {units::rad(5.0), 1e-322, units::rad(5.0)};  // 20 deg in steps of 1e-322 rad: inf steps
  spec.spiral = s;
  EXPECT_TRUE(has_key(validate(spec, mariner()), "maneuvers.spiral.dsmd_deg"));
  spec.spiral->dsmd[1] = units::rad(1e19);  // larger than the segment: no whole step
  EXPECT_TRUE(has_key(validate(spec, mariner()), "maneuvers.spiral.dsmd_deg"));
  spec.spiral->dsmd[1] = units::rad(1.0);
  EXPECT_FALSE(has_key(validate(spec, mariner()), "maneuvers.spiral.dsmd_deg"));
}

TEST(Validate, YawRateSweepWithoutOverflow) {
  EXPECT_NE(yaw_rate_sweep_problem(-0.6, 0.6, 1e-320), "");  // 1e320 rates: refused, not cast
  EXPECT_NE(yaw_rate_sweep_problem(-0.6, 0.6, INFINITY), "");
  EXPECT_NE(yaw_rate_sweep_problem(-1e300, 0.6, 0.05), "");
  EXPECT_EQ(yaw_rate_sweep_problem(-0.6, 0.6, 0.05), "");
}

// Item 4: the work and memory of a prediction, bounded before it runs.
TEST(WorkEstimate, GrowsWithTheStepAndTheDurations) {
  const PredictionSpec spec = standard_1965_spec();
  PredictionOptions classic = classic_1965_options();
  const WorkEstimate at_1s = estimate_work(spec, classic);
  classic.integrator.classic_step = 0.1;
  const WorkEstimate at_01s = estimate_work(spec, classic);
  EXPECT_GT(at_1s.samples, 0);
  EXPECT_NEAR(at_01s.samples / at_1s.samples, 10, 0.5);
  EXPECT_DOUBLE_EQ(at_01s.simulated_time, at_1s.simulated_time);
  EXPECT_GT(at_01s.output_bytes, at_1s.output_bytes);
  EXPECT_EQ(work_problem(at_1s, 8e9), "");
}

TEST(WorkEstimate, RefusesWhatCannotFitAndSaysWhy) {
  PredictionSpec spec;
  spec.zigzags.push_back({units::rad(20.0), units::rad(20.0), -1, 1e7});
  const WorkEstimate w = estimate_work(spec, PredictionOptions{});
  EXPECT_EQ(w.dominant_key, "maneuvers.zigzag[0].duration_s");
  const std::string why = work_problem(w, 1e9);
  EXPECT_NE(why.find("GB of memory"), std::string::npos) << why;
  EXPECT_NE(why.find("zig-zag of up to 1e+07 s"), std::string::npos) << why;
  const std::string m = predict_error(mariner(), spec);
  EXPECT_NE(m.find("maneuvers.zigzag[0].duration_s: the histories could take up to"), std::string::npos) << m;
  // A million pull-outs.
  PredictionSpec many;
  many.pull_out_rudders.assign(1000000, units::rad(20.0));
  EXPECT_NE(work_problem(estimate_work(many, PredictionOptions{}), PredictionOptions{}.memory_limit_bytes), "");
}

// Item 4: a turn's bound from the ship's linear yaw rate, never below the real turn.
TEST(WorkEstimate, TurnBoundCoversEveryRealTurnOfBothMariners) {
  for (const std::string& path : std::vector<std::string>{test::mariner_path(), std::string(SHIPMAN_SOURCE_DIR) + "/data/ships/mariner-hy5.toml"}) {
    const ShipData ship = load_ship_file(path).ship;
    const TurnRate rate = linear_turn_rate(ship);
    ASSERT_GT(rate.yaw_rate_per_rudder, 0) << path;
    const PredictionSpec spec = standard_1965_spec();
    for (const PredictionOptions& o : {PredictionOptions{}, classic_1965_options()}) {
      const Prediction p = predict(ship, spec, o);
      for (const TurningResult& t : p.turning_parameters) {
        ASSERT_EQ(t.run.result.outcome, Outcome::Completed);
        const double bound = turn_duration_bound(t.run.command, spec.turning_heading_change, spec.turning_time_limit, rate);
        EXPECT_GE(bound, t.run.result.t) << path << " at " << units::deg(t.run.command) << " deg";
        EXPECT_LT(bound, 0.25 * spec.turning_time_limit) << "the bound should be tighter than the limit";
      }
    }
  }
}

TEST(WorkEstimate, TurnBoundFallsBackToTheTimeLimit) {
  TurnRate rate{0.18, units::rad(1.2), units::rad(2.33)};
  // A rudder inside the neutral angle does not turn the ship: the time limit.
  EXPECT_DOUBLE_EQ(turn_duration_bound(units::rad(1.0), units::rad(450.0), 20000, rate), 20000);
  // A rudder rate of 1e-300 rad/s never brings the rudder over: the time limit.
  TurnRate slow = rate;
  slow.rudder_rate = 1e-300;
  EXPECT_DOUBLE_EQ(turn_duration_bound(units::rad(35.0), units::rad(450.0), 20000, slow), 20000);
  // Unknown rate (an unstable ship): the time limit.
  EXPECT_DOUBLE_EQ(turn_duration_bound(units::rad(35.0), units::rad(450.0), 20000, TurnRate{}), 20000);
  // Beyond 5 deg the bound is the one of 5 deg, plus the rudder's travel.
  const double at5 = turn_duration_bound(units::rad(5.0), units::rad(450.0), 20000, rate);
  const double at35 = turn_duration_bound(units::rad(35.0), units::rad(450.0), 20000, rate);
  EXPECT_NEAR(at35 - at5, units::rad(30.0) / rate.rudder_rate, 1e-9);
  // An unstable ship has no linear rate.
  ShipData ship = mariner();
  ship.model_as<AbkowitzData>()->coefficients[Coef::NR] = -ship.model_as<AbkowitzData>()->coefficients[Coef::NR];
  EXPECT_EQ(linear_turn_rate(ship).yaw_rate_per_rudder, 0);
}
