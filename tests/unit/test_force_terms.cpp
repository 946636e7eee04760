// The forces term by term (shipman/model/force_terms.hpp), their plausibility over the
// states a ship reaches, and how a diverging run names its cause (docs/model.md
// section 10, docs/bad-input.md).

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "shipman/io/ship_file.hpp"
#include "shipman/model/force_terms.hpp"
#include "shipman/model/validate.hpp"
#include "shipman/prediction.hpp"
#include "../support/reference.hpp"
#include "shipman/core/units.hpp"

using namespace shipman;

namespace {

const ShipFile& mariner() {
  static const ShipFile f = load_ship_file(test::mariner_path());
  return f;
}

AbkowitzModel model_of(const ShipData& ship) {
  return AbkowitzModel(ship.model_as<AbkowitzData>()->coefficients, ship.particulars.length_between_perpendiculars, ship.approach_speed,
                       ship.model_as<AbkowitzData>()->scaling);
}

/// The MARINER without its X fit (X0..XUUU as zero) and with one coefficient replaced.
ShipData mariner_with(Coef c, double value) {
  ShipData ship = mariner().ship;
  ship.model_as<AbkowitzData>()->propulsion.reset();
  ship.model_as<AbkowitzData>()->coefficients[Coef::XU] = -0.0018;  // a plausible resistance slope in place of the fit
  ship.model_as<AbkowitzData>()->coefficients[c] = value;
  return ship;
}

}  // namespace

TEST(ForceTerms, SumToTheModelsForces) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coef(-1e-2, 1e-2), state(-0.6, 0.6);
  for (int trial = 0; trial < 50; ++trial) {
    Coefficients c;
    for (std::size_t i = 0; i < kCoefficientCount; ++i) c[static_cast<Coef>(i)] = coef(rng);
    c[Coef::XUDOT] = c[Coef::YVDOT] = c[Coef::NRDOT] = 0.01;
    const AbkowitzModel m(c, 100, 8, SpeedScaling::ForwardSpeed);
    const NondimState x{state(rng), state(rng), state(rng), state(rng)};
    const Forces f = m.forces(x.du, x.v, x.r, x.delta);
    for (const auto& [eq, expected] : {std::pair{'X', f.X}, {'Y', f.Y}, {'N', f.N}}) {
      double sum = 0;
      for (const ForceTerm& t : force_terms(c, eq, x)) sum += t.value;
      EXPECT_NEAR(sum, expected, 1e-14) << eq;
    }
  }
}

TEST(ForceTerms, MonomialsReadFromTheIdentifiers) {
  const NondimState x{2, 3, 5, 7};
  EXPECT_EQ(term_monomial(monomial_of(Coef::NVRR), x), 3.0 * 5 * 5);
  EXPECT_EQ(term_monomial(monomial_of(Coef::Y0U), x), 2.0);
  EXPECT_EQ(term_monomial(monomial_of(Coef::X0), x), 1.0);
  EXPECT_EQ(term_monomial(monomial_of(Coef::YVDOT), x), 0.0);
  EXPECT_EQ(monomial_text(monomial_of(Coef::NVRR)), "v' r'^2");
  EXPECT_EQ(monomial_text(monomial_of(Coef::XVDU)), "du' v' delta");
  EXPECT_EQ(monomial_text(monomial_of(Coef::N0)), "1");
}

TEST(ForceTerms, DominantTermsAreTheLargestWithinAFactorTen) {
  Coefficients c;
  c[Coef::NV] = 1.0;
  c[Coef::NR] = 0.2;
  c[Coef::ND] = 0.01;
  const auto terms = dominant_terms(c, 'N', {0, 1, 1, 1});
  ASSERT_EQ(terms.size(), 2u);
  EXPECT_EQ(terms[0].monomial, monomial_of(Coef::NV));
  EXPECT_EQ(terms[1].monomial, monomial_of(Coef::NR));
}

TEST(ForcePlausibility, TheMarinerIsPlausible) {
  const ForcePlausibility p = force_plausibility(model_of(mariner_with(Coef::X0, 0)), mariner().ship.steering.max_angle);
  EXPECT_TRUE(p.plausible);
  EXPECT_LT(std::abs(p.acceleration), 30.0) << "the MARINER reaches 20.6";
  EXPECT_TRUE(force_problems(model_of(mariner_with(Coef::X0, 0)), mariner().ship.steering.max_angle).empty());
}

TEST(ForcePlausibility, AHugeCoefficientIsNamed) {
  const ShipData ship = mariner_with(Coef::NVVV, 1e303);
  const ForcePlausibility p = force_plausibility(model_of(ship), ship.steering.max_angle);
  EXPECT_FALSE(p.plausible);
  EXPECT_EQ(p.equation, 'N');
  ASSERT_FALSE(p.terms.empty());
  EXPECT_EQ(p.terms.front().monomial, monomial_of(Coef::NVVV));
  const auto problems = force_problems(model_of(ship), ship.steering.max_angle);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].key, "coefficients.NVVV");
  EXPECT_NE(problems[0].message.find("will diverge"), std::string::npos) << problems[0].message;
}

