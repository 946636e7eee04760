// The ship file's [propulsion] form = "thrust_polynomial" and [rudder] inflow =
// "slipstream" sections (docs/propulsion-forms.md) read through the loader: every key
// with its unit, and the errors, each at FILE:LINE of the key (or section) at fault. The
// base text is the bundled data/ships/esso-osaka.toml, edited one key at a time.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "shipman/core/units.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/prediction.hpp"
#include "shipman/propulsion/thrust_polynomial.hpp"

using namespace shipman;

namespace {

std::string esso_text() {
  std::ifstream in(std::string(SHIPMAN_SOURCE_DIR) + "/data/ships/esso-osaka.toml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Where the first line that starts with `what` starts in `text` (comments do not count).
std::size_t line_start(const std::string& text, const std::string& what) {
  if (text.compare(0, what.size(), what) == 0) return 0;
  const auto at = text.find("\n" + what);
  if (at == std::string::npos) throw std::runtime_error("no line starts with: " + what);
  return at + 1;
}

/// `text` with `from`, at the start of its first line that starts with it, replaced by `to`.
std::string edited(std::string text, const std::string& from, const std::string& to) {
  return text.replace(line_start(text, from), from.size(), to);
}

/// 1-based number of the first line of `text` that starts with `what`.
int line_of(const std::string& text, const std::string& what) {
  const auto at = line_start(text, what);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

/// The loader's error for `text`, "no error" when it loads.
std::string error_of(const std::string& text) {
  try {
    parse_ship_file(text, "bad.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

/// Expects the error of `text` to have "bad.toml:LINE: KEY: ...MESSAGE" ("bad.toml: KEY:"
/// for line 0, a key the file does not have).
void expect_error(const std::string& text, int line, const std::string& key, const std::string& message) {
  const std::string e = error_of(text);
  std::string head = "bad.toml";
  if (line > 0) head.append(":").append(std::to_string(line));
  head.append(": ").append(key).append(": ");
  const auto at = e.find(head);
  EXPECT_NE(at, std::string::npos) << "expected \"" << head << "\" in:\n" << e;
  if (at != std::string::npos) {
    const std::string rest = e.substr(at + head.size(), e.find('\n', at) - at - head.size());
    EXPECT_NE(rest.find(message), std::string::npos) << "expected \"" << message << "\" in: " << rest;
  }
}

const char* kPropulsion =
    "[propulsion]\n"
    "form = \"thrust_polynomial\"\n"
    "thrust = [-0.962e-5, -0.446e-5, 0.0309e-5]  # rend1, rend2, rend3\n"
    "resistance_coefficient = 0.00226  # CR, \"including windmilling propeller\"\n"
    "resistance_area = \"26319.8 m2\"    # S = L (1.7 T + B Cb), Denny-Mumford, as the source\n";

/// The Esso Osaka file with its [propulsion] section (up to [coefficients]) replaced by `section`.
std::string with_propulsion(const std::string& section) {
  std::string text = esso_text();
  const auto from = text.find("[propulsion]\n"), to = text.find("[coefficients]\n");
  return text.replace(from, to - from, section + "\n");
}

}  // namespace

TEST(FormsLoader, TheBundledEssoOsakaReadsEveryKeyWithItsUnit) {
  const ShipFile f = parse_ship_file(esso_text(), "esso-osaka.toml");
  ASSERT_TRUE(f.ship.model_as<AbkowitzData>()->forms.thrust_polynomial);
  const ThrustPolynomialPropulsion& p = *f.ship.model_as<AbkowitzData>()->forms.thrust_polynomial;
  EXPECT_EQ(p.thrust.kind, PropellerPolynomialKind::SpeedRevolutions);
  ASSERT_EQ(p.thrust.coefficients.size(), 3u);
  EXPECT_DOUBLE_EQ(p.thrust.coefficients[0], -0.962e-5);
  EXPECT_DOUBLE_EQ(p.thrust.coefficients[1], -0.446e-5);
  EXPECT_DOUBLE_EQ(p.thrust.coefficients[2], 0.0309e-5);
  ASSERT_EQ(p.resistance.coefficients.size(), 1u);
  EXPECT_DOUBLE_EQ(p.resistance.coefficients[0], 0.00226);
  EXPECT_DOUBLE_EQ(p.resistance.area, 26319.8);
  EXPECT_FALSE(p.approach_revolutions);  // solved for the approach
  EXPECT_FALSE(p.torque);
  EXPECT_EQ(f.ship.model_as<AbkowitzData>()->forms.revolutions_law.kind, RevolutionsLawKind::Constant);
  // What the polynomial takes from the rest of the file.
  EXPECT_DOUBLE_EQ(p.length, 325.0);
  EXPECT_DOUBLE_EQ(p.water_density, 1025.0);
  EXPECT_DOUBLE_EQ(p.diameter, 9.10);
  EXPECT_DOUBLE_EQ(p.wake_fraction, 0.2);

  ASSERT_TRUE(f.ship.model_as<AbkowitzData>()->forms.slipstream);
  const SlipstreamForm& s = *f.ship.model_as<AbkowitzData>()->forms.slipstream;
  EXPECT_DOUBLE_EQ(s.rudder.rudder_area, 119.817);
  EXPECT_DOUBLE_EQ(s.rudder.rudder_position, -162.5);
  EXPECT_DOUBLE_EQ(s.rudder.slipstream_factor, 0.95);
  ASSERT_TRUE(s.thrust_coefficient);
  EXPECT_DOUBLE_EQ(*s.thrust_coefficient, 0.59);
  EXPECT_TRUE(s.hull_holds_approach_rudder);
  EXPECT_TRUE(s.induced_velocity_asymmetry);
  EXPECT_DOUBLE_EQ(s.rudder.propeller_diameter, 9.10);
  EXPECT_DOUBLE_EQ(s.rudder.wake_fraction, 0.2);
  EXPECT_DOUBLE_EQ(s.rudder.water_density, 1025.0);
}

TEST(FormsLoader, OtherUnitsAndTheOtherSpellingsOfEachKey) {
  const double ft = units::kFoot;
  // [propulsion]: KT(J) and KQ(J), CR(Fn), the area in ft2, revolutions in rpm, the 1965 law.
  const std::string propulsion = std::string(
      "[propulsion]\n"
      "form = \"thrust_polynomial\"\n"
      "thrust_kt = [0.3, -0.25, -0.05]\n"
      "torque_kq = [0.05, -0.03, -0.01]\n"
      "resistance_coefficient = [0.002, 0.001]\n"
      "resistance_area = \"283300 ft2\"\n"
      "revolutions = \"40.8 rpm\"\n"
      "revolutions_law = \"torque_exponent\"\n"
      "torque_exponent = -0.5\n");
  std::string text = with_propulsion(propulsion);
  text = edited(text, "area = \"119.817 m2\"", "area = \"1289.7 ft2\"");
  text = edited(text, "position = \"-162.5 m\"", "position = \"-533.1 ft\"");
  text = edited(text, "hull_holds_approach_rudder = true", "hull_holds_approach_rudder = false");
  text = edited(text, "asymmetry = \"induced_velocity\"", "asymmetry = \"plain\"");
  text = edited(text, "thrust_coefficient = 0.59", "# no thrust_coefficient: the race from the net thrust");
  text = edited(text, "wake_fraction = 0.2 ", "wake_fraction = 0.2\nthrust_deduction = 0.2 ");
  const ShipFile f = parse_ship_file(text, "esso-osaka.toml");
  ASSERT_TRUE(f.ship.model_as<AbkowitzData>()->forms.thrust_polynomial);
  const ThrustPolynomialPropulsion& p = *f.ship.model_as<AbkowitzData>()->forms.thrust_polynomial;
  EXPECT_EQ(p.thrust.kind, PropellerPolynomialKind::AdvanceRatio);
  EXPECT_EQ(p.thrust.coefficients, (std::vector<double>{0.3, -0.25, -0.05}));
  ASSERT_TRUE(p.torque);
  EXPECT_EQ(p.torque->kind, PropellerPolynomialKind::AdvanceRatio);
  EXPECT_EQ(p.torque->coefficients, (std::vector<double>{0.05, -0.03, -0.01}));
  EXPECT_EQ(p.resistance.coefficients, (std::vector<double>{0.002, 0.001}));
  EXPECT_NEAR(p.resistance.area, 283300 * ft * ft, 1e-9);
  ASSERT_TRUE(p.approach_revolutions);
  EXPECT_NEAR(*p.approach_revolutions, 0.68, 1e-12);
  EXPECT_DOUBLE_EQ(p.thrust_deduction, 0.2);
  EXPECT_EQ(f.ship.model_as<AbkowitzData>()->forms.revolutions_law.kind, RevolutionsLawKind::TorqueExponent);
  EXPECT_DOUBLE_EQ(f.ship.model_as<AbkowitzData>()->forms.revolutions_law.torque_exponent, -0.5);
  const SlipstreamForm& s = *f.ship.model_as<AbkowitzData>()->forms.slipstream;
  EXPECT_NEAR(s.rudder.rudder_area, 1289.7 * ft * ft, 1e-9);
  EXPECT_NEAR(s.rudder.rudder_position, -533.1 * ft, 1e-9);
  EXPECT_FALSE(s.thrust_coefficient);
  EXPECT_FALSE(s.hull_holds_approach_rudder);
  EXPECT_FALSE(s.induced_velocity_asymmetry);

  // The quadratic torque, and constant power.
  const ShipFile g = parse_ship_file(with_propulsion(std::string(kPropulsion) +
                                                     "torque = [-1e-7, -2e-7, 3e-8]\n"
                                                     "revolutions = \"0.68 rev/s\"\n"
                                                     "revolutions_law = \"constant_power\"\n"),
                                     "esso-osaka.toml");
  ASSERT_TRUE(g.ship.model_as<AbkowitzData>()->forms.thrust_polynomial->torque);
  EXPECT_EQ(g.ship.model_as<AbkowitzData>()->forms.thrust_polynomial->torque->kind, PropellerPolynomialKind::SpeedRevolutions);
  EXPECT_EQ(g.ship.model_as<AbkowitzData>()->forms.thrust_polynomial->torque->coefficients, (std::vector<double>{-1e-7, -2e-7, 3e-8}));
  EXPECT_DOUBLE_EQ(*g.ship.model_as<AbkowitzData>()->forms.thrust_polynomial->approach_revolutions, 0.68);
  EXPECT_EQ(g.ship.model_as<AbkowitzData>()->forms.revolutions_law.kind, RevolutionsLawKind::ConstantPower);
}

TEST(FormsLoader, MissingRequiredKeysAreNamedAtTheirSection) {
  for (const char* key : {"thrust", "resistance_coefficient", "resistance_area"}) {
    std::string section = kPropulsion;
    const auto at = section.find(std::string(key) + " = ");
    section.erase(at, section.find('\n', at) + 1 - at);
    const std::string text = with_propulsion(section);
    expect_error(text, line_of(text, "[propulsion]"), std::string("propulsion.") + key, "missing");
  }
  for (const char* line : {"area = \"119.817 m2\"", "position = \"-162.5 m\"", "slipstream_factor = 0.95"}) {
    const std::string text = edited(esso_text(), line, "");
    const std::string key = std::string(line).substr(0, std::string(line).find(' '));
    expect_error(text, line_of(text, "[rudder]"), "rudder." + key, "missing");
  }
  // The slipstream needs the propeller's diameter and wake fraction.
  const std::string no_wake = edited(esso_text(), "wake_fraction = 0.2 ", "");
  expect_error(no_wake, 0, "propeller.wake_fraction", "missing");
}

TEST(FormsLoader, SlipstreamWithoutAThrustPolynomialIsAnErrorAtTheInflowKey) {
  std::string text = with_propulsion("[propulsion]\nform = \"given\"\n");
  text = edited(text, "XUDOT = -0.0007", "XUDOT = -0.0007\nXU = -0.002");
  expect_error(text, line_of(text, "inflow = \"slipstream\""), "rudder.inflow",
               "needs the propeller revolutions: give [propulsion] form = \"thrust_polynomial\"");
}

TEST(FormsLoader, ResistanceTableWithGivenOrThrustPolynomialIsAnError) {
  const std::string table = "[resistance]\nspeed_kn = [6, 8]\nehp_hp = [1000, 2000]\n";
  for (const std::string form : {"given", "thrust_polynomial"}) {
    const std::string section = form == "given" ? std::string("[propulsion]\nform = \"given\"\n") : std::string(kPropulsion);
    std::string text = with_propulsion(section + "\n" + table);
    if (form == "given") text = edited(text, "inflow = \"slipstream\"", "inflow = \"ship\"");
    expect_error(text, line_of(text, "[resistance]"), "resistance", "given with [propulsion] form = \"" + form + "\"");
  }
}

TEST(FormsLoader, KeysOnlyAllowedWithAnotherFormAreErrorsAtTheirLine) {
  // [propulsion] keys of the thrust polynomial with form = "given".
  std::string given = with_propulsion("[propulsion]\nform = \"given\"\nthrust = [1, 2, 3]\nrevolutions = \"1 rev/s\"\n");
  given = edited(given, "[rudder]\ninflow = \"slipstream\"", "[rudder]\ninflow = \"ship\"");
  for (const std::string key : {"thrust", "revolutions"})
    expect_error(given, line_of(given, key + " = "), "propulsion." + key,
                 "only allowed with form = \"thrust_polynomial\", found form = \"given\"");
  // [rudder] keys of the slipstream with inflow = "ship".
  const std::string ship = edited(esso_text(), "inflow = \"slipstream\"", "inflow = \"ship\"");
  for (const std::string key : {"area", "position", "slipstream_factor", "thrust_coefficient", "hull_holds_approach_rudder", "asymmetry"})
    expect_error(ship, line_of(ship, key + " = "), "rudder." + key, "only allowed with inflow = \"slipstream\"");
  // torque_exponent with another law.
  const std::string law = with_propulsion(std::string(kPropulsion) + "revolutions_law = \"constant\"\ntorque_exponent = -1\n");
  expect_error(law, line_of(law, "torque_exponent = -1"), "propulsion.torque_exponent",
               "only allowed with revolutions_law = \"torque_exponent\"");
}

TEST(FormsLoader, TorqueExponentLawNeedsTheExponentAndATorqueForm) {
  const std::string no_exponent =
      with_propulsion(std::string(kPropulsion) + "torque_kq = [0.05, -0.03]\nrevolutions_law = \"torque_exponent\"\n");
  expect_error(no_exponent, line_of(no_exponent, "revolutions_law = \"torque_exponent\""), "propulsion.torque_exponent",
               "missing; revolutions_law = \"torque_exponent\" needs TYPE");
  for (const std::string law : {"revolutions_law = \"torque_exponent\"\ntorque_exponent = -0.5\n",
                                 "revolutions_law = \"constant_power\"\n"}) {
    const std::string no_torque = with_propulsion(std::string(kPropulsion) + law);
    expect_error(no_torque, line_of(no_torque, "[propulsion]"), "propulsion.torque", "missing; revolutions_law");
  }
}

TEST(FormsLoader, SeparateRigidBodyNeedsItsMass) {
  const std::string text = edited(esso_text(), "mass_prime = 0.0181", "# no mass");
  expect_error(text, line_of(text, "[model]"), "model.mass_prime", "missing; with model.rigid_body = \"separate\"");
}

// constant_power: the revolutions follow the speed so that Q n stays at Q0 n0 along a
// 35 deg turn (the speed falls by a third in it), and they differ from the constant ones.
TEST(FormsLoader, ConstantPowerKeepsTorqueTimesRevolutionsAlongA35DegTurn) {
  const ShipFile f = parse_ship_file(
      with_propulsion(std::string(kPropulsion) + "torque_kq = [0.05, -0.03, -0.01]\nrevolutions_law = \"constant_power\"\n"),
      "esso-osaka.toml");
  PredictionSpec spec;
  spec.turning_parameter_rudders = {units::rad(35.0)};
  const Prediction p = predict(f.ship, spec, PredictionOptions{});
  const AbkowitzModel model = *prediction_model(p).get_if<AbkowitzModel>();
  const ThrustPolynomialPropulsion& tp = *f.ship.model_as<AbkowitzData>()->forms.thrust_polynomial;
  const double u0 = f.ship.approach_speed, n0 = model.approach_revolutions();
  EXPECT_NEAR(model.revolutions(u0), n0, 1e-12 * n0);
  const double power0 = propeller_torque(tp, u0, n0) * n0;
  ASSERT_GT(power0, 0);
  const TurningResult& turn = p.turning_parameters.at(0);
  ASSERT_TRUE(turn.run.result.ok()) << turn.run.result.message;
  double n_min = n0, n_max = n0, u_min = u0;
  for (const Sample& s : turn.run.trajectory.samples()) {
    const double n = model.revolutions(s.x.u);
    ASSERT_TRUE(std::isfinite(n)) << "at t = " << s.t;
    EXPECT_NEAR(propeller_torque(tp, s.x.u, n) * n / power0, 1.0, 1e-10) << "at t = " << s.t;
    n_min = std::min(n_min, n);
    n_max = std::max(n_max, n);
    u_min = std::min(u_min, s.x.u);
  }
  EXPECT_LT(u_min, 0.8 * u0);           // the turn slows the ship ...
  EXPECT_GT((n_max - n_min) / n0, 0.01);  // ... and the revolutions move with it
  // The law is used: with the revolutions held the turn differs.
  ShipData constant = f.ship;
  constant.model_as<AbkowitzData>()->forms.revolutions_law.kind = RevolutionsLawKind::Constant;
  const Prediction q = predict(constant, spec, PredictionOptions{});
  EXPECT_GT(std::abs(*q.turning_parameters.at(0).parameters.steady_speed -
                     *turn.parameters.steady_speed), 1e-3);
}

TEST(FormsLoader, GivenRevolutionsThatDoNotBalanceTheResistanceAreAWarningAtTheirLine) {
  // The source's 0.68 rev/s at 8 kn: thrust 14 % above the resistance (the ship speeds up).
  const std::string text = edited(esso_text(), "revolutions_law = \"constant\"",
                                  "revolutions = \"0.68 rev/s\"\nrevolutions_law = \"constant\"");
  const ShipFile f = parse_ship_file(text, "esso-osaka.toml");
  PredictionSpec spec;
  const Prediction p = predict(f.ship, spec, PredictionOptions{}, "esso-osaka.toml", f.key_lines);
  std::string all;
  for (const std::string& w : p.warnings) all += w + "\n";
  EXPECT_NE(all.find("esso-osaka.toml:" + std::to_string(f.key_lines.at("propulsion.revolutions")) +
                     ": propulsion.revolutions: the approach course is not an equilibrium"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("+14.0 %"), std::string::npos) << all;
  // Solved for the approach (the bundled file): no such warning.
  const ShipFile g = parse_ship_file(esso_text(), "esso-osaka.toml");
  for (const std::string& w : predict(g.ship, spec, PredictionOptions{}, "esso-osaka.toml", g.key_lines).warnings)
    EXPECT_EQ(w.find("not an equilibrium"), std::string::npos) << w;
}
