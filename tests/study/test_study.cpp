// Studies (issue 4): the study file, case building, random numbers, the runner's
// determinism, shards and merge, failed cases, statistics.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <regex>
#include <sstream>
#include <utility>
#include <string>

#include "shipman/core/errors.hpp"
#include "shipman/core/units.hpp"
#include "shipman/study/results.hpp"
#include "shipman/model/validate.hpp"
#include "shipman/study/study.hpp"
#include "shipman/study/study_work.hpp"

namespace shipman {
namespace {

const std::filesystem::path kShips = std::filesystem::path(SHIPMAN_SOURCE_DIR) / "data" / "ships";

Study study_from(const std::string& body) {
  return parse_study("[study]\ntitle = \"test\"\nbase = \"mariner.toml\"\n" + body, "test.toml", kShips);
}

/// The message of the InputError `body` throws ("" when it does not throw).
std::string problem_of(const std::string& body) {
  try {
    study_from(body);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

double coefficient(const StudyCase& c, Coef k) { return c.ship.model_as<AbkowitzData>()->coefficients[k]; }

constexpr const char* kQuickManeuvers = R"(
[maneuvers]
turning_parameter_rudder_deg = [35]
imo = false
[[maneuvers.zigzag]]
rudder_deg = 20.0
heading_deg = 20.0
duration_s = 300
)";

// ---------------------------------------------------------------------------------------
// The study file.

TEST(StudyFile, NamedCasesOverrideShipFileKeysThroughTheLoader) {
  const Study s = study_from(R"(
[[case]]
name = "heavier"
set = { coefficients.NRDOT = 92.7, power_plant.law = "diesel", "approach.speed" = "12 kn" }
[[case]]
name = "classic"
[case.set]
steering.rate = "2.5 deg/s"
options.classic = true
)");
  ASSERT_EQ(s.cases.size(), 2u);
  EXPECT_EQ(s.kind, "cases");
  const StudyCase& a = s.cases[0];
  EXPECT_EQ(a.name, "heavier");
  EXPECT_NEAR(coefficient(a, Coef::NRDOT), 92.7e-5, 1e-15);  // in the file's scale (1e-5)
  ASSERT_TRUE(a.ship.model_as<AbkowitzData>()->propulsion);
  EXPECT_EQ(a.ship.model_as<AbkowitzData>()->propulsion->plant.torque_exponent, 0);
  EXPECT_NEAR(a.ship.approach_speed, 12 * units::kKnot, 1e-12);
  EXPECT_EQ(a.options.integrator.kind, IntegratorKind::Adaptive);
  ASSERT_EQ(a.inputs.size(), 3u);
  const StudyCase& b = s.cases[1];
  EXPECT_NEAR(b.ship.steering.rate, units::rad(2.5), 1e-12);
  EXPECT_NEAR(coefficient(b, Coef::NRDOT), 82.9e-5, 1e-15);  // the base value
  EXPECT_EQ(b.options.integrator.kind, IntegratorKind::Classic);
  EXPECT_EQ(b.options.initial_rudder, InitialRudder::Neutral);  // the computed start (docs/model.md section 8)
  EXPECT_EQ(b.options.printed_distances, PrintedDistances::Truncated);
}

TEST(StudyFile, StudyManeuversReplaceTheBaseFilesAndCasesCanChangeThem) {
  const Study s = study_from(std::string(kQuickManeuvers) + R"(
[[case]]
name = "10/10"
set = { "maneuvers.zigzag[0].rudder_deg" = 10.0, "maneuvers.zigzag[0].heading_deg" = 10.0 }
)");
  const StudyCase& c = s.cases.at(0);
  ASSERT_EQ(c.spec.zigzags.size(), 1u);
  EXPECT_NEAR(units::deg(c.spec.zigzags[0].rudder), 10.0, 1e-12);
  EXPECT_EQ(c.spec.turning_parameter_rudders.size(), 1u);
  EXPECT_FALSE(c.spec.spiral);
  EXPECT_FALSE(c.spec.imo);
}

TEST(StudyFile, GridIsTheProductOfItsAxesFirstAxisSlowest) {
  const Study s = study_from(R"(
[[grid]]
key = "coefficients.NRDOT"
values = [73.1, 92.7]
[[grid]]
key = "steering.rate"
start = 2
stop = 4
step = 1
unit = "deg/s"
)");
  ASSERT_EQ(s.cases.size(), 6u);
  EXPECT_EQ(s.kind, "grid");
  EXPECT_EQ(s.cases[0].name, "NRDOT=73.1, rate=2 deg/s");
  EXPECT_EQ(s.cases[5].name, "NRDOT=92.7, rate=4 deg/s");
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(s.cases[i].index, i);
    EXPECT_NEAR(coefficient(s.cases[i], Coef::NRDOT), (i < 3 ? 73.1 : 92.7) * 1e-5, 1e-15);
    EXPECT_NEAR(s.cases[i].ship.steering.rate, units::rad(2.0 + i % 3), 1e-12);
  }
}

TEST(StudyFile, GridRangeTakesTheBaseValuesUnitWhenNoneIsGiven) {
  const Study s = study_from("[[grid]]\nkey = \"steering.rate\"\nstart = 2.0\nstop = 3.0\nstep = 0.5\n");
  ASSERT_EQ(s.cases.size(), 3u);  // 2, 2.5, 3 deg/s: the base file writes "3.0 deg/s"
  EXPECT_NEAR(s.cases[1].ship.steering.rate, units::rad(2.5), 1e-12);
  EXPECT_EQ(s.cases[1].inputs[0].text, "2.5 deg/s");
}

TEST(StudyFile, CasesCrossedWithAGrid) {
  const Study s = study_from(R"(
[[case]]
name = "turbine"
[[case]]
name = "diesel"
set = { power_plant.law = "diesel" }
[[grid]]
key = "coefficients.NRDOT"
values = [73.1, 92.7]
)");
  ASSERT_EQ(s.cases.size(), 4u);
  EXPECT_EQ(s.kind, "cases x grid");
  EXPECT_EQ(s.cases[3].name, "diesel: NRDOT=92.7");
  EXPECT_EQ(s.cases[3].ship.model_as<AbkowitzData>()->propulsion->plant.torque_exponent, 0);
}

// Issue 11 item 4: the bounds are checked from the first case, before the others are built.
TEST(StudyFile, ObserverSeesTheFirstCaseAndTheCountBeforeTheOthers) {
  const std::string text = R"([study]
title = "t"
base = "mariner.toml"
[monte_carlo]
count = 50
seed = 7
[[monte_carlo.parameter]]
key = "coefficients.NR"
distribution = "normal"
sd_percent = 5
)";
  std::size_t first_calls = 0, seen_total = 0, last_built = 0, progress_calls = 0;
  StudyLoadObserver observer;
  observer.first_case = [&](const Study& so_far, std::size_t total) {
    ++first_calls;
    seen_total = total;
    EXPECT_EQ(so_far.cases.size(), 1u);
    EXPECT_EQ(so_far.cases.front().role, CaseRole::Nominal);
  };
  observer.progress = [&](std::size_t built, std::size_t total) {
    ++progress_calls;
    EXPECT_EQ(built, last_built + 1);
    EXPECT_EQ(total, 51u);
    last_built = built;
  };
  const Study s = parse_study(text, "t.toml", kShips, observer);
  EXPECT_EQ(first_calls, 1u);
  EXPECT_EQ(seen_total, 51u);
  EXPECT_EQ(progress_calls, 51u);
  EXPECT_EQ(s.cases.size(), 51u);
  // A refusal from the first case stops the building there.
  StudyLoadObserver refuse;
  std::size_t built_before_refusal = 0;
  refuse.progress = [&](std::size_t built, std::size_t) { built_before_refusal = built; };
  refuse.first_case = [](const Study&, std::size_t) { throw InputError({{"", 0, "--jobs", "too much"}}); };
  EXPECT_THROW(parse_study(text, "t.toml", kShips, refuse), InputError);
  EXPECT_EQ(built_before_refusal, 0u);  // first_case runs before the first progress call
}

TEST(StudyWork, EarlyEstimateTakesEveryCaseAsTheFirst) {
  const Study s = study_from(R"(
[monte_carlo]
count = 20
seed = 7
[[monte_carlo.parameter]]
key = "coefficients.NR"
distribution = "normal"
sd_percent = 5
)");
  for (unsigned shard = 0; shard < 3; ++shard) {
    StudyRunOptions o;
    o.jobs = 2;
    o.shard_index = shard;
    o.shard_count = 3;
    const StudyWork full = estimate_study_work(s, o);
    const StudyWork early = estimate_study_work(s.cases.front(), s.cases.size(), s.output, o);
    EXPECT_EQ(early.cases, full.cases);
    EXPECT_LE(early.memory_bytes, full.memory_bytes * (1 + 1e-12));  // what it refuses, the full check refuses
    EXPECT_GT(early.memory_bytes, 0.5 * full.memory_bytes);
    EXPECT_NEAR(early.output_bytes / full.output_bytes, 1, 0.1);
  }
}

TEST(StudyFile, MonteCarloExpandsPatternsAndLeavesZerosOut) {
  const Study s = study_from(R"(
[monte_carlo]
count = 5
seed = 7
[[monte_carlo.parameter]]
keys = ["coefficients.N*"]
exclude = ["coefficients.*DOT"]
distribution = "normal"
sd_percent = 5
[[monte_carlo.parameter]]
key = "approach.speed"
distribution = "uniform"
min = 14
max = 15      # the EHP table ends at 15 kn
unit = "kn"
)");
  ASSERT_EQ(s.cases.size(), 6u);  // the nominal case and 5 samples
  EXPECT_EQ(s.cases[0].role, CaseRole::Nominal);
  EXPECT_EQ(s.cases[1].role, CaseRole::Sample);
  // The MARINER's non-zero N coefficients: N0 ND NDDD NDVV NR NRVV NV NVDD NVVV (9).
  EXPECT_EQ(s.sampling.size(), 10u);
  EXPECT_EQ(s.cases[0].inputs.size(), 10u);
  EXPECT_NEAR(coefficient(s.cases[0], Coef::NV), -263.5e-5, 1e-15);  // nominal: the mean
  EXPECT_NEAR(s.cases[0].ship.approach_speed, 14.5 * units::kKnot, 1e-12);  // the middle of min, max
  for (std::size_t k = 1; k < s.cases.size(); ++k) {
    EXPECT_EQ(s.cases[k].invalid, "");
    EXPECT_NE(coefficient(s.cases[k], Coef::NV), -263.5e-5);
    EXPECT_EQ(coefficient(s.cases[k], Coef::NVRR), 0.0);  // 0 in the file: no spread
    EXPECT_DOUBLE_EQ(coefficient(s.cases[k], Coef::YV), -1160.4e-5);  // not sampled
    EXPECT_DOUBLE_EQ(coefficient(s.cases[k], Coef::NRDOT), 82.9e-5);  // excluded
    EXPECT_GE(s.cases[k].ship.approach_speed, 14 * units::kKnot);
    EXPECT_LE(s.cases[k].ship.approach_speed, 15 * units::kKnot);
  }
}

// The patterns are globs: "*" any run of characters, none included. A pattern of many
// stars that matches nothing is refused with its key; the matcher must not try every way
// of splitting the key between the stars (exponential: fuzz_study_file found one such
// pattern that ran for more than 30 s).
TEST(StudyFile, MonteCarloPatternsAreGlobs) {
  auto sampled = [](const std::string& pattern) {
    const Study s = study_from(R"(
[monte_carlo]
count = 1
[[monte_carlo.parameter]]
keys = [")" + pattern + R"("]
distribution = "normal"
sd_percent = 5
)");
    std::vector<std::string> keys;
    for (const auto& input : s.cases[0].inputs) keys.push_back(input.key);
    return keys;
  };
  EXPECT_EQ(sampled("coefficients.NRDOT*"), std::vector<std::string>{"coefficients.NRDOT"});
  EXPECT_EQ(sampled("*.NRDOT"), std::vector<std::string>{"coefficients.NRDOT"});
  EXPECT_EQ(sampled("c*s.N*DO*T"), (std::vector<std::string>{"coefficients.NRDOT", "coefficients.NVDOT"}));
  EXPECT_EQ(sampled("coef****ficients.NRD*O*T**"), std::vector<std::string>{"coefficients.NRDOT"});
  // Forty stars and a letter no key has: the old recursive matcher tried every way of
  // sharing a 20-character key among the stars, C(60, 20) ~ 4e15 of them, for each key.
  EXPECT_THROW(sampled(std::string(40, '*') + "Q"), InputError);
  EXPECT_THROW(sampled("c" + std::string(40, '*') + "e*Q*"), InputError);
}

TEST(StudyFile, MonteCarloSamplesDependOnSeedAndIndexOnly) {
  const std::string body = R"(
[monte_carlo]
count = 4
seed = SEED
[[monte_carlo.parameter]]
key = "coefficients.NR"
distribution = "normal"
sd = 8.3
)";
  auto with_seed = [&](int seed) { return study_from(std::regex_replace(body, std::regex("SEED"), std::to_string(seed))); };
  const Study a = with_seed(11), b = with_seed(11), c = with_seed(12);
  for (std::size_t k = 1; k <= 4; ++k) {
    EXPECT_EQ(coefficient(a.cases[k], Coef::NR), coefficient(b.cases[k], Coef::NR));
    EXPECT_NE(coefficient(a.cases[k], Coef::NR), coefficient(c.cases[k], Coef::NR));
  }
  // Case k draws from StudyRandom(seed, k), whatever else the study holds.
  StudyRandom rng(11, 3);
  EXPECT_DOUBLE_EQ(coefficient(a.cases[3], Coef::NR), (-166.0 + 8.3 * rng.normal()) * 1e-5);
}

