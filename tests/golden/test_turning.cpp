// Golden test: the report's page 4, the two 35 deg rows of the turning-circle parameter
// table (tests/golden/data/turning_35deg.csv), with `--classic` (the 1965 integrator,
// events at the first step reached, the rudder starting at the computed neutral angle
// -N0/ND = 1.156 deg, which the report prints as 1.2 deg; docs/model.md section 8).
//
// Three levels:
//  1. tolerances of 3 ft, 1 s, 0.1 deg, 0.02 kn;
//  2. the printed digits, read as XPMC printed them (distances truncated toward zero, the
//     steady radius, drift and speed rounded; docs/report.md): every cell within one unit
//     of its last printed digit, and 19 of the 20 equal to it. The one that moves is the
//     -35 deg TRANSFER: 1168.15 ft with the computed start against the printed 1167 (with
//     the start rounded to 1.2 deg it is 1167.90). The team's reading of the report is
//     that its other page-4 rows and its page-5 history (not transcribed here) are
//     reproduced with the computed start and not with the rounded one: the computed start
//     is the 1965 program's, and the printed 1.2 deg only its rounding;
//  3. with `--initial-rudder rounded` (the printed 1.2 deg), every cell of the two rows
//     equals the printed digit: a check that the step order and event rules are right.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "../support/reference.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/prediction.hpp"

using namespace shipman;
using namespace shipman::test;

namespace {

Prediction classic_35(InitialRudder start) {
  const ShipFile f = load_ship_file(mariner_path());
  PredictionSpec spec;
  spec.turning_parameter_rudders = {units::rad(35.0)};
  PredictionOptions options = classic_1965_options();
  options.initial_rudder = start;
  return predict(f.ship, spec, options);
}

const Prediction& classic_prediction() {
  static const Prediction p = classic_35(classic_1965_options().initial_rudder);
  return p;
}

const TurningParameters& row_for(const Prediction& p, double rudder_deg) {
  for (const auto& t : p.turning_parameters)
    if (std::abs(units::deg(t.parameters.rudder) - rudder_deg) < 1e-9) return t.parameters;
  throw std::runtime_error("no turning row");
}
const TurningParameters& row_for(double rudder_deg) { return row_for(classic_prediction(), rudder_deg); }

/// One printed cell of page 4: as XPMC printed it, the reference, and the printed unit.
struct Cell {
  std::string column;
  double printed, reference, unit;
};

std::vector<Cell> printed_cells(const TurningParameters& q, const Row& ref) {
  const double ft = units::kFoot;
  auto truncated = [&](const std::optional<double>& metres) { return std::trunc(*metres / ft); };
  auto rounded = [](double x, double per_unit) { return std::round(x * per_unit) / per_unit; };
  return {
      {"ADVANCE", truncated(q.advance_90), num(ref, "advance_90_ft"), 1},
      {"TRANSFER", truncated(q.transfer_90), num(ref, "transfer_90_ft"), 1},
      {"MAX ADVANCE", truncated(q.max_advance), num(ref, "max_advance_ft"), 1},
      {"TACT DIAM", truncated(q.tactical_diameter), num(ref, "tactical_diameter_ft"), 1},
      {"TIME (90)", *q.time_90, num(ref, "time_90_s"), 1},
      {"TIME (180)", *q.time_180, num(ref, "time_180_s"), 1},
      {"MAX TRANSFER", truncated(q.max_transfer), num(ref, "max_transfer_ft"), 1},
      {"STEADY TURN RAD", std::round(*q.steady_radius / ft), num(ref, "steady_radius_ft"), 1},
      {"DRIFT", rounded(units::deg(*q.steady_drift), 10), num(ref, "steady_drift_deg"), 0.1},
      {"SPEED", rounded(*q.steady_speed / units::kKnot, 100), num(ref, "steady_speed_kn"), 0.01},
  };
}


}  // namespace

TEST(GoldenTurning, Page4Rows35DegWithinIssueTolerance) {
  const double ft = units::kFoot;
  for (const auto& ref : reference_table("turning_35deg.csv")) {
    const TurningParameters& q = row_for(num(ref, "rudder_deg"));
    const std::string where = "turning_35deg.csv (report page 4), row rudder " + ref.at("rudder_deg");
    EXPECT_NEAR(*q.advance_90 / ft, num(ref, "advance_90_ft"), 3.0) << where << ", ADVANCE";
    EXPECT_NEAR(*q.transfer_90 / ft, num(ref, "transfer_90_ft"), 3.0) << where << ", TRANSFER";
    EXPECT_NEAR(*q.max_advance / ft, num(ref, "max_advance_ft"), 3.0) << where << ", MAX ADVANCE";
    EXPECT_NEAR(*q.tactical_diameter / ft, num(ref, "tactical_diameter_ft"), 3.0) << where << ", TACT DIAM";
    EXPECT_NEAR(*q.time_90, num(ref, "time_90_s"), 1.0) << where << ", TIME (90)";
    EXPECT_NEAR(*q.time_180, num(ref, "time_180_s"), 1.0) << where << ", TIME (180)";
    EXPECT_NEAR(*q.max_transfer / ft, num(ref, "max_transfer_ft"), 3.0) << where << ", MAX TRANSFER";
    EXPECT_NEAR(*q.steady_radius / ft, num(ref, "steady_radius_ft"), 3.0) << where << ", STEADY TURN RAD";
    EXPECT_NEAR(units::deg(*q.steady_drift), num(ref, "steady_drift_deg"), 0.1) << where << ", DRIFT";
    EXPECT_NEAR(*q.steady_speed / units::kKnot, num(ref, "steady_speed_kn"), 0.02) << where << ", SPEED";
  }
}

TEST(GoldenTurning, Page4Rows35DegToThePrintedDigit) {
  int cells = 0, exact = 0;
  for (const auto& ref : reference_table("turning_35deg.csv")) {
    const std::string where = "turning_35deg.csv (report page 4), row rudder " + ref.at("rudder_deg");
    for (const Cell& c : printed_cells(row_for(num(ref, "rudder_deg")), ref)) {
      ++cells;
      const double off = std::abs(c.printed - c.reference);
      EXPECT_LE(off, c.unit * 1.000001) << where << ", " << c.column << ": " << c.printed << " printed as "
                                        << c.reference;
      if (off < c.unit * 1e-6) ++exact;
      else std::cout << "[ note ] " << where << ", " << c.column << ": " << c.printed << " against the printed "
                     << c.reference << "\n";
    }
  }
  EXPECT_EQ(cells, 20);
  EXPECT_GE(exact, 19) << "cells equal to the printed digit";
}

TEST(GoldenTurning, Page4Rows35DegWithTheRoundedStartEveryCellAsPrinted) {
  const Prediction p = classic_35(InitialRudder::NeutralRounded);
  EXPECT_NEAR(units::deg(p.initial_rudder), 1.2, 1e-12);
  for (const auto& ref : reference_table("turning_35deg.csv")) {
    const std::string where = "turning_35deg.csv (report page 4), row rudder " + ref.at("rudder_deg");
    for (const Cell& c : printed_cells(row_for(p, num(ref, "rudder_deg")), ref))
      EXPECT_NEAR(c.printed, c.reference, c.unit * 1e-6) << where << ", " << c.column;
  }
}
