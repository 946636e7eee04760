// The crash stop's outputs (docs/results.md 3.14 and section 5, docs/report.md section 4):
// the history rows, results.json's crash_stop and imo.stop, crash_stop.csv in the output
// set, the text report's CRASH STOP page and the IMO table's stopping lines, each checked
// against the run's own measures on the MARINER.
#include <gtest/gtest.h>

#include <algorithm>
#include <fmt/format.h>
#include <cmath>
#include <numbers>
#include <sstream>

#include "../support/reference.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/crash_stop_history.hpp"
#include "shipman/io/results_json.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/output_set.hpp"
#include "shipman/report/text_report.hpp"

namespace shipman {
namespace {

/// The MARINER with the crash stop alone (the IMO runs cost a minute in a debug build).
const Prediction& stop_prediction() {
  static const Prediction p = [] {
    const ShipFile f = load_ship_file(test::mariner_path());
    PredictionSpec spec;
    spec.crash_stop = true;
    return predict(f.ship, spec, PredictionOptions{});
  }();
  return p;
}

std::string render(const PiecewiseContent& c) {
  std::string text;
  for (std::size_t i = 0; i < c.pieces; ++i) c.render(i, text);
  return text;
}

TEST(CrashStopOutputs, TheMarinerStopsAndRowsFollowTheInterval) {
  const Prediction& p = stop_prediction();
  ASSERT_TRUE(p.crash_stop);
  const CrashStopRun& run = *p.crash_stop;
  ASSERT_TRUE(run.measures.stopped) << run.result.message;
  const std::vector<CrashStopRow> rows = crash_stop_rows(run, 20);
  ASSERT_GE(rows.size(), 3u);
  for (std::size_t i = 0; i + 1 < rows.size(); ++i) EXPECT_NEAR(rows[i].t, 20.0 * static_cast<double>(i), 1e-9);
  // The last row is the end of the run: u = 0 at the time to stop, the track run = the track reach.
  EXPECT_NEAR(rows.back().t, run.measures.time_to_stop, 1e-9);
  EXPECT_NEAR(rows.back().u, 0, 1e-6);
  EXPECT_NEAR(rows.back().track, run.measures.track_reach, 1e-6 * run.measures.track_reach);
  EXPECT_NEAR(rows.back().advance, run.measures.head_reach, 1e-6 * run.measures.track_reach);
  // The first row is the approach: power 2 pi n0 Q0.
  EXPECT_NEAR(rows.front().revolutions, run.measures.approach_revolutions, 1e-9);
  EXPECT_NEAR(rows.front().power, run.measures.approach_power, 1e-6 * run.measures.approach_power);
  // The revolutions pass through zero near the shaft reversal time.
  ASSERT_TRUE(run.measures.shaft_reversal_time);
  const auto first_astern = std::find_if(rows.begin(), rows.end(), [](const CrashStopRow& r) { return r.revolutions < 0; });
  ASSERT_NE(first_astern, rows.end());
  EXPECT_GE(first_astern->t, *run.measures.shaft_reversal_time);
  EXPECT_LT(first_astern->t, *run.measures.shaft_reversal_time + 20 + 1e-9);
  // Interval 0: every sample.
  EXPECT_EQ(crash_stop_rows(run, 0).size(), run.trajectory.size());
}

TEST(CrashStopOutputs, ResultsJsonHoldsTheMeasuresAndTheHistory) {
  const Prediction& p = stop_prediction();
  const CrashStopRun& run = *p.crash_stop;
  const auto j = results_json(p);
  ASSERT_TRUE(j.contains("crash_stop"));
  const auto& c = j["crash_stop"];
  const double L = p.ship.particulars.length_between_perpendiculars;
  EXPECT_TRUE(c["stopped"].get<bool>());
  EXPECT_DOUBLE_EQ(c["track_reach_m"].get<double>(), run.measures.track_reach);
  EXPECT_DOUBLE_EQ(c["track_reach_l"].get<double>(), run.measures.track_reach / L);
  EXPECT_DOUBLE_EQ(c["head_reach_m"].get<double>(), run.measures.head_reach);
  EXPECT_DOUBLE_EQ(c["lateral_deviation_m"].get<double>(), run.measures.lateral_deviation);
  EXPECT_DOUBLE_EQ(c["time_to_stop_s"].get<double>(), run.measures.time_to_stop);
  EXPECT_DOUBLE_EQ(c["shaft_reversal_time_s"].get<double>(), *run.measures.shaft_reversal_time);
  EXPECT_DOUBLE_EQ(c["time_step_s"].get<double>(), run.time_step);
  EXPECT_EQ(c["assumptions_engine"].get<std::string>(), p.ship.stopping->assumptions_engine);
  EXPECT_EQ(c["assumptions_propeller"].get<std::string>(), p.ship.stopping->assumptions_propeller);
  EXPECT_EQ(c["run"]["status"].get<std::string>(), std::string(outcome_name(run.result.outcome)));
  const auto& h = c["history"];
  ASSERT_EQ(h.size(), run.trajectory.size());  // the default history interval: every step
  EXPECT_DOUBLE_EQ(h.back()["t_s"].get<double>(), run.measures.time_to_stop);
  EXPECT_DOUBLE_EQ(h.back()["track_m"].get<double>(), run.trajectory.column(run.trajectory.size() - 1, kColumnTrack));
  EXPECT_DOUBLE_EQ(h.front()["revolutions_rev_s"].get<double>(), run.measures.approach_revolutions);
  for (const char* key : {"thrust_N", "torque_N_m", "power_W", "speed_kn", "engine_phase"})
    EXPECT_TRUE(h.front().contains(key)) << key;
  EXPECT_TRUE(j["imo"].is_null());  // not run here
}

TEST(CrashStopOutputs, TheOutputSetHasCrashStopCsvWithEveryRow) {
  const Prediction& p = stop_prediction();
  const auto files = prediction_text_outputs(p);
  const auto it = std::find_if(files.begin(), files.end(), [](const NamedOutput& f) { return f.name == "crash_stop.csv"; });
  ASSERT_NE(it, files.end());
  const std::string csv = render(it->content);
  std::istringstream in(csv);
  std::string header, line, last;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("t [s],advance [m],transfer [m],track [m],u [m/s]", 0), 0u) << header;
  EXPECT_NE(header.find("revolutions [rev/s],thrust [N],torque [N m],engine torque [N m],power [W]"),
            std::string::npos);
  std::size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    last = line;
  }
  EXPECT_EQ(n, p.crash_stop->trajectory.size());
  const auto cells = test::split_csv_line(last);
  ASSERT_EQ(cells.size(), 17u);
  EXPECT_NEAR(std::stod(cells[0]), p.crash_stop->measures.time_to_stop, 1e-9);
  EXPECT_NEAR(std::stod(cells[3]), p.crash_stop->measures.track_reach, 1e-6);
}

