// Steering gear (MODEL.md section 8).

#include <gtest/gtest.h>

#include "shipman/maneuver/rudder.hpp"

using namespace shipman;

TEST(Rudder, LagThenConstantRateThenHeld) {
  const SteeringGear gear{3.0, 2.0, 40.0};  // units irrelevant here: 3 per s, 2 s lag
  RudderSchedule r(gear, 1.2);
  r.order(10.0, 35.0);
  EXPECT_DOUBLE_EQ(r.angle(5.0), 1.2);
  EXPECT_DOUBLE_EQ(r.angle(12.0), 1.2);  // still in the lag
  EXPECT_DOUBLE_EQ(r.angle(13.0), 4.2);
  EXPECT_DOUBLE_EQ(r.rate(13.0), 3.0);
  EXPECT_DOUBLE_EQ(r.arrival_time(), 12.0 + 33.8 / 3.0);
  EXPECT_DOUBLE_EQ(r.angle(100.0), 35.0);
  EXPECT_DOUBLE_EQ(r.rate(100.0), 0.0);
  EXPECT_DOUBLE_EQ(*r.next_breakpoint(11.0), 12.0);
  EXPECT_DOUBLE_EQ(*r.next_breakpoint(13.0), r.arrival_time());
  EXPECT_FALSE(r.next_breakpoint(100.0));
}

TEST(Rudder, ReversalStartsFromTheCurrentAngle) {
  const SteeringGear gear{3.0, 0.0, 40.0};
  RudderSchedule r(gear, 0.0);
  r.order(0.0, -20.0);
  r.order(5.0, 20.0);  // at 5 s the rudder is at -15
  EXPECT_DOUBLE_EQ(r.angle(5.0), -15.0);
  EXPECT_DOUBLE_EQ(r.angle(10.0), 0.0);
  EXPECT_DOUBLE_EQ(r.angle(20.0), 20.0);
  EXPECT_DOUBLE_EQ(r.rate(6.0), 3.0);
}