TEST(StudyRandom, NormalDeviatesHaveZeroMeanAndUnitVariance) {
  double sum = 0, sum2 = 0, usum = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    StudyRandom rng(1965, static_cast<std::uint64_t>(k));
    const double z = rng.normal();
    sum += z;
    sum2 += z * z;
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    usum += u;
  }
  EXPECT_NEAR(sum / n, 0.0, 4.0 / std::sqrt(n));
  EXPECT_NEAR(sum2 / n, 1.0, 0.03);
  EXPECT_NEAR(usum / n, 0.5, 0.01);
}

// ---------------------------------------------------------------------------------------
// Bad study files: every problem at once, file, line and key named, before anything runs.

TEST(StudyFileErrors, UnknownKeysAreNamedWithLineAndSuggestion) {
  const std::string m = problem_of(R"(
[[case]]
name = "a"
set = { coefficients.NRDTO = 92.7 }
[[case]]
nmae = "b"
[optons]
)");
  EXPECT_NE(m.find("test.toml:7: coefficients.NRDTO: unknown key (did you mean \"NRDOT\"?) (in case \"a\")"), std::string::npos) << m;
  EXPECT_NE(m.find("test.toml:9: case[1].nmae: unknown key (did you mean \"name\"?)"), std::string::npos) << m;
  EXPECT_NE(m.find("test.toml:10: optons: unknown key (did you mean \"options\"?)"), std::string::npos) << m;
}

