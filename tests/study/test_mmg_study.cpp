// Studies over the parameters of an MMG ship (issue 13): the KVLCC2 7 m model's [mmg] keys
// and its approach speed as grid axes, named cases and Monte-Carlo parameters; the results do
// not depend on the number of threads; a case equals `shipman predict --set` of the same
// value; a bad [mmg] key in a study is the loader's error, naming the key.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "shipman/core/errors.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/ship_overrides.hpp"
#include "shipman/study/results.hpp"
#include "shipman/study/study.hpp"

namespace shipman {
namespace {

/// The study's JSON without its run date, which two runs a second apart do not share.
std::string undated_json(const StudyResults& r) {
  auto j = study_json(r);
  j["provenance"].erase("date_utc");
  return j.dump();
}


const std::filesystem::path kShips = std::filesystem::path(SHIPMAN_SOURCE_DIR) / "data" / "ships";
const std::filesystem::path kExamples = std::filesystem::path(SHIPMAN_SOURCE_DIR) / "examples";

// The 35 deg turn to port and the 10/10 zig-zag, at model scale.
constexpr const char* kManeuvers = R"(
[maneuvers]
turning_parameter_rudder_deg = [35]
imo = false
[[maneuvers.zigzag]]
rudder_deg = 10.0
heading_deg = 10.0
first = "starboard"
duration_s = 120
)";

Study kvlcc2_study(const std::string& body) {
  return parse_study("[study]\ntitle = \"test\"\nbase = \"kvlcc2-model.toml\"\n" + std::string(kManeuvers) + body,
                     "test.toml", kShips);
}

std::string problem_of(const std::string& body) {
  try {
    kvlcc2_study(body);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::optional<double> metric(const CaseResult& c, const std::string& name) {
  for (const auto& [n, v] : c.metrics)
    if (n == name) return v;
  ADD_FAILURE() << "no metric " << name << " in case " << c.name;
  return std::nullopt;
}

StudyResults run_with(const Study& s, unsigned jobs) {
  StudyRunOptions o;
  o.jobs = jobs;
  return run_study(s, o);
}

TEST(MmgStudy, MmgKeysAndTheApproachSpeedReachTheModel) {
  const Study s = kvlcc2_study(R"(
[[case]]
name = "base"
[[case]]
name = "more yaw damping"
set = { mmg.hull.N_r = -0.06 }
[[case]]
name = "gamma_R-"
set = { mmg.rudder.gamma_R_minus = 0.5 }
[[case]]
name = "propeller aft"
set = { mmg.propeller.x_P = -0.5 }
[[case]]
name = "slower"
set = { approach.speed = "1.0 m/s" }
)");
  ASSERT_EQ(s.cases.size(), 5u);
  ASSERT_TRUE(s.cases[0].ship.model_as<MmgParameters>());
  EXPECT_DOUBLE_EQ(s.cases[0].ship.model_as<MmgParameters>()->hull.N_r, -0.049);
  EXPECT_DOUBLE_EQ(s.cases[1].ship.model_as<MmgParameters>()->hull.N_r, -0.06);
  EXPECT_DOUBLE_EQ(s.cases[2].ship.model_as<MmgParameters>()->rudder.straightening_minus, 0.5);
  EXPECT_DOUBLE_EQ(s.cases[2].ship.model_as<MmgParameters>()->rudder.straightening_plus, 0.640);  // the other sign as it was
  EXPECT_DOUBLE_EQ(s.cases[3].ship.model_as<MmgParameters>()->propeller.position, -0.5);
  EXPECT_DOUBLE_EQ(s.cases[4].ship.approach_speed, 1.0);
  EXPECT_EQ(s.coefficient_scale, 1.0);  // an MMG file has no coefficient scale

  const StudyResults r = run_with(s, 2);
  const auto td = [&](std::size_t i) { return *metric(r.cases[i], "turn_+35_tactical_diameter_m"); };
  for (const auto& c : r.cases) ASSERT_EQ(c.status, "ok") << c.name << ": " << c.message;
  // Each input moves the turn (more yaw damping: a wider circle; slower: a smaller one at
  // model scale, where R'_0 and the propeller's J change with the speed).
  EXPECT_GT(td(1), td(0) * 1.01);
  for (std::size_t i = 2; i < 5; ++i) EXPECT_NE(td(i), td(0)) << r.cases[i].name;
  // The revolutions (solved for self-propulsion at U0) follow the approach speed.
  EXPECT_LT(*metric(r.cases[4], "n0_rpm"), *metric(r.cases[0], "n0_rpm"));
  EXPECT_DOUBLE_EQ(*metric(r.cases[1], "n0_rpm"), *metric(r.cases[0], "n0_rpm"));  // N_r: not in X
}

TEST(MmgStudy, GridOverMmgKeysDoesNotDependOnTheNumberOfThreads) {
  const Study s = kvlcc2_study(R"(
[[grid]]
key = "mmg.hull.N_r"
values = [-0.045, -0.049, -0.055]
[[grid]]
key = "mmg.rudder.gamma_R_minus"
values = [0.35, 0.45]
[[grid]]
key = "approach.speed"
values = ["1.1 m/s", "1.179 m/s"]
)");
  ASSERT_EQ(s.cases.size(), 12u);
  EXPECT_EQ(s.cases[0].name, "N_r=-0.045, gamma_R_minus=0.35, speed=1.1 m/s");
  const StudyResults one = run_with(s, 1), two = run_with(s, 2);
  for (const auto& c : one.cases) EXPECT_EQ(c.status, "ok") << c.name << ": " << c.message;
  EXPECT_EQ(summary_csv(one), summary_csv(two));
  EXPECT_EQ(study_report(one), study_report(two));
  EXPECT_EQ(undated_json(one), undated_json(two));
  // The input columns are numbers named by the key (no coefficient scale), the speed in m/s.
  const std::string header = summary_csv(one).substr(0, summary_csv(one).find('\n'));
  EXPECT_NE(header.find(",mmg.hull.N_r,"), std::string::npos) << header;
  EXPECT_NE(header.find(",mmg.rudder.gamma_R_minus,"), std::string::npos) << header;
  EXPECT_NE(header.find(",approach.speed_m_per_s,"), std::string::npos) << header;
}

TEST(MmgStudy, MonteCarloOverMmgParametersDoesNotDependOnTheNumberOfThreads) {
  const Study s = kvlcc2_study(R"(
[monte_carlo]
count = 6
seed = 2015
[[monte_carlo.parameter]]
keys = ["mmg.hull.Y_*", "mmg.hull.N_*"]
distribution = "normal"
sd_percent = 5
[[monte_carlo.parameter]]
keys = ["mmg.rudder.gamma_R_*"]
distribution = "uniform"
half_width_percent = 10
[[monte_carlo.parameter]]
key = "mmg.propeller.x_P"
distribution = "normal"
sd = 0.02
)");
  ASSERT_EQ(s.cases.size(), 7u);
  // 6 Y and 6 N hull derivatives, the two gamma_R, x'_P: 15 sampled inputs.
  EXPECT_EQ(s.cases[1].inputs.size(), 15u);
  EXPECT_DOUBLE_EQ(s.cases[0].ship.model_as<MmgParameters>()->hull.N_r, -0.049);  // the nominal case: the base values
  for (std::size_t k = 1; k < s.cases.size(); ++k) {
    const MmgParameters& m = *s.cases[k].ship.model_as<MmgParameters>();
    EXPECT_NE(m.hull.N_r, -0.049);
    EXPECT_NE(m.hull.Y_vvv, -1.607);
    EXPECT_DOUBLE_EQ(m.hull.X_vv, -0.040);  // not sampled
    EXPECT_GE(m.rudder.straightening_minus, 0.395 * 0.9 - 1e-15);
    EXPECT_LE(m.rudder.straightening_minus, 0.395 * 1.1 + 1e-15);
  }
  const StudyResults one = run_with(s, 1), two = run_with(s, 2);
  for (const auto& c : one.cases) EXPECT_EQ(c.status, "ok") << c.name << ": " << c.message;
  EXPECT_EQ(summary_csv(one), summary_csv(two));
  EXPECT_EQ(statistics_csv(one), statistics_csv(two));
  EXPECT_EQ(study_report(one), study_report(two));
  EXPECT_EQ(undated_json(one), undated_json(two));
  // The samples spread the tactical diameter around the nominal one.
  double lo = 1e300, hi = -1e300;
  for (std::size_t k = 1; k < one.cases.size(); ++k) {
    const double td = *metric(one.cases[k], "turn_+35_tactical_diameter_m");
    lo = std::min(lo, td);
    hi = std::max(hi, td);
  }
  EXPECT_GT(hi - lo, 0.01 * *metric(one.cases[0], "turn_+35_tactical_diameter_m"));
}

TEST(MmgStudy, ACaseEqualsPredictWithTheSameSet) {
  const Study s = kvlcc2_study(R"(
[[case]]
name = "N_r"
set = { mmg.hull.N_r = -0.06, mmg.rudder.gamma_R_minus = 0.45, approach.speed = "1.1 m/s" }
)");
  const StudyResults r = run_with(s, 1);
  ASSERT_EQ(r.cases.at(0).status, "ok") << r.cases[0].message;
  // `shipman predict --set` of the same values (the CLI's path: load_ship_file with settings).
  const ShipFile f = load_ship_file(kShips / "kvlcc2-model.toml",
                                    {parse_setting("mmg.hull.N_r=-0.06", "--set"),
                                     parse_setting("mmg.rudder.gamma_R_minus=0.45", "--set"),
                                     parse_setting("approach.speed=1.1 m/s", "--set")},
                                    "--set");
  const Prediction p = predict(f.ship, s.cases[0].spec, s.cases[0].options);
  const std::vector<Metric> expected = case_metrics(p);
  ASSERT_EQ(r.cases[0].metrics.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(r.cases[0].metrics[i].first, expected[i].first);
    EXPECT_EQ(r.cases[0].metrics[i].second, expected[i].second) << expected[i].first;  // bit for bit
  }
  EXPECT_GT(expected.size(), 10u);
}

TEST(MmgStudy, ABadMmgKeyIsTheLoadersErrorNamingTheKey) {
  // An unknown key, at the study's line, with the loader's suggestion.
  std::string m = problem_of("[[case]]\nname = \"typo\"\nset = { mmg.hull.N_rr = -0.06 }\n");
  EXPECT_NE(m.find("test.toml:15: mmg.hull.N_rr: unknown key (did you mean \""), std::string::npos) << m;
  EXPECT_NE(m.find("(in case \"typo\")"), std::string::npos) << m;
  // A value the loader refuses, once, by the key the study set.
  m = problem_of("[[grid]]\nkey = \"mmg.propeller.D_P\"\nvalues = [\"-0.2 m\"]\n");
  EXPECT_NE(m.find("test.toml:15: mmg.propeller.D_P: must be positive, found \"-0.2 m\""), std::string::npos) << m;
  EXPECT_EQ(m.find("propeller.diameter"), std::string::npos) << m;  // no key the MMG file does not have
  // The Abkowitz sections are errors on an MMG ship: the loader says so.
  m = problem_of("[[case]]\nname = \"abkowitz\"\nset = { coefficients.NR = -0.05 }\n");
  EXPECT_NE(m.find("coefficients"), std::string::npos) << m;
  EXPECT_NE(m.find("(in case \"abkowitz\")"), std::string::npos) << m;
  // A Monte-Carlo pattern over Abkowitz coefficients matches nothing in an MMG file.
  m = problem_of(
      "[monte_carlo]\ncount = 2\n[[monte_carlo.parameter]]\nkeys = [\"coefficients.N*\"]\n"
      "distribution = \"normal\"\nsd_percent = 5\n");
  EXPECT_NE(m.find("the pattern \"coefficients.N*\" matches no numeric key"), std::string::npos) << m;
}

TEST(MmgStudy, TheBundledKvlcc2ExampleLoads) {
  const Study s = load_study_file(kExamples / "kvlcc2_monte_carlo" / "study.toml");
  EXPECT_EQ(s.kind, "monte_carlo");
  ASSERT_EQ(s.cases.size(), 201u);
  // 12 hull derivatives, the two gamma_R, w_P0 and x'_P.
  EXPECT_EQ(s.cases[1].inputs.size(), 16u);
  for (const auto& c : s.cases) EXPECT_EQ(c.invalid, "") << c.name;
}

}  // namespace
}  // namespace shipman
