// The written histories (io/history_csv.hpp, docs/results.md section 5): sampling at an
// interval, the classic integrator's whole steps, the spiral's and pull-out's step and
// phase columns, one unit system in the header.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "shipman/io/history_csv.hpp"
#include "shipman/prediction/validate.hpp"

using namespace shipman;

namespace {

/// x0 = t^3, psi = sin t (rates stored as the integrator stores them), rudder = 2 t,
/// at the times given.
Trajectory cubic_trajectory(const std::vector<double>& times) {
  Trajectory tr;
  for (double t : times) {
    Sample s;
    s.t = t;
    s.x.u = 5;
    s.x.x0 = t * t * t;
    s.x.psi = std::sin(t);
    s.xdot[kX0] = 3 * t * t;
    s.xdot[kPsi] = std::cos(t);
    s.xdot[kU] = 0;
    s.rudder = 2 * t;
    tr.push(s);
  }
  return tr;
}

}  // namespace

TEST(HistoryRows, AnIntervalGivesRowsOnTheGridFromTheInterpolant) {
  const Trajectory tr = cubic_trajectory({0, 0.7, 2.9, 3.0, 6.1, 9.95});
  const auto rows = history_rows(tr, {0.5, {}});
  ASSERT_EQ(rows.size(), 20u);  // 0, 0.5, ... 9.5: the last multiple before 9.95
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const double t = 0.5 * static_cast<double>(k);
    EXPECT_DOUBLE_EQ(rows[k].t, t);
    // Cubic Hermite through exact values and rates reproduces a cubic exactly.
    EXPECT_NEAR(rows[k].x.x0, t * t * t, 1e-9 * std::max(1.0, t * t * t)) << t;
    EXPECT_NEAR(rows[k].rudder, 2 * t, 1e-12) << t;
    EXPECT_EQ(rows[k].step, 0);
  }
  // Between samples 3.1 s apart the row is the trajectory's interpolant, not a neighbour.
  EXPECT_EQ(rows[9].x.psi, tr.at(4.5).psi);
  EXPECT_NE(rows[9].x.psi, tr[3].x.psi);
  EXPECT_NE(rows[9].x.psi, tr[4].x.psi);
  // 0: every recorded sample as it is.
  const auto all = history_rows(tr, {0, {}});
  ASSERT_EQ(all.size(), tr.size());
  for (std::size_t k = 0; k < all.size(); ++k) EXPECT_EQ(all[k].t, tr[k].t);
}

TEST(HistoryRows, TheClassicIntegratorGivesEveryKthStepAsItIs) {
  std::vector<double> times;
  for (int k = 0; k <= 40; ++k) times.push_back(0.25 * k);
  const Trajectory tr = cubic_trajectory(times);
  const auto rows = history_rows(tr, {1.0, 0.25});
  ASSERT_EQ(rows.size(), 11u);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(rows[k].t, tr[4 * k].t);
    EXPECT_EQ(rows[k].x.x0, tr[4 * k].x.x0);
  }
  EXPECT_DOUBLE_EQ(classic_interval(1.0, 0.3), 0.9);  // the reverse spiral's default, rounded
  EXPECT_DOUBLE_EQ(classic_interval(0.1, 0.25), 0.25);
}

TEST(HistoryRows, IntervalsAreCheckedAgainstTheIntegrator) {
  IntegratorOptions classic;
  classic.kind = IntegratorKind::Classic;
  classic.classic_step = 1;
  EXPECT_EQ(history_interval_problem(0, classic), "");
  EXPECT_EQ(history_interval_problem(4, classic), "");
  EXPECT_NE(history_interval_problem(2.5, classic).find("a whole number of its 1 s steps, found 2.5"),
            std::string::npos);
  EXPECT_EQ(history_interval_problem(2.5, IntegratorOptions{}), "");
  EXPECT_NE(history_interval_problem(-1, {}), "");
  EXPECT_NE(history_interval_problem(1e9, {}), "");
  EXPECT_NE(history_interval_problem(NAN, {}), "");
  PredictionOptions o;
  o.history.interval = 1e-9;
  ASSERT_EQ(validate(o).size(), 1u);
  EXPECT_EQ(validate(o)[0].key, "options.history_interval_s");
}

TEST(HistoryTables, SpiralRowsCarryTheirStepAndTheSteadyWindow) {
  SpiralRun run;
  std::vector<double> times;
  for (int k = 0; k <= 30; ++k) times.push_back(k);
  run.trajectory = cubic_trajectory(times);
  run.steps = {{0.1, 0, 10, true}, {0.05, 10, 20, false}, {0, 20, 30, true}};
  const HistoryTable t = spiral_history(run, 3, {});
  EXPECT_TRUE(t.step_column);
  EXPECT_TRUE(t.phase_column);
  ASSERT_EQ(t.rows.size(), 31u);
  for (const HistoryRow& r : t.rows) {
    const int step = r.t < 10 ? 1 : r.t < 20 ? 2 : 3;
    EXPECT_EQ(r.step, step) << r.t;
    const bool steady = (step == 1 && r.t >= 7) || (step == 3 && r.t >= 27);
    EXPECT_EQ(r.phase, steady ? "steady" : "settling") << r.t;
  }
  const std::string csv = history_csv(t);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t [s],rudder [deg],advance [m],transfer [m],speed [m/s],heading [deg],yaw rate [deg/s],drift [deg],"
            "u [m/s],v [m/s],step,phase");
  EXPECT_NE(csv.find("\n8,"), std::string::npos);
  EXPECT_NE(csv.find(",1,steady\n9,"), std::string::npos) << "t = 8 s: step 1, steady";
}

TEST(HistoryTables, PullOutAndReverseSpiralRows) {
  PullOutRun pull;
  pull.trajectory = cubic_trajectory({0, 1, 2, 3, 4});
  pull.t_release = 2;
  const HistoryTable p = pull_out_history(pull, {});
  EXPECT_FALSE(p.step_column);
  ASSERT_EQ(p.rows.size(), 5u);
  EXPECT_EQ(p.rows[1].phase, "turn");
  EXPECT_EQ(p.rows[2].phase, "release");
  EXPECT_EQ(p.rows[4].phase, "release");
  const std::string csv = history_csv(p);
  EXPECT_EQ(csv.substr(csv.find("v [m/s]"), 14), "v [m/s],phase\n");

  ReverseSpiralRun reverse;
  reverse.trajectory = cubic_trajectory({0, 1, 2, 3, 4, 5, 6});
  reverse.points.resize(3);
  reverse.points[0].time = 2;
  reverse.points[1].time = 3;
  reverse.points[2].time = 1;
  const HistoryTable r = reverse_spiral_history(reverse, {});
  EXPECT_FALSE(r.phase_column);
  const std::vector<int> steps = {1, 1, 2, 2, 2, 3, 3};
  for (std::size_t k = 0; k < r.rows.size(); ++k) EXPECT_EQ(r.rows[k].step, steps[k]) << k;
}

TEST(HistoryTables, OneUnitSystemPerFile) {
  const std::string csv = history_csv(cubic_trajectory({0, 1}));
  const std::string head = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(head.find("[kn]"), std::string::npos) << head;
  EXPECT_NE(head.find("speed [m/s]"), std::string::npos) << head;
  EXPECT_NE(csv.find("\n0,0,0,0,5,0,0,-0,5,0\n"), std::string::npos) << csv;  // U = u = 5 m/s
}