TEST(StudyFileErrors, BadValuesAreReportedAtTheStudyLineThatSetsThem) {
  const std::string m = problem_of(R"(
[options]
integrater = "classic"
[[case]]
name = "bad"
set = { steering.rate = "-2 deg/s", power_plant.law = "disel", options.step_s = 0 }
)");
  EXPECT_NE(m.find("test.toml:6: options.integrater: unknown option (did you mean \"integrator\"?)"), std::string::npos) << m;
  EXPECT_NE(m.find("test.toml:9: steering.rate: must be positive, found \"-2 deg/s\" (in case \"bad\")"), std::string::npos) << m;
  EXPECT_NE(m.find("test.toml:9: power_plant.law: expected one of"), std::string::npos) << m;
  EXPECT_NE(m.find("(did you mean \"diesel\"?)"), std::string::npos) << m;
  EXPECT_NE(m.find("test.toml:9: options.step_s:"), std::string::npos) << m;
}

TEST(StudyFileErrors, OptionsHaveTheBoundsOfTheCommandLine) {
  // One set of bounds (shipman/model/validate.hpp) for options.* and --step, --rtol, --max-step.
  const std::string m = problem_of("[options]\nstep_s = 200\nrtol = 0\nmax_step_s = \"long\"\nevents = \"first\"\n");
  EXPECT_NE(m.find("test.toml:5: options.step_s: " + classic_step_problem(200)), std::string::npos) << m;
  EXPECT_NE(m.find("test.toml:6: options.rtol: " + tolerance_problem(0)), std::string::npos) << m;
  EXPECT_NE(m.find("test.toml:7: options.max_step_s: expected a largest step in seconds, 1e-6 to 1e4, found the string"),
            std::string::npos) << m;
  EXPECT_NE(m.find("test.toml:8: options.events: expected one of \"interpolated\" \"first_step_reached\""), std::string::npos)
      << m;
}

