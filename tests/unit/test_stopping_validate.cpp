// validate(const StoppingData&, const ShipData&) (shipman/model/validate.hpp): the ranges of
// the crash stop's data, checked on the data itself, as an embedding program builds it,
// with the keys and messages the ship-file loader places at their lines
// (tests/unit/test_stopping_loader.cpp reads the same refusals through the loader).

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "shipman/core/units.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/model/validate.hpp"

using namespace shipman;

namespace {

ShipData mariner() { return load_ship_file(std::string(SHIPMAN_SOURCE_DIR) + "/data/ships/mariner.toml").ship; }

/// The message of the problem about `key`, or "" when there is none.
std::string message_for(const std::vector<InputProblem>& problems, const std::string& key) {
  const auto it = std::find_if(problems.begin(), problems.end(), [&](const InputProblem& p) { return p.key == key; });
  return it == problems.end() ? "" : it->message;
}

}  // namespace

TEST(StoppingValidate, TheBundledMarinerHasNoProblem) {
  const ShipData ship = mariner();
  ASSERT_TRUE(ship.stopping.has_value());
  EXPECT_TRUE(validate(*ship.stopping, ship).empty());
}

TEST(StoppingValidate, EachRangeIsNamedByItsKey) {
  const ShipData ship = mariner();
  StoppingData s = *ship.stopping;
  s.rudder = units::rad(50.0);
  s.time_limit = 0;
  s.hull.draft = -1;
  s.hull.cross_flow_drag = 4;
  s.hull.blend_low = 0.5;
  s.hull.blend_high = 0.2;
  s.hull.propeller_side_force = 0.5;
  s.engine.turbine.astern_power = -0.3;
  s.engine.turbine.reversal_time = 4000;
  s.engine.shaft_inertia = 0;
  s.engine.rated_power = -1;
  const auto problems = validate(s, ship);
  EXPECT_EQ(problems.size(), 10u);
  EXPECT_EQ(message_for(problems, "stopping.rudder"), "expected at most steering.max_angle = 40 deg, found 50 deg");
  EXPECT_EQ(message_for(problems, "stopping.time_limit"), "expected a positive time, found 0 s");
  EXPECT_EQ(message_for(problems, "stopping.draft"), "expected a positive draft, found -1 m");
  EXPECT_EQ(message_for(problems, "stopping.cross_flow_drag"), "expected C_D in (0, 3], found 4");
  EXPECT_EQ(message_for(problems, "stopping.blend_speeds"),
            "expected [LOW, HIGH], fractions of the approach speed with 0 <= LOW < HIGH <= 1, found [0.5, 0.2]");
  EXPECT_EQ(message_for(problems, "stopping.propeller_side_force"),
            "expected a fraction of the astern thrust within +-0.3, found 0.5");
  EXPECT_EQ(message_for(problems, "stopping.engine.astern_power"),
            "expected astern power / rated power in (0, 2], found -0.3");
  EXPECT_EQ(message_for(problems, "stopping.engine.reversal_time"), "expected a time from 0 to 3600 s, found 4000 s");
  EXPECT_EQ(message_for(problems, "stopping.engine.shaft_inertia"),
            "expected a positive moment of inertia, found 0 kg*m2");
  EXPECT_EQ(message_for(problems, "stopping.engine.rated_power"), "must be positive, found -1");
  EXPECT_EQ(message_for(problems, "stopping.engine.torque_limit"), "");  // 0.60: inside
}

TEST(StoppingValidate, OnlyTheChosenEnginesValuesAreChecked) {
  const ShipData ship = mariner();
  StoppingData s = *ship.stopping;
  s.engine.kind = EngineKind::Revolutions;  // the turbine's values, and the shaft inertia, no longer matter
  s.engine.turbine.astern_power = -1;
  s.engine.shaft_inertia = 0;
  s.engine.revolutions.astern_revolutions = 0.65;
  s.engine.revolutions.reversal_time = 20;
  EXPECT_TRUE(validate(s, ship).empty());
  s.engine.revolutions.astern_revolutions = 3;
  EXPECT_EQ(message_for(validate(s, ship), "stopping.engine.astern_revolutions"),
            "expected astern revolutions / n0 in (0, 2], found 3");
}

TEST(StoppingValidate, TheThrustPolynomialPropellerNeedsTheShipsPolynomial) {
  const ShipData ship = mariner();  // no [propulsion] form = "thrust_polynomial"
  StoppingData s = *ship.stopping;
  s.propeller.form = StoppingPropellerForm::ThrustPolynomial;
  EXPECT_NE(message_for(validate(s, ship), "stopping.propeller.form").find("needs [propulsion] form = \"thrust_polynomial\""),
            std::string::npos);
}

TEST(StoppingValidate, EngineRatioBoundsAreOneTable) {
  EXPECT_EQ(stopping_engine_ratio("brake_revolutions").hi, 1);
  EXPECT_EQ(stopping_engine_ratio("astern_power").what, "astern power / rated power");
  EXPECT_THROW(stopping_engine_ratio("reversal_time"), std::logic_error);
}
