#include <gtest/gtest.h>

#include "shipman/core/units.hpp"

using namespace shipman;

TEST(Units, ReportConstantsAgreeWithExactDefinitions) {
  // The report uses 1 kn = 1.6878 ft/s and 1 hp = 550 ft lb/s (docs/conventions.md, Units).
  EXPECT_NEAR(units::kKnot / units::kFoot, 1.6878, 1e-4);
  EXPECT_NEAR(units::kHorsepower, 745.69987, 1e-4);
  // Sea water 1.9905 slug/ft^3 is 1025.9 kg/m^3.
  EXPECT_NEAR(1.9905 * *units::to_si(units::Dimension::Density, "slug/ft3"), 1025.87, 0.01);
}

TEST(Units, RoundTrips) {
  for (double x : {0.0, 1.0, -35.0, 123.456}) EXPECT_DOUBLE_EQ(units::deg(units::rad(x)), x);
  EXPECT_FALSE(units::to_si(units::Dimension::Length, "furlong"));
  EXPECT_EQ(*units::to_si(units::Dimension::Speed, "m/s"), 1.0);
}