TEST(StudyFileErrors, EmptyGridNegativeCountUnknownDistribution) {
  EXPECT_NE(problem_of("[[grid]]\nkey = \"coefficients.NRDOT\"\nvalues = []\n")
                .find("test.toml:6: grid[0].values: empty grid"),
            std::string::npos);
  EXPECT_NE(problem_of("[[grid]]\nkey = \"coefficients.NRDOT\"\nstart = 90\nstop = 80\nstep = 1\n")
                .find("test.toml:8: grid[0].step: empty grid: from 90 a step of 1 never reaches 80"),
            std::string::npos);
  const std::string mc = problem_of(R"(
[monte_carlo]
count = -5
[[monte_carlo.parameter]]
key = "coefficients.YV"
distribution = "normol"
sd_percent = 5
)");
  EXPECT_NE(mc.find("test.toml:6: monte_carlo.count: expected a positive whole number of samples"), std::string::npos) << mc;
  EXPECT_NE(mc.find("test.toml:9: monte_carlo.parameter[0].distribution: unknown distribution \"normol\" (did you mean \"normal\"?)"),
            std::string::npos)
      << mc;
}

TEST(StudyFileErrors, MoreMonteCarloMistakes) {
  const std::string m = problem_of(R"(
[monte_carlo]
count = 3
[[monte_carlo.parameter]]
keys = ["coefficients.Q*"]
distribution = "normal"
sd_percent = 5
[[monte_carlo.parameter]]
key = "coefficients.YV"
distribution = "normal"
[[monte_carlo.parameter]]
key = "coefficients.XRD"
distribution = "normal"
sd = 1
)");
  EXPECT_NE(m.find("the pattern \"coefficients.Q*\" matches no numeric key"), std::string::npos) << m;
  EXPECT_NE(m.find("a normal distribution needs one of sd (absolute) or sd_percent"), std::string::npos) << m;
  // XRD = 0.0 is in the file: absolute sd around 0 is allowed.
  EXPECT_EQ(m.find("XRD"), std::string::npos) << m;
}

