// Golden test: shipman on the bundled GMS-like inland barge (data/ships/gms-inland.toml;
// Yang and el Moctar, Ocean Engineering 2024, Table 2, deep water) against the independent
// reference implementation of the source's equations (tests/golden/gms_inland_reference.hpp).
//
// The source publishes no maneuver results that we could read (only its public
// transcription was read; tests/golden/data/README.md), so this does NOT compare with
// published results: it compares shipman's general monomial model, loaded from the ship
// file through the library API, with an implementation of the source's Eqs. (6)-(7)
// written from those equations alone (its own RK4, rudder schedule, event location and
// measures), sharing no code with shipman.
//
// Same maneuvers on both sides: the straight approach at U0 = 2.777 m/s (the straight
// equilibrium: v = r = 0 and zero rudder, the ship being symmetric), the rudder from 0 at a
// constant 5 deg/s from t = 0; 35 deg turns to port and starboard to 720 deg of heading
// change (the steady turn read there), and the 10/10 and 20/20 zig-zags first to starboard.
//
// Tolerance 1e-6 relative (0.0001 %), for every measure; the issue asks for 0.05 % or
// better. Why this figure: the reference's fixed-step RK4 at dt = 0.25 s is converged to
// about 1e-7 relative on these measures (at 0.5 s to better than 1e-6, and the change
// divides by 16 as the step halves: test_gms_inland_reference.cpp,
// Rk4ConvergesAsTheStepHalves), and shipman runs its adaptive Dormand-Prince integrator at
// rel_tol = abs_tol = 1e-10, so both are solutions of the same equations to far better
// than 1e-6. Measured (printed below): 1e-10 to 8e-9 relative. A model difference of the
// size the claims are about (the rigid body's m U r, 0.17 %; the du' delta^3
// terms, 4 %) fails it by three orders of magnitude, as the claim tests below show.
//
// Also here: the three claims on this ship, as tests that can fail.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "../support/reference.hpp"
#include "gms_inland_reference.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/prediction.hpp"

using namespace shipman;