TEST(Divergence, OneWarningPerCauseNamingFileLineAndMeasures) {
  const ShipData ship = mariner_with(Coef::NVVV, 1e303);
  PredictionSpec spec;
  spec.turning_parameter_rudders = {units::rad(5.0), units::rad(10.0)};
  spec.zigzags.push_back({units::rad(20.0), units::rad(20.0), -1, 100.0});
  const Prediction p = predict(ship, spec, PredictionOptions{}, "m.toml", {{"coefficients.NVVV", 90}});
  ASSERT_EQ(failed_runs(p).size(), 5u);
  const RunResult& r = p.turning_parameters.front().run.result;
  ASSERT_TRUE(r.cause);
  ASSERT_FALSE(r.cause->terms.empty());
  EXPECT_EQ(r.cause->terms.front().monomial, monomial_of(Coef::NVVV));
  int failure_warnings = 0;
  for (const std::string& w : p.warnings) {
    if (w.find("failed") == std::string::npos) continue;
    ++failure_warnings;
    EXPECT_NE(w.find("5 maneuvers failed"), std::string::npos) << w;
    EXPECT_NE(w.find("coefficients.NVVV (m.toml:90)"), std::string::npos) << w;
    EXPECT_NE(w.find("turning circles at 5.0, -5.0, 10.0, -10.0 deg rudder; 20.0/20.0 zig-zag"), std::string::npos) << w;
    EXPECT_LT(w.size(), 700u) << w;
  }
  EXPECT_EQ(failure_warnings, 1);
}

TEST(Divergence, AWrongSignNamesTheTermThatDrivesTheTurn) {
  const ShipData ship = mariner_with(Coef::NR, 900e-5);  // yaw damping of the wrong sign
  PredictionSpec spec;
  spec.turning_parameter_rudders = {units::rad(20.0)};
  const Prediction p = predict(ship, spec, PredictionOptions{});
  const RunResult& r = p.turning_parameters.front().run.result;
  ASSERT_FALSE(r.ok());
  ASSERT_TRUE(r.cause);
  EXPECT_EQ(r.cause->equation, 'N');
  ASSERT_FALSE(r.cause->terms.empty());
  EXPECT_EQ(r.cause->terms.front().monomial, monomial_of(Coef::NR)) << r.message;
}

TEST(SteeringGear, SolasHardOverTimeWarnsAndTheFloorRefuses) {
  SteeringGear g = mariner().ship.steering;  // 3 deg/s: 65 deg in 21.7 s
  EXPECT_EQ(steering_gear_warning(g), "");
  g.rate = units::rad(2.0);  // 32.5 s
  EXPECT_NE(steering_gear_warning(g).find("28 s"), std::string::npos) << steering_gear_warning(g);
  ShipData ship = mariner().ship;
  ship.steering.rate = units::rad(1e-300);
  bool refused = false;
  for (const InputProblem& q : validate(ship))
    if (q.key == "steering.rate") refused = q.message.find("at least 0.1 deg/s") != std::string::npos;
  EXPECT_TRUE(refused);
  ship.steering.rate = kMinRudderRate;
  for (const InputProblem& q : validate(ship)) EXPECT_NE(q.key, "steering.rate") << q.message;
}

TEST(SteeringGear, ATurnAheadOfItsRudderMeasuresNothing) {
  ShipData ship = mariner().ship;
  ship.steering.rate = kMinRudderRate;  // 350 s to 35 deg
  PredictionSpec spec;
  spec.turning_circle_rudders = {units::rad(35.0)};
  spec.turning_heading_change = units::rad(180.0);
  spec.turning_time_limit = 300;  // ends before the rudder arrives
  const Prediction slow = predict(ship, spec, PredictionOptions{});
  const TurningParameters& s = slow.turning_circles.front().parameters;
  EXPECT_FALSE(s.rudder_arrival);
  EXPECT_FALSE(s.advance_90);
  EXPECT_FALSE(s.tactical_diameter);
  EXPECT_FALSE(s.steady_radius);
  const Prediction fast = predict(mariner().ship, spec, PredictionOptions{});
  const TurningParameters& f = fast.turning_circles.front().parameters;
  ASSERT_TRUE(f.rudder_arrival);
  EXPECT_NEAR(*f.rudder_arrival, (35.0 - units::deg(fast.initial_rudder)) / 3.0, 0.5);
  EXPECT_TRUE(f.advance_90);
}