TEST(StudyFileErrors, SameProblemInManyGridPointsIsReportedOnce) {
  const std::string m = problem_of(R"(
[[grid]]
key = "approach.speed"
values = ["12 kn", "25 kn", "30 kn"]
)");
  EXPECT_NE(m.find("must include the approach speed 25 kn; extend the table up to 25 kn"), std::string::npos) << m;
  EXPECT_NE(m.find("(docs/ship-file.md section 4) (in case \"speed=25 kn\")"), std::string::npos) << m;
  EXPECT_NE(m.find("must include the approach speed 30 kn"), std::string::npos) << m;
  const std::string many = problem_of("[[grid]]\nkey = \"coefficients.NRDTO\"\nvalues = [1, 2, 3]\n");
  EXPECT_NE(many.find("unknown key (did you mean \"NRDOT\"?) (in case \"NRDTO=1\" and 2 others)"), std::string::npos) << many;
}

TEST(StudyFileErrors, BaseFileAndTomlProblems) {
  EXPECT_NE(problem_of("[[case]]\nname = \"a\"\nset = { x = [ }\n").find("not valid TOML"), std::string::npos);
  try {
    parse_study("[study]\ntitle = \"t\"\nbase = \"nonexistent.toml\"\n", "t.toml", kShips);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.toml:3: study.base: cannot open the base ship file"), std::string::npos) << e.what();
  }
}

// ---------------------------------------------------------------------------------------
// Running: determinism, shards and merge, failed cases.

Study quick_monte_carlo(int count) {
  return study_from(std::string(kQuickManeuvers) + R"(
[monte_carlo]
count = )" + std::to_string(count) + R"(
seed = 2130
[[monte_carlo.parameter]]
keys = ["coefficients.YV", "coefficients.YR", "coefficients.NV", "coefficients.NR"]
distribution = "normal"
sd_percent = 5
)");
}

/// Through study.json text and back, as `merge` reads a shard.
StudyResults round_trip(const StudyResults& r) {
  return study_results_from_json(nlohmann::ordered_json::parse(study_json(r).dump(1)), "study.json");
}

TEST(StudyRun, SummaryDoesNotDependOnTheNumberOfThreads) {
  const Study s = quick_monte_carlo(12);
  StudyRunOptions one, two;
  one.jobs = 1;
  two.jobs = 2;
  const StudyResults a = run_study(s, one), b = run_study(s, two);
  ASSERT_EQ(a.cases.size(), 13u);
  EXPECT_EQ(summary_csv(a), summary_csv(b));
  EXPECT_EQ(statistics_csv(a), statistics_csv(b));
  EXPECT_EQ(study_report(a), study_report(b));
  for (const auto& c : a.cases) EXPECT_EQ(c.status, "ok") << c.message;
}

