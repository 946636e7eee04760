// `--set KEY=VALUE` over a ship file (shipman/io/ship_overrides.hpp) and the nearest-name
// rule of "did you mean" (shipman/core/nearest_name.hpp).

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "shipman/core/nearest_name.hpp"
#include "shipman/io/ship_overrides.hpp"

namespace shipman {
namespace {

const std::string kMariner = std::string(SHIPMAN_SOURCE_DIR) + "/data/ships/mariner.toml";

std::vector<InputProblem> problems_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.problems();
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

TEST(ShipOverrides, ParsesKeyAndValue) {
  const ShipSetting s = parse_setting("maneuvers.zigzag[1].rudder_deg = 10", "--set");
  EXPECT_EQ(s.key, "maneuvers.zigzag[1].rudder_deg");
  EXPECT_EQ(s.value, " 10");
  const ShipSetting q = parse_setting("approach.speed=\"12 kn\"", "--set");  // "=" inside the value stays
  EXPECT_EQ(q.value, "\"12 kn\"");
}

TEST(ShipOverrides, RefusesWhatIsNotKeyEqualsValue) {
  for (const char* text : {"coefficients.NRDOT", "=3", "coefficients..NRDOT=3", "maneuvers.zigzag[x].rudder_deg=1"}) {
    const auto p = problems_of([&] { (void)parse_setting(text, "--set"); });
    ASSERT_EQ(p.size(), 1u) << text;
    EXPECT_EQ(p[0].file, "--set");
    EXPECT_NE(p[0].message.find(text), std::string::npos) << p[0].message;
  }
}

TEST(ShipOverrides, SetsValuesAsTheFileWould) {
  const ShipFile plain = load_ship_file(kMariner);
  const ShipFile set = load_ship_file(kMariner,
                                      {{"steering.rate", "1.5 deg/s"},          // not TOML: a string
                                       {"coefficients", "{ NRDOT = 75.0 }"},     // a table: NRDOT alone
                                       {"maneuvers.zigzag[0].rudder_deg", "10"}},
                                      "--set");
  EXPECT_NEAR(set.ship.steering.rate, 1.5 * M_PI / 180, 1e-15);
  EXPECT_NEAR(plain.ship.steering.rate, 3.0 * M_PI / 180, 1e-15);
  EXPECT_NEAR(set.ship.model_as<AbkowitzData>()->coefficients[Coef::NRDOT], 75.0e-5, 1e-15);
  EXPECT_EQ(set.ship.model_as<AbkowitzData>()->coefficients[Coef::NV], plain.ship.model_as<AbkowitzData>()->coefficients[Coef::NV]);  // the rest of the section stays
  EXPECT_NEAR(set.maneuvers.zigzags.at(0).rudder, 10 * M_PI / 180, 1e-15);
  EXPECT_EQ(set.maneuvers.zigzags.at(0).heading, plain.maneuvers.zigzags.at(0).heading);
  // Lines of the keys not set are the file's; the keys set are listed with their option.
  EXPECT_EQ(set.key_lines.at("coefficients.NV"), plain.key_lines.at("coefficients.NV"));
  EXPECT_EQ(set.key_lines.count("steering.rate"), 0u);
  ASSERT_EQ(set.set_keys.size(), 3u);
  EXPECT_EQ(set.set_keys[1], (std::pair<std::string, std::string>{"coefficients.NRDOT", "--set"}));
}

TEST(ShipOverrides, ACoefficientWrittenInAnotherOrderSetsTheSameTerm) {
  // The MARINER file writes r' v'^2 as YRVV; YVVR and VVRY name the same term.
  const ShipFile set = load_ship_file(kMariner, {{"coefficients.YVVR", "15000"}}, "--set");
  EXPECT_NEAR(set.ship.model_as<AbkowitzData>()->coefficients[Coef::YRVV], 15000e-5, 1e-15);
  EXPECT_EQ(set.ship.model_as<AbkowitzData>()->coefficients.size(), load_ship_file(kMariner).ship.model_as<AbkowitzData>()->coefficients.size());
  const ShipFile table = load_ship_file(kMariner, {{"coefficients", "{ NVVR = -5000 }"}}, "--set");
  EXPECT_NEAR(table.ship.model_as<AbkowitzData>()->coefficients[Coef::NRVV], -5000e-5, 1e-15);
}

TEST(ShipOverrides, ProblemsNameTheOptionOrTheFileLine) {
  const auto p = problems_of([] {
    (void)load_ship_file(kMariner, {{"steering.rate", "\"-2 deg/s\""}, {"coefficients.NRDTO", "70"}}, "--set");
  });
  ASSERT_EQ(p.size(), 2u);
  for (const auto& q : p) EXPECT_EQ(q.file, "--set") << format_problem(q);
  EXPECT_EQ(p[0].line, 0);
  // A later problem about a value set (after loading, e.g. by the X fit) goes to the option too.
  const ShipFile set = load_ship_file(kMariner, {{"coefficients.NRDOT", "80"}}, "--set");
  const InputError later({{kMariner, 0, "coefficients.NRDOT", "x"}, {kMariner, 0, "coefficients.NV", "y"}});
  const auto moved = with_lines(later, set).problems();
  EXPECT_EQ(moved[0].file, "--set");
  EXPECT_EQ(moved[1].file, kMariner);
  EXPECT_EQ(moved[1].line, set.key_lines.at("coefficients.NV"));
}

TEST(ShipOverrides, OptionSettingsUseTheStudyNamesAndBounds) {
  PredictionOptions o;
  o.initial_rudder = InitialRudder::NeutralRounded;
  apply_option_settings(o, {{"options.rtol", "1e-6"}, {"options.classic", "true"}}, "--set");
  EXPECT_EQ(o.integrator.kind, IntegratorKind::Classic);  // classic first: then rtol
  EXPECT_EQ(o.integrator.rel_tol, 1e-6);
  EXPECT_EQ(o.initial_rudder, InitialRudder::Neutral);  // options.classic sets all the 1965 options
  const auto p = problems_of([] {
    PredictionOptions q;
    apply_option_settings(q, {{"options.rtol", "0"}, {"options.integratr", "\"classic\""}}, "--set");
  });
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].key, "options.rtol");
  EXPECT_NE(p[1].message.find("did you mean \"integrator\""), std::string::npos) << p[1].message;
}

TEST(NearestName, SuggestsOnlyNearNames) {
  const std::vector<std::string> subcommands{"predict", "imo", "check", "study", "merge"};
  EXPECT_EQ(nearest_name("predct", subcommands, short_name_distance("predct")), "predict");
  EXPECT_EQ(nearest_name("CHEK", subcommands, short_name_distance("CHEK")), "check");  // case-insensitive
  EXPECT_EQ(nearest_name("foo", subcommands, short_name_distance("foo")), "");
  EXPECT_EQ(did_you_mean("foo", subcommands, short_name_distance("foo")), "");
  EXPECT_EQ(did_you_mean("lenght", {"length", "beam"}), " (did you mean \"length\"?)");  // the loaders' rule
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
}

}  // namespace
}  // namespace shipman