TEST(CrashStopOutputs, TheTextReportHasACrashStopPageWithTheMeasures) {
  const Prediction& p = stop_prediction();
  const CrashStopMeasures& m = p.crash_stop->measures;
  const std::string text = text_report(p);
  EXPECT_NE(text.find("CRASH STOP (FULL ASTERN) ."), std::string::npos);  // in the contents
  EXPECT_NE(text.find("CRASH STOP: FULL ASTERN ORDERED AT TIME 0 FROM 15.00 KNOTS"), std::string::npos);
  // The MARINER prints in feet, whole feet to one decimal in the history and the measures.
  const double ft = units::kFoot;
  const double L = p.ship.particulars.length_between_perpendiculars;
  EXPECT_NE(text.find(fmt::format("{:>12}  FT  ({:.2f} L)", fmt::format("{:.1f}", m.track_reach / ft), m.track_reach / L)),
            std::string::npos);
  EXPECT_NE(text.find(fmt::format("{:12.1f}  SEC", m.time_to_stop)), std::string::npos);
  EXPECT_NE(text.find("ENGINE:    STEAM TURBINE"), std::string::npos);
  EXPECT_NE(text.find("PROPELLER: WAGENINGEN B4-70"), std::string::npos);
  for (const char* column : {"THRUST", "TORQUE", "POWER", "ADVANCE", "TRANSFER", "HEADING", "PHASE", "*10-5 LB", "HP"})
    EXPECT_NE(text.find(column), std::string::npos) << column;
}

TEST(CrashStopOutputs, TheImoTableNamesTheMeasuresAndAssumptions) {
  const Prediction& p = stop_prediction();
  ImoResult imo;
  imo.assessment.length = p.ship.particulars.length_between_perpendiculars;
  imo.assessment.speed = p.ship.approach_speed;
  imo.stop = *p.crash_stop;
  imo.stop_assumptions_engine = p.ship.stopping->assumptions_engine;
  imo.stop_assumptions_propeller = p.ship.stopping->assumptions_propeller;
  imo::Criterion c{"stopping ability: track reach", "5.5", "L", p.crash_stop->measures.track_reach / imo.assessment.length,
                   imo::kTrackReachLimit, "measured"};
  imo.assessment.criteria.push_back(c);
  const std::string table = imo_table(imo, true);
  EXPECT_EQ(table.find("IT NEEDS AN ASTERN-THRUST MODEL"), std::string::npos);
  EXPECT_NE(table.find("STOPPING ABILITY (CRASH STOP: FULL ASTERN FROM 15.00 KNOTS"), std::string::npos);
  for (const char* s : {"TRACK REACH", "HEAD REACH", "LATERAL DEVIATION", "TIME TO STOP", "SHAFT REVERSAL TIME",
                        "TRACK REACH LIMIT 15 L", "THE STOPPING FIGURES REST ON THESE ASSUMPTIONS"})
    EXPECT_NE(table.find(s), std::string::npos) << s;
  std::string engine = p.ship.stopping->assumptions_engine;
  for (char& ch : engine) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  EXPECT_NE(table.find("ENGINE:    " + engine), std::string::npos);
  // Not assessed: the criterion's reason instead.
  ImoResult none;
  none.assessment.length = imo.assessment.length;
  none.assessment.speed = imo.assessment.speed;
  none.assessment.criteria.push_back({"stopping ability: track reach", "5.5", "L", std::nullopt, imo::kTrackReachLimit,
                                      "not assessed: the ship file has no [stopping] table", false});
  EXPECT_NE(imo_table(none, true).find("STOPPING ABILITY IS NOT ASSESSED: THE SHIP FILE HAS NO [STOPPING] TABLE"),
            std::string::npos);
}

}  // namespace
}  // namespace shipman