TEST(StudyRun, ShardsMergedGiveExactlyTheSingleRunSummary) {
  // study.json records the date: fixed here (docs/results.md section 3.0), so that the
  // merged file equals the single run's byte for byte.
  setenv("SOURCE_DATE_EPOCH", "1700000000", 1);
  const Study s = quick_monte_carlo(10);
  StudyRunOptions all;
  all.jobs = 2;
  const StudyResults single = run_study(s, all);
  std::vector<std::pair<std::string, StudyResults>> shards;
  for (unsigned i : {2u, 0u, 1u}) {  // any order
    StudyRunOptions o;
    o.jobs = 1;
    o.shard_index = i;
    o.shard_count = 3;
    StudyResults part = run_study(s, o);
    EXPECT_FALSE(part.complete());
    for (const auto& c : part.cases) EXPECT_EQ(c.index % 3, i);
    shards.emplace_back("shard" + std::to_string(i), round_trip(part));
  }
  const StudyResults merged = merge_study_results(shards);
  ASSERT_TRUE(merged.complete());
  EXPECT_EQ(summary_csv(merged), summary_csv(single));
  EXPECT_EQ(statistics_csv(merged), statistics_csv(single));
  EXPECT_EQ(study_report(merged), study_report(single));
  EXPECT_EQ(study_json(merged).dump(), study_json(round_trip(single)).dump());
  EXPECT_EQ(study_json(merged).at("provenance").at("date_utc"), "2023-11-14T22:13:20Z");
  EXPECT_EQ(study_json(merged).at("provenance").at("study_file_sha256").get<std::string>().size(), 64u);
  unsetenv("SOURCE_DATE_EPOCH");

  // A shard missing, a shard twice, another study: refused.
  auto message = [&](const std::vector<std::pair<std::string, StudyResults>>& v) {
    try {
      merge_study_results(v);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({shards[0], shards[1]}).find("cases are missing (1, 4, 7, 10)"), std::string::npos)
      << message({shards[0], shards[1]});
  EXPECT_NE(message({shards[0], shards[1], shards[2], shards[1]}).find("is also in shard0"), std::string::npos);
  StudyResults other = shards[2].second;
  other.fingerprint = "0000000000000000";
  EXPECT_NE(message({shards[0], shards[1], {"other", other}}).find("not the same study"), std::string::npos);
}

TEST(StudyRun, DivergingCaseIsFailedWithItsReasonAndTheOthersComplete) {
  const Study s = study_from(std::string(kQuickManeuvers) + R"(
[[case]]
name = "MARINER"
[[case]]
name = "violently unstable"
set = { coefficients.NR = 900.0 }
[[case]]
name = "diesel"
set = { power_plant.law = "diesel" }
)");
  const StudyResults r = run_study(s, {});
  ASSERT_EQ(r.cases.size(), 3u);
  EXPECT_EQ(r.cases[0].status, "ok");
  EXPECT_EQ(r.cases[1].status, "failed");
  EXPECT_NE(r.cases[1].message.find("failed"), std::string::npos) << r.cases[1].message;
  EXPECT_EQ(r.cases[2].status, "ok");
  const std::string csv = summary_csv(r);
  EXPECT_NE(csv.find("1,violently unstable,case,failed,"), std::string::npos) << csv;
  const std::string report = study_report(r);
  EXPECT_NE(report.find("FAILED AND INVALID CASES"), std::string::npos);
  EXPECT_NE(report.find("violently unstable  failed:"), std::string::npos) << report;
}

TEST(StudyRun, InvalidSampleIsReportedNotFatal) {
  // sd of 300 % on NRDOT: some samples have NRDOT < 0, which the loader rejects.
  const Study s = study_from(std::string(kQuickManeuvers) + R"(
[monte_carlo]
count = 20
seed = 3
[[monte_carlo.parameter]]
key = "coefficients.NRDOT"
distribution = "normal"
sd_percent = 300
)");
  std::size_t invalid = 0;
  for (const auto& c : s.cases)
    if (!c.invalid.empty()) {
      ++invalid;
      EXPECT_NE(c.invalid.find("coefficients.NRDOT"), std::string::npos) << c.invalid;
    }
  EXPECT_GT(invalid, 0u);
  EXPECT_LT(invalid, 20u);
}

// ---------------------------------------------------------------------------------------
// Measures and statistics.

TEST(StudyMetrics, PercentilesInterpolateBetweenOrderStatistics) {
  const std::vector<double> v{1, 2, 3, 4, 5};
  EXPECT_DOUBLE_EQ(percentile(v, 0.0), 1);
  EXPECT_DOUBLE_EQ(percentile(v, 0.5), 3);
  EXPECT_DOUBLE_EQ(percentile(v, 0.05), 1.2);
  EXPECT_DOUBLE_EQ(percentile(v, 0.95), 4.8);
  EXPECT_DOUBLE_EQ(percentile({7}, 0.95), 7);
}

TEST(StudyMetrics, SpiralLoopOfSyntheticSweeps) {
  auto pt = [](double rudder_deg, double r_deg_s) {
    SpiralPoint p;
    p.rudder = units::rad(rudder_deg);
    p.steady_yaw_rate = units::rad(r_deg_s);
    p.speed = 5;
    p.steady = true;
    return p;
  };
  // Down 3..-3, up -2..3; the sweeps differ at -1, 0, 1 (a loop), agree elsewhere.
  std::vector<SpiralPoint> pts;
  for (int d = 3; d >= -3; --d) pts.push_back(pt(d, d > -2 ? -0.5 : 0.5));
  for (int d = -2; d <= 3; ++d) pts.push_back(pt(d, d < 2 ? 0.5 : -0.5));
  const SpiralLoop loop = spiral_loop(pts, 100);
  EXPECT_NEAR(units::deg(loop.width), 3.0, 1e-9);  // -1.5 .. 1.5
  EXPECT_NEAR(units::deg(loop.height), 1.0, 1e-9);
  EXPECT_NEAR(loop.height_l_over_r, 100 * units::rad(1.0) / 5, 1e-12);
  // A single curve: no loop.
  std::vector<SpiralPoint> stable;
  for (int d = 3; d >= -3; --d) stable.push_back(pt(d, -0.1 * d));
  for (int d = -2; d <= 3; ++d) stable.push_back(pt(d, -0.1 * d));
  EXPECT_EQ(spiral_loop(stable, 100).width, 0.0);
}

TEST(StudyMetrics, StatisticsOverSamplesAndImoShares) {
  const Study s = quick_monte_carlo(8);
  const StudyResults r = run_study(s, {});
  const auto stats = study_statistics(r);
  auto find = [&](const std::string& name) {
    for (const auto& x : stats)
      if (x.name == name) return x;
    ADD_FAILURE() << name;
    return MetricStatistics{};
  };
  const auto td = find("turn_+35_tactical_diameter_m");
  EXPECT_EQ(td.n, 8u);
  ASSERT_TRUE(td.nominal);
  EXPECT_NEAR(*td.nominal, 2810 * units::kFoot, 2.0);  // docs/maneuvers.md, adaptive
  EXPECT_GT(td.sd, 0);
  EXPECT_LE(td.min, td.p5);
  EXPECT_LE(td.p5, td.p50);
  EXPECT_LE(td.p50, td.p95);
  EXPECT_LE(td.p95, td.max);
  EXPECT_EQ(find("n0_rpm").sd, 0);  // the X fit does not depend on Y and N
  const std::string csv = statistics_csv(r);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "metric,n,nominal,mean,sd,p5,p50,p95,min,max");
}