namespace {

constexpr double kTolerance = 1e-6;           // relative (see the header)
constexpr double kReferenceStep = 0.25;       // s, the reference's RK4 step
const double kRate = units::rad(5.0);         // rad/s, the ship file's steering.rate

std::string gms_path() { return std::string(SHIPMAN_SOURCE_DIR) + "/data/ships/gms-inland.toml"; }

std::string gms_text() {
  std::ifstream in(gms_path());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

PredictionOptions tight_options() {
  PredictionOptions o;
  o.integrator.kind = IntegratorKind::Adaptive;
  o.integrator.rel_tol = 1e-10;
  o.integrator.abs_tol = 1e-10;
  o.initial_condition = InitialCondition::StraightEquilibrium;
  return o;
}

/// The 35 deg turns (port, then starboard) to 720 deg, and the two zig-zags.
PredictionSpec comparison_spec(bool zigzags = true) {
  PredictionSpec spec;
  spec.turning_parameter_rudders = {units::rad(35.0)};
  spec.turning_heading_change = units::rad(720.0);
  if (zigzags) {
    spec.zigzags = {ZigzagSpec{units::rad(10.0), units::rad(10.0), -1, 900.0},
                    ZigzagSpec{units::rad(20.0), units::rad(20.0), -1, 900.0}};
  }
  spec.imo = false;
  return spec;
}

Prediction predict_ship(const ShipData& ship, bool zigzags = true) {
  return predict(ship, comparison_spec(zigzags), tight_options());
}

const Prediction& gms_prediction() {
  static const Prediction p = predict_ship(load_ship_file(gms_path()).ship);
  return p;
}

const gms_reference::Model& reference_model() {
  static const gms_reference::Model m(gms_reference::bundled_ship(), gms_reference::bundled_coefficients());
  return m;
}

const TurningParameters& turn(const Prediction& p, double rudder_deg) {
  for (const auto& t : p.turning_parameters)
    if (std::abs(units::deg(t.parameters.rudder) - rudder_deg) < 1e-9) return t.parameters;
  throw std::runtime_error("no turn at that rudder");
}

double relative(double a, double b) { return std::abs(a - b) / std::abs(b); }

double tactical_diameter_35(const Prediction& p) { return *turn(p, 35.0).tactical_diameter; }

}  // namespace

TEST(GoldenGmsInland, ShipFileLoadsInTheMonomialGrammar) {
  const ShipFile f = load_ship_file(gms_path());
  EXPECT_TRUE(f.warnings.empty()) << f.warnings.front();
  EXPECT_EQ(f.ship.model_as<AbkowitzData>()->rigid_body.terms, RigidBodyTerms::Separate);
  EXPECT_EQ(f.ship.model_as<AbkowitzData>()->scaling, SpeedScaling::TotalSpeed);
  EXPECT_FALSE(f.ship.model_as<AbkowitzData>()->propulsion);  // X coefficients given directly, no fit
  // m', x'G and I'z are the source's m, x_G, r_zz in the prime system (coefficient_scale 1e-5).
  const gms_reference::Ship s = gms_reference::bundled_ship();
  const double h3 = 0.5 * s.water_density * std::pow(s.length, 3);
  EXPECT_NEAR(*f.ship.model_as<AbkowitzData>()->rigid_body.mass, s.mass / h3, 1e-8 * s.mass / h3);
  EXPECT_NEAR(*f.ship.model_as<AbkowitzData>()->rigid_body.xg, s.xg / s.length, 1e-8 * s.xg / s.length);
  const double iz = s.mass * s.radius_of_gyration * s.radius_of_gyration / (h3 * s.length * s.length);
  EXPECT_NEAR(*f.ship.model_as<AbkowitzData>()->rigid_body.iz, iz, 1e-7 * iz);
  // Every coefficient of the bundled table is in the file, with its value.
  const auto table = shipman::test::reference_table("gms_inland_coefficients.csv");
  for (const auto& row : table) {
    const ParsedIdentifier id = parse_identifier(row.at("monomial"));
    ASSERT_TRUE(id.monomial) << row.at("monomial") << ": " << id.problem;
    EXPECT_NEAR(f.ship.model_as<AbkowitzData>()->coefficients.get(*id.monomial), shipman::test::num(row, "value_1e5") * 1e-5, 1e-15)
        << row.at("name");
  }
}

TEST(GoldenGmsInland, TurnsBothSidesAgreeWithTheIndependentReference) {
  const Prediction& p = gms_prediction();
  const double L = reference_model().ship().length;
  for (double side : {+1.0, -1.0}) {
    const auto ref = gms_reference::turning_circle(reference_model(), side * units::rad(35.0), kRate, kReferenceStep);
    const TurningParameters& q = turn(p, side * 35.0);
    const std::string where = side > 0 ? "35 deg port turn" : "35 deg starboard turn";
    ASSERT_TRUE(q.advance_90 && q.transfer_90 && q.tactical_diameter && q.steady_speed && q.steady_drift) << where;
    EXPECT_NEAR(*q.advance_90, ref.advance, kTolerance * std::abs(ref.advance)) << where << ", advance";
    EXPECT_NEAR(*q.transfer_90, ref.transfer, kTolerance * std::abs(ref.transfer)) << where << ", transfer";
    EXPECT_NEAR(*q.tactical_diameter, ref.tactical_diameter, kTolerance * ref.tactical_diameter)
        << where << ", tactical diameter";
    EXPECT_NEAR(*q.steady_speed, ref.steady_speed, kTolerance * ref.steady_speed) << where << ", steady speed";
    EXPECT_NEAR(units::deg(*q.steady_drift), ref.steady_drift_deg, kTolerance * std::abs(ref.steady_drift_deg))
        << where << ", steady drift";
    EXPECT_NEAR(2 * *q.steady_radius, ref.steady_diameter, kTolerance * ref.steady_diameter)
        << where << ", steady diameter";
    std::cout.precision(8);
    std::cout << "[ gms ] " << where << ": tactical diameter " << *q.tactical_diameter / L << " L (reference "
              << ref.tactical_diameter / L << " L), relative differences: advance "
              << relative(*q.advance_90, ref.advance) << ", transfer " << relative(*q.transfer_90, ref.transfer)
              << ", tactical diameter " << relative(*q.tactical_diameter, ref.tactical_diameter) << ", steady speed "
              << relative(*q.steady_speed, ref.steady_speed) << ", drift "
              << relative(units::deg(*q.steady_drift), ref.steady_drift_deg) << "\n";
  }
}

TEST(GoldenGmsInland, ZigzagsAgreeWithTheIndependentReference) {
  const Prediction& p = gms_prediction();
  ASSERT_EQ(p.zigzags.size(), 2u);
  for (const auto& z : p.zigzags) {
    const double a = units::deg(z.run.spec.rudder), h = units::deg(z.run.spec.heading);
    const auto ref = gms_reference::zigzag(reference_model(), a, h, kRate, kReferenceStep);
    const std::string where = std::to_string(int(a)) + "/" + std::to_string(int(h)) + " zig-zag";
    ASSERT_GE(z.measures.overshoots.size(), 2u) << where;
    const double first = units::deg(z.measures.overshoots[0]), second = units::deg(z.measures.overshoots[1]);
    EXPECT_NEAR(first, ref.first_overshoot_deg, kTolerance * ref.first_overshoot_deg) << where << ", first overshoot";
    EXPECT_NEAR(second, ref.second_overshoot_deg, kTolerance * ref.second_overshoot_deg)
        << where << ", second overshoot";
    ASSERT_GE(z.run.execute_times.size(), 3u) << where;
    EXPECT_NEAR(z.run.execute_times[1], ref.time_to_first_check, kTolerance * ref.time_to_first_check) << where;
    EXPECT_NEAR(z.run.execute_times[2], ref.time_to_second_check, kTolerance * ref.time_to_second_check) << where;
    std::cout.precision(8);
    std::cout << "[ gms ] " << where << ": overshoots " << first << " / " << second << " deg (reference "
              << ref.first_overshoot_deg << " / " << ref.second_overshoot_deg << "), relative differences "
              << relative(first, ref.first_overshoot_deg) << " / " << relative(second, ref.second_overshoot_deg)
              << "\n";
  }
}

// ---- The three claims, on this ship -------------------------------------------

// (a) The du' delta^3 terms (YUDDD, NUDDD) matter: dropping them changes the 35 deg
// tactical diameter by about 4 % (the issue: "shortens the tactical diameter by 4 %").
// On the approach du' < 0 in the turn (the ship slows), YUDDD du' delta^3 < 0 at port
// rudder: it opposes the rudder force, so without it the ship turns tighter.
TEST(GoldenGmsInland, ClaimDroppingTheDuDelta3TermsShortensTheTacticalDiameter) {
  ShipData ship = load_ship_file(gms_path()).ship;
  for (const char* id : {"YUDDD", "NUDDD"}) {
    const Monomial m = *parse_identifier(id).monomial;
    ASSERT_TRUE(ship.model_as<AbkowitzData>()->coefficients.has(m)) << id;
    ship.model_as<AbkowitzData>()->coefficients.erase(m);
  }
  const double with = tactical_diameter_35(gms_prediction());
  const double without = tactical_diameter_35(predict_ship(ship, false));
  const double change = (without - with) / with;
  std::cout << "[ gms ] without YUDDD, NUDDD the 35 deg tactical diameter changes by " << 100 * change << " %\n";
  EXPECT_LT(change, -0.02);  // shorter, by more than 2 %
  EXPECT_GT(change, -0.08);  // and of the size the issue states (about 4 %)
}

namespace {

/// The file's hydrodynamic-only coefficients with the rigid body folded in, as the 1965
/// tables hold it (rigid_body = "included"; the value multiplies the monomial as written):
/// XUDOT = m' - X'udot, YVDOT = m' - Y'vdot, YRDOT = m'x'G - Y'rdot, NVDOT = m'x'G - N'vdot,
/// NRDOT = I'z - N'rdot, YR = Yr - m', NR = Nr - m'x'G, XVR = Xvr + m', XRR = Xrr + m'x'G.
ShipData folded(const ShipData& separate, bool keep_mass) {
  ShipData s = separate;
  const RigidBody& rb = separate.model_as<AbkowitzData>()->rigid_body;
  const double m = *rb.mass, xg = *rb.xg, iz = *rb.iz;
  Coefficients& c = s.model_as<AbkowitzData>()->coefficients;
  c[Coef::XUDOT] = m - c[Coef::XUDOT];
  c[Coef::YVDOT] = m - c[Coef::YVDOT];
  c[Coef::YRDOT] = m * xg - c[Coef::YRDOT];
  c[Coef::NVDOT] = m * xg - c[Coef::NVDOT];
  c[Coef::NRDOT] = iz - c[Coef::NRDOT];
  c[Coef::YR] -= m;
  c[Coef::NR] -= m * xg;
  c[Coef::XVR] += m;
  c[Coef::XRR] += m * xg;
  s.model_as<AbkowitzData>()->rigid_body.terms = RigidBodyTerms::Included;
  if (!keep_mass) s.model_as<AbkowitzData>()->rigid_body.mass = s.model_as<AbkowitzData>()->rigid_body.xg = s.model_as<AbkowitzData>()->rigid_body.iz = s.iz_prime = std::nullopt;
  return s;
}

}  // namespace

// (b) Rigid body folded into YR and NR: without mass_prime the centripetal force is the
// old m U r (not m u r), which moves the tactical diameter by about 0.2 %; with mass_prime
// (and xg_prime) the model makes it exact, and the two forms agree to rounding.
TEST(GoldenGmsInland, ClaimFoldedRigidBodyIsInexactWithoutMassAndExactWithIt) {
  const ShipData separate = load_ship_file(gms_path()).ship;
  const Prediction& exact = gms_prediction();
  const Prediction inexact = predict_ship(folded(separate, false));
  const Prediction folded_exact = predict_ship(folded(separate, true));

  const double td = tactical_diameter_35(exact);
  const double inexact_change = (tactical_diameter_35(inexact) - td) / td;
  std::cout << "[ gms ] rigid body folded into YR, NR without mass_prime (m U r): tactical diameter "
            << 100 * inexact_change << " %, steady drift "
            << units::deg(*turn(inexact, 35.0).steady_drift - *turn(exact, 35.0).steady_drift) << " deg\n";
  EXPECT_GT(inexact_change, 0.001);  // m U r > m u r in the turn (U > u): a wider turn, by
  EXPECT_LT(inexact_change, 0.005);  // the issue's ~+0.2 % (0.17 % measured), not more

  // With mass_prime: the same prediction as the separate form, to rounding (1e-9 relative).
  for (double rudder : {35.0, -35.0}) {
    const TurningParameters &a = turn(folded_exact, rudder), &b = turn(exact, rudder);
    EXPECT_NEAR(*a.tactical_diameter, *b.tactical_diameter, 1e-9 * *b.tactical_diameter) << rudder;
    EXPECT_NEAR(*a.advance_90, *b.advance_90, 1e-9 * *b.advance_90) << rudder;
    EXPECT_NEAR(*a.transfer_90, *b.transfer_90, 1e-9 * std::abs(*b.transfer_90)) << rudder;
    EXPECT_NEAR(*a.steady_drift, *b.steady_drift, 1e-9 * std::abs(*b.steady_drift)) << rudder;
    EXPECT_NEAR(*a.steady_speed, *b.steady_speed, 1e-9 * *b.steady_speed) << rudder;
  }
  ASSERT_EQ(folded_exact.zigzags.size(), exact.zigzags.size());
  for (std::size_t k = 0; k < exact.zigzags.size(); ++k)
    for (std::size_t i = 0; i < 2; ++i)
      EXPECT_NEAR(folded_exact.zigzags[k].measures.overshoots.at(i), exact.zigzags[k].measures.overshoots.at(i),
                  1e-9 * std::abs(exact.zigzags[k].measures.overshoots.at(i)))
          << "zig-zag " << k << ", overshoot " << i;
}

// (b) again, as a user writes it: the folded coefficients in a ship file with
// rigid_body = "included". Without mass_prime the loader warns that YR and NR then act with
// U for u, and the prediction is the inexact one above; with mass_prime and xg_prime it
// does not warn, and the prediction is the separate form's.
TEST(GoldenGmsInland, ClaimFoldedRigidBodyInAShipFile) {
  const ShipData separate = load_ship_file(gms_path()).ship;
  const ShipData inexact = folded(separate, false);
  auto folded_text = [&](bool keep_mass) {
    std::string text = gms_text();
    auto replace_line = [&](const std::string& start, const std::string& line) {
      const auto at = text.find("\n" + start);
      if (at == std::string::npos) throw std::runtime_error("no line " + start);
      const auto end = text.find('\n', at + 1);
      text.replace(at + 1, end - at - 1, line);
    };
    replace_line("rigid_body", "rigid_body = \"included\"");
    if (!keep_mass) {
      replace_line("mass_prime", "");
      replace_line("xg_prime", "");
    }
    replace_line("iz_prime", "");
    for (const Coef k : {Coef::XUDOT, Coef::YVDOT, Coef::YRDOT, Coef::NVDOT, Coef::NRDOT, Coef::YR, Coef::NR,
                         Coef::XVR, Coef::XRR}) {
      std::ostringstream line;
      line.precision(17);
      line << coefficient_name(k) << " = " << inexact.model_as<AbkowitzData>()->coefficients[k] / 1e-5;
      replace_line(std::string(coefficient_name(k)) + " ", line.str());
    }
    return text;
  };
  auto mentions_mass_prime = [](const ShipFile& f) {
    for (const auto& w : f.warnings)
      if (w.find("mass_prime") != std::string::npos) return true;
    return false;
  };
  const ShipFile without = parse_ship_file(folded_text(false), "gms-included.toml");
  EXPECT_TRUE(mentions_mass_prime(without));
  EXPECT_EQ(without.ship.model_as<AbkowitzData>()->rigid_body.terms, RigidBodyTerms::Included);
  EXPECT_FALSE(without.ship.model_as<AbkowitzData>()->rigid_body.mass);
  const ShipFile with = parse_ship_file(folded_text(true), "gms-included-mass.toml");
  EXPECT_FALSE(mentions_mass_prime(with)) << with.warnings.front();

  const double td_inexact = tactical_diameter_35(predict_ship(inexact, false));
  const double td_exact = tactical_diameter_35(gms_prediction());
  EXPECT_NEAR(tactical_diameter_35(predict_ship(without.ship, false)), td_inexact, 1e-9 * td_inexact);
  EXPECT_NEAR(tactical_diameter_35(predict_ship(with.ship, false)), td_exact, 1e-9 * td_exact);
}

// (c) A monomial is the same term whatever the order of its letters: the file with
// YVVR, YVRR, NVVR, NVRR, XVVRR, YUD, YUDDD, NUD, NUDDD, XUDD written in other orders
// (YRVV, YRRV, ...) gives the identical prediction.
TEST(GoldenGmsInland, ClaimLetterOrderDoesNotMatter) {
  std::string text = gms_text();
  const std::pair<const char*, const char*> renames[] = {
      {"YVVR  =", "YRVV  ="}, {"YVRR  =", "YRRV  ="}, {"NVVR  =", "NRVV  ="}, {"NVRR  =", "NRVR  ="},
      {"XVVRR =", "XRVRV ="}, {"YUD   =", "YDU   ="}, {"YUDDD =", "YDUDD ="}, {"NUD   =", "NDU   ="},
      {"NUDDD =", "NDDDU ="}, {"XUDD  =", "XDDU  ="}};
  for (const auto& [from, to] : renames) {
    const auto at = text.find(std::string("\n") + from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at + 1, std::string(from).size(), to);
  }
  const ShipFile reordered = parse_ship_file(text, "gms-inland-reordered.toml");
  const ShipData original = load_ship_file(gms_path()).ship;
  ASSERT_EQ(reordered.ship.model_as<AbkowitzData>()->coefficients.size(), original.model_as<AbkowitzData>()->coefficients.size());
  for (const Term& t : original.model_as<AbkowitzData>()->coefficients.terms())
    EXPECT_EQ(reordered.ship.model_as<AbkowitzData>()->coefficients.get(t.monomial), t.value) << monomial_name(t.monomial);

  const Prediction p = predict_ship(reordered.ship);
  const Prediction& q = gms_prediction();
  for (double rudder : {35.0, -35.0}) {
    EXPECT_EQ(*turn(p, rudder).tactical_diameter, *turn(q, rudder).tactical_diameter) << rudder;
    EXPECT_EQ(*turn(p, rudder).advance_90, *turn(q, rudder).advance_90) << rudder;
    EXPECT_EQ(*turn(p, rudder).steady_drift, *turn(q, rudder).steady_drift) << rudder;
  }
  for (std::size_t k = 0; k < q.zigzags.size(); ++k)
    EXPECT_EQ(p.zigzags[k].measures.overshoots, q.zigzags[k].measures.overshoots) << k;
}
