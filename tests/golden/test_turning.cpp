// Golden test: the report's page 4, the two 35 deg rows of the turning-circle parameter
// table (tests/golden/data/turning_35deg.csv), with `--classic` (the 1965 integrator,
// events at the first step reached, the rudder starting at the neutral angle as printed,
// 1.2 deg).
//
// Two levels:
//  1. issue 2's tolerances: 3 ft, 1 s, 0.1 deg, 0.02 kn;
//  2. the printed digits exactly, read as XPMC printed them: distances truncated toward
//     zero, the steady radius, drift and speed rounded (docs/report.md explains why).

#include <gtest/gtest.h>

#include <cmath>

#include "../support/reference.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/prediction.hpp"

using namespace shipman;
using namespace shipman::test;

namespace {

const Prediction& classic_prediction() {
  static const Prediction p = [] {
    const ShipFile f = load_ship_file(mariner_path());
    PredictionSpec spec;
    spec.turning_parameter_rudders = {units::rad(35.0)};
    return predict(f.ship, spec, classic_1965_options());
  }();
  return p;
}

const TurningParameters& row_for(double rudder_deg) {
  for (const auto& t : classic_prediction().turning_parameters)
    if (std::abs(units::deg(t.parameters.rudder) - rudder_deg) < 1e-9) return t.parameters;
  throw std::runtime_error("no turning row");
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
  const double ft = units::kFoot;
  auto printed_distance = [&](double metres) { return std::trunc(metres / ft); };
  auto rounded = [](double x, double digits) { return std::round(x * digits) / digits; };
  for (const auto& ref : reference_table("turning_35deg.csv")) {
    const TurningParameters& q = row_for(num(ref, "rudder_deg"));
    const std::string where = "turning_35deg.csv (report page 4), row rudder " + ref.at("rudder_deg");
    EXPECT_EQ(printed_distance(*q.advance_90), num(ref, "advance_90_ft")) << where << ", ADVANCE";
    EXPECT_EQ(printed_distance(*q.transfer_90), num(ref, "transfer_90_ft")) << where << ", TRANSFER";
    EXPECT_EQ(printed_distance(*q.max_advance), num(ref, "max_advance_ft")) << where << ", MAX ADVANCE";
    EXPECT_EQ(printed_distance(*q.tactical_diameter), num(ref, "tactical_diameter_ft")) << where << ", TACT DIAM";
    EXPECT_EQ(*q.time_90, num(ref, "time_90_s")) << where << ", TIME (90)";
    EXPECT_EQ(*q.time_180, num(ref, "time_180_s")) << where << ", TIME (180)";
    EXPECT_EQ(printed_distance(*q.max_transfer), num(ref, "max_transfer_ft")) << where << ", MAX TRANSFER";
    EXPECT_EQ(std::round(*q.steady_radius / ft), num(ref, "steady_radius_ft")) << where << ", STEADY TURN RAD";
    EXPECT_EQ(rounded(units::deg(*q.steady_drift), 10), num(ref, "steady_drift_deg")) << where << ", DRIFT";
    EXPECT_EQ(rounded(*q.steady_speed / units::kKnot, 100), num(ref, "steady_speed_kn")) << where << ", SPEED";
  }
}