// ---------------------------------------------------------------------------------------
// summary.csv: numbers with the unit in the column name (issue 11, item 12).

/// The cells of one CSV line (no quoted commas in these tests' cells but the names).
std::vector<std::string> csv_cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  bool quoted = false;
  for (char ch : line) {
    if (ch == '"') quoted = !quoted;
    else if (ch == ',' && !quoted) out.push_back(std::exchange(cell, {}));
    else cell += ch;
  }
  out.push_back(cell);
  return out;
}

TEST(StudySummary, InputColumnsAreNumbersWithTheUnitInTheirName) {
  StudyResults r;
  r.kind = "cases";
  r.coefficient_scale = 1e-5;
  r.total_cases = 3;
  auto input = [](std::string key, std::string text, std::optional<double> value, std::string unit) {
    return StudyInput{std::move(key), std::move(text), value, std::move(unit)};
  };
  CaseResult a, b, c;
  a.index = 0, b.index = 1, c.index = 2;
  a.name = "a", b.name = "b", c.name = "c";
  a.status = b.status = c.status = "ok";
  a.inputs = {input("approach.speed", "12 kn", 12, "kn"), input("coefficients.NRDOT", "92.7", 92.7, ""),
              input("power_plant.law", "\"diesel\"", std::nullopt, "")};
  b.inputs = {input("approach.speed", "6 m/s", 6, "m/s"), input("coefficients.NRDOT", "73.1", 73.1, ""),
              input("power_plant.law", "\"turbine\"", std::nullopt, "")};
  c.inputs = {input("steering.rate", "2.5 deg/s", 2.5, "deg/s")};
  r.cases = {a, b, c};
  const std::string csv = summary_csv(r);
  std::istringstream lines(csv);
  std::string head, row0, row1, row2;
  std::getline(lines, head), std::getline(lines, row0), std::getline(lines, row1), std::getline(lines, row2);
  EXPECT_EQ(head, "index,name,role,status,message,approach.speed_kn,coefficients.NRDOT_x1e-05,power_plant.law,steering.rate_deg_per_s");
  const auto c0 = csv_cells(row0), c1 = csv_cells(row1), c2 = csv_cells(row2);
  ASSERT_EQ(c0.size(), 9u);
  EXPECT_EQ(c0[5], "12");
  EXPECT_EQ(c0[6], "92.7");
  EXPECT_EQ(c0[7], "diesel");  // text stays text (csv_field unquotes nothing here: the quotes are TOML's)
  // 6 m/s in the knots column: converted, a number.
  EXPECT_NEAR(std::stod(c1[5]), 6 / units::kKnot, 1e-12);
  EXPECT_EQ(c1[6], "73.1");
  EXPECT_EQ(c2[5], "");  // not set by the case
  EXPECT_EQ(c2[8], "2.5");
  for (const auto& cells : {c0, c1, c2})
    for (std::size_t k : {5u, 6u, 8u})
      EXPECT_EQ(cells[k].find(' '), std::string::npos) << "a number column holds \"" << cells[k] << "\"";
  // A column mixing numbers and text is text.
  r.cases[1].inputs[0] = input("approach.speed", "\"fast\"", std::nullopt, "");
  EXPECT_FALSE(input_column(r, "approach.speed").numeric);
  EXPECT_EQ(input_column(r, "approach.speed").name, "approach.speed");
  EXPECT_EQ(unit_suffix("deg/s"), "deg_per_s");
  EXPECT_EQ(unit_suffix("%"), "percent");
  EXPECT_EQ(unit_suffix("kn"), "kn");
}

TEST(StudySummary, GridOverAQuantityAndACoefficientGivesNumberColumns) {
  const Study s = study_from(std::string(kQuickManeuvers) +
                             "[[grid]]\nkey = \"steering.rate\"\nstart = 2.0\nstop = 3.0\nstep = 1.0\n"
                             "[[grid]]\nkey = \"coefficients.NRDOT\"\nvalues = [73.1, 92.7]\n");
  EXPECT_DOUBLE_EQ(s.coefficient_scale, 1e-5);  // the MARINER file's model.coefficient_scale
  StudyResults r;
  r.kind = s.kind;
  r.coefficient_scale = s.coefficient_scale;
  for (const auto& c : s.cases) r.cases.push_back(CaseResult{c.index, c.name, c.role, "ok", "", c.inputs, {}, "", nullptr});
  r.total_cases = r.cases.size();
  const std::string csv = summary_csv(r);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "index,name,role,status,message,steering.rate_deg_per_s,coefficients.NRDOT_x1e-05");
  EXPECT_NE(csv.find(",grid,ok,,3,92.7\n"), std::string::npos) << csv;
  // study.json keeps the scale, so that a merge names the columns alike.
  EXPECT_DOUBLE_EQ(study_results_from_json(study_json(r), "x").coefficient_scale, 1e-5);
}


// ---------------------------------------------------------------------------------------
// Monte-Carlo around cases and grid points (issue 11, item 12; docs/study.md section 3.4).

