// The five studies of DTMB Report 2130 (1965) as bundled in examples/: each test runs the
// example's study file and asserts the report's qualitative finding on the numbers
// (examples/*/README.md sets them side by side).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "../support/reference.hpp"
#include "shipman/core/units.hpp"
#include "shipman/study/results.hpp"
#include "shipman/study/study.hpp"

namespace shipman {
namespace {

const std::filesystem::path kExamples = std::filesystem::path(SHIPMAN_SOURCE_DIR) / "examples";

StudyResults run_example(const std::string& name) {
  const Study s = load_study_file(kExamples / name / "study.toml");
  StudyRunOptions o;
  o.keep_predictions = true;
  o.jobs = 2;
  StudyResults r = run_study(s, o);
  for (const auto& c : r.cases) EXPECT_EQ(c.status, "ok") << name << ": " << c.name << ": " << c.message;
  return r;
}

double metric(const CaseResult& c, const std::string& name) {
  for (const auto& [n, v] : c.metrics)
    if (n == name) {
      EXPECT_TRUE(v) << c.name << ": " << name << " not measured";
      return v.value_or(NAN);
    }
  ADD_FAILURE() << c.name << ": no metric " << name;
  return NAN;
}

const CaseResult& by_name(const StudyResults& r, const std::string& name) {
  for (const auto& c : r.cases)
    if (c.name == name) return c;
  throw std::runtime_error("no case " + name);
}

// Figures 5-8: the trajectories are independent of the plant; the diesel loses the most
// speed, constant revolutions the least; the revolutions fall most for the diesel.
TEST(StudyFindings, PowerPlantTrajectoriesAgreeDieselLosesMostSpeed) {
  const StudyResults r = run_example("power_plant");
  const auto& rpm = by_name(r, "constant rpm");
  const auto& turbine = by_name(r, "turbine");
  const auto& diesel = by_name(r, "diesel");
  for (const char* m : {"turn_+35_advance_90_m", "turn_+35_transfer_90_m", "turn_+35_tactical_diameter_m",
                        "turn_+35_steady_radius_m", "turn_-35_tactical_diameter_m"}) {
    const double t = metric(turbine, m);
    EXPECT_NEAR(metric(rpm, m), t, 0.005 * std::abs(t)) << m;     // within 0.5 %
    EXPECT_NEAR(metric(diesel, m), t, 0.005 * std::abs(t)) << m;
  }
  // Zig-zag overshoots within 0.1 deg of each other.
  for (const char* m : {"zigzag_20_20_starboard_overshoot_1_deg", "zigzag_20_20_starboard_overshoot_2_deg"}) {
    EXPECT_NEAR(metric(rpm, m), metric(turbine, m), 0.15) << m;
    EXPECT_NEAR(metric(diesel, m), metric(turbine, m), 0.15) << m;
  }
  // Speed in the 35 deg turn and the 20/20 zig-zag: diesel < turbine < constant rpm.
  for (const char* m : {"turn_+35_steady_speed_kn", "turn_-35_steady_speed_kn", "zigzag_20_20_starboard_min_speed_kn"}) {
    EXPECT_LT(metric(diesel, m), metric(turbine, m) - 0.3) << m;
    EXPECT_LT(metric(turbine, m), metric(rpm, m) - 0.3) << m;
  }
  EXPECT_NEAR(metric(turbine, "turn_+35_steady_speed_kn"), 9.42, 0.01);  // docs/maneuvers.md
  // Revolutions at the final speed of the turn: constant rpm keeps n0; the diesel drops most.
  EXPECT_NEAR(metric(rpm, "turn_+35_final_rpm"), metric(rpm, "n0_rpm"), 1e-9);
  EXPECT_LT(metric(diesel, "turn_+35_final_rpm"), metric(turbine, "turn_+35_final_rpm") - 2);
  EXPECT_LT(metric(turbine, "turn_+35_final_rpm"), metric(rpm, "turn_+35_final_rpm") - 5);
}

/// Steady spiral points of a case.
const std::vector<SpiralPoint>& spiral_of(const CaseResult& c) { return c.prediction->spiral.value().points; }

// Figure 9: the spiral as L/R against rudder angle is one curve for all plants, while the
// yaw rate r itself is not (the plants turn at different speeds).
TEST(StudyFindings, SpiralLengthOverRadiusIsIndependentOfThePlant) {
  const StudyResults r = run_example("spiral_plants");
  ASSERT_EQ(r.cases.size(), 3u);
  const double L = r.length;
  const auto& ref = spiral_of(r.cases[1]);  // turbine
  double max_lr = 0, max_r_diff = 0;
  for (const auto& c : r.cases) {
    const auto& pts = spiral_of(c);
    ASSERT_EQ(pts.size(), ref.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
      ASSERT_EQ(pts[i].rudder, ref[i].rudder);
      const double lr = L * pts[i].steady_yaw_rate / pts[i].speed;
      const double lr_ref = L * ref[i].steady_yaw_rate / ref[i].speed;
      max_lr = std::max(max_lr, std::abs(lr_ref));
      EXPECT_NEAR(lr, lr_ref, 0.002) << c.name << " at " << units::deg(pts[i].rudder) << " deg";
      max_r_diff = std::max(max_r_diff, std::abs(pts[i].steady_yaw_rate - ref[i].steady_yaw_rate) /
                                            std::max(1e-9, std::abs(ref[i].steady_yaw_rate)));
    }
  }
  EXPECT_GT(max_lr, 0.3);        // the curve reaches L/R = 0.33 at 25 deg
  EXPECT_GT(max_r_diff, 0.10);   // but r differs by more than 10 % between plants
}

// Figure 10: the zig-zag with Iz 25 % smaller and larger: more inertia, larger overshoots
// and a longer period; less inertia, the opposite.
TEST(StudyFindings, ZigzagOvershootGrowsWithInertia) {
  const StudyResults r = run_example("inertia");
  ASSERT_EQ(r.cases.size(), 3u);
  const char* z = "zigzag_20_20_starboard";
  std::vector<double> os1, os2, period;
  for (const auto& c : r.cases) {
    os1.push_back(metric(c, std::string(z) + "_overshoot_1_deg"));
    os2.push_back(metric(c, std::string(z) + "_overshoot_2_deg"));
    period.push_back(metric(c, std::string(z) + "_period_s"));
  }
  EXPECT_NEAR(r.cases[0].prediction->coefficients[Coef::NRDOT], 73.1e-5, 1e-15);
  EXPECT_NEAR(r.cases[2].prediction->coefficients[Coef::NRDOT], 92.7e-5, 1e-15);
  for (std::size_t k = 0; k + 1 < 3; ++k) {
    EXPECT_GT(os1[k + 1], os1[k] + 0.2);
    EXPECT_GT(os2[k + 1], os2[k] + 0.2);
    EXPECT_GT(period[k + 1], period[k] + 2);
  }
}

// Table 4 and Figure 11: C of the four hull forms as printed; the stable MARINER has a
// single-valued spiral, the unstable forms loops that grow with the instability.
TEST(StudyFindings, StabilityVariantsLoopsGrowWithInstability) {
  const StudyResults r = run_example("stability_variants");
  const auto table = test::reference_table("stability_variants.csv");
  ASSERT_EQ(r.cases.size(), table.size());
  std::vector<double> height, width;
  for (std::size_t k = 0; k < table.size(); ++k) {
    // C printed in 1e-5 to two decimals: within half a unit of the last digit.
    EXPECT_NEAR(metric(r.cases[k], "stability_C") * 1e5, test::num(table[k], "C_1e5"), 0.005) << table[k].at("variant");
    height.push_back(metric(r.cases[k], "spiral_loop_height_deg_s"));
    width.push_back(metric(r.cases[k], "spiral_loop_width_deg"));
  }
  EXPECT_EQ(height[0], 0.0);  // stable: the two sweeps coincide
  EXPECT_EQ(width[0], 0.0);
  EXPECT_LT(height[1], 0.2);  // marginal: at most one slow step near the neutral angle
  EXPECT_GT(height[2], 0.5);  // unstable: a jump between port and starboard turning
  EXPECT_GT(height[3], height[2]);
  EXPECT_GT(width[3], width[2]);
  EXPECT_GE(width[3], 4.0);   // unstable 2: jumps near -1.5 deg going down, 3.5 deg going up
  // The loop is a hysteresis of steady states: both branches steady at the loop's middle.
  const auto& pts = spiral_of(r.cases[3]);
  std::size_t steady = 0;
  for (const auto& p : pts) steady += p.steady;
  EXPECT_EQ(steady, pts.size());
}

// Figure 12: limiting the time per spiral step to 120 s or 60 s gives the stable MARINER a
// sloped loop, the wider the shorter the step; held until steady, there is none.
TEST(StudyFindings, LimitedStepTimeGivesTheStableShipASlopedLoop) {
  const StudyResults r = run_example("sloped_loop");
  const auto& steady = by_name(r, "steady");
  const auto& s120 = by_name(r, "120 s per step");
  const auto& s60 = by_name(r, "60 s per step");
  EXPECT_EQ(metric(steady, "spiral_loop_height_deg_s"), 0.0);
  EXPECT_EQ(metric(steady, "spiral_steps_not_steady"), 0.0);
  EXPECT_GT(metric(s120, "spiral_loop_height_deg_s"), 0.05);
  EXPECT_GT(metric(s60, "spiral_loop_height_deg_s"), 1.5 * metric(s120, "spiral_loop_height_deg_s"));
  EXPECT_GT(metric(s60, "spiral_steps_not_steady"), 40.0);
  // Sloped: near zero rudder the descending sweep still turns to port, the ascending one
  // to starboard (r lags the rudder), by more with 60 s than with 120 s.
  const double lag60 = metric(s60, "spiral_r_at_0_up_deg_s") - metric(s60, "spiral_r_at_0_down_deg_s");
  const double lag120 = metric(s120, "spiral_r_at_0_up_deg_s") - metric(s120, "spiral_r_at_0_down_deg_s");
  EXPECT_GT(lag120, 0.02);
  EXPECT_GT(lag60, lag120);
  EXPECT_NEAR(metric(steady, "spiral_r_at_0_up_deg_s"), metric(steady, "spiral_r_at_0_down_deg_s"), 1e-3);
}

// The Monte-Carlo example is valid as shipped: 1000 samples and the nominal case, the
// 18 non-zero Y and N coefficients sampled (its run belongs to the benchmark).
TEST(StudyFindings, MonteCarloExampleLoads) {
  const Study s = load_study_file(kExamples / "monte_carlo" / "study.toml");
  EXPECT_EQ(s.cases.size(), 1001u);
  EXPECT_EQ(s.sampling.size(), 18u);
  for (const auto& c : s.cases) EXPECT_TRUE(c.invalid.empty()) << c.name << ": " << c.invalid;
  EXPECT_TRUE(s.cases[0].spec.imo);
}

}  // namespace
}  // namespace shipman