constexpr const char* kAroundGrid = R"(
[[grid]]
key = "steering.rate"
values = ["1 deg/s", "3 deg/s"]
[monte_carlo]
count = 3
seed = 11
[[monte_carlo.parameter]]
keys = ["coefficients.YV", "coefficients.NR"]
distribution = "normal"
sd_percent = 5
)";

TEST(StudyFile, MonteCarloAroundEachGridPointWithCommonRandomNumbers) {
  const Study s = study_from(kAroundGrid);
  EXPECT_EQ(s.kind, "monte_carlo x grid");
  ASSERT_EQ(s.cases.size(), 2u * (3 + 1));
  EXPECT_EQ(s.cases[0].name, "rate=1 deg/s: nominal");
  EXPECT_EQ(s.cases[0].role, CaseRole::Nominal);
  EXPECT_EQ(s.cases[3].name, "rate=1 deg/s: sample 3");
  EXPECT_EQ(s.cases[4].name, "rate=3 deg/s: nominal");
  EXPECT_EQ(s.cases[5].role, CaseRole::Sample);
  for (std::size_t k = 0; k < s.cases.size(); ++k) {
    EXPECT_EQ(s.cases[k].index, k);
    EXPECT_NEAR(units::deg(s.cases[k].ship.steering.rate), k < 4 ? 1.0 : 3.0, 1e-12) << k;
  }
  // Sample k draws the same values at every point, and they are those of a plain
  // Monte-Carlo with the same seed (StudyRandom(seed, k)).
  const Study plain = study_from(std::string(kAroundGrid).substr(std::string(kAroundGrid).find("[monte_carlo]")));
  for (std::size_t k = 1; k <= 3; ++k)
    for (Coef c : {Coef::YV, Coef::NR}) {
      EXPECT_DOUBLE_EQ(coefficient(s.cases[k], c), coefficient(s.cases[4 + k], c));
      EXPECT_DOUBLE_EQ(coefficient(s.cases[k], c), coefficient(plain.cases[k], c));
    }
  EXPECT_NE(coefficient(s.cases[1], Coef::YV), coefficient(s.cases[2], Coef::YV));
}

TEST(StudyFileErrors, MonteCarloAroundCasesChecksKeysAndSize) {
  // A key set by a case and sampled too.
  std::string m = problem_of(R"(
[[case]]
name = "fast gear"
set = { steering.rate = "4 deg/s" }
[monte_carlo]
count = 2
[[monte_carlo.parameter]]
key = "steering.rate"
distribution = "uniform"
half_width_percent = 10
)");
  EXPECT_NE(m.find("test.toml:11: steering.rate: sampled by [monte_carlo] and set by the case \"fast gear\""), std::string::npos) << m;
  // The combined size: 11 points x 100001 cases.
  m = problem_of(R"(
[[grid]]
key = "steering.rate"
start = 1.0
stop = 2.0
step = 0.1
[monte_carlo]
count = 100000
[[monte_carlo.parameter]]
key = "coefficients.YV"
distribution = "normal"
sd_percent = 5
)");
  EXPECT_NE(m.find("monte_carlo.count: 11 points x (100000 samples + the nominal case) = 1100011 cases; at most 1000000"),
            std::string::npos)
      << m;
}

TEST(StudyRun, MonteCarloAroundAGridHasStatisticsPerPointIndependentOfThreads) {
  const Study s = study_from(std::string(kQuickManeuvers) + kAroundGrid);
  StudyRunOptions one, two;
  one.jobs = 1;
  two.jobs = 2;
  const StudyResults a = run_study(s, one), b = run_study(s, two);
  EXPECT_EQ(statistics_csv(a), statistics_csv(b));
  EXPECT_EQ(summary_csv(a), summary_csv(b));
  const std::string csv = statistics_csv(a);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "point,metric,n,nominal,mean,sd,p5,p50,p95,min,max");
  const auto stats = study_statistics(a);
  std::size_t first = 0, second = 0;
  for (const auto& st : stats) {
    first += st.point == "rate=1 deg/s";
    second += st.point == "rate=3 deg/s";
    if (st.name == "turn_+35_tactical_diameter_m") {
      EXPECT_EQ(st.n, 3u) << st.point;
    }
  }
  EXPECT_GT(first, 0u);
  EXPECT_EQ(first, second);
  EXPECT_EQ(first + second, stats.size());
  // The statistics of a point are those of its own samples: the slower gear turns wider.
  auto mean_td = [&](const std::string& point) {
    for (const auto& st : stats)
      if (st.point == point && st.name == "turn_+35_tactical_diameter_m") return st.mean;
    return 0.0;
  };
  EXPECT_GT(mean_td("rate=1 deg/s"), mean_td("rate=3 deg/s"));
  EXPECT_NE(study_report(a).find("MONTE-CARLO AROUND THE POINT rate=3 deg/s"), std::string::npos);
}

}  // namespace
}  // namespace shipman
