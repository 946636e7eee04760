// Steering gear (docs/model.md section 8).

#include <gtest/gtest.h>

#include "shipman/maneuver/rudder.hpp"

#include <algorithm>
#include <cmath>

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

TEST(Rudder, ServoIsTheRateLimitedFirstOrderResponse) {
  // delta' = clamp((delta_c - delta)/T, +-rate), integrated finely, against the closed form.
  SteeringGear gear{5.0, 0.0, 40.0};
  gear.model = SteeringModel::Servo;
  gear.servo_time_constant = 1.0;
  for (double command : {35.0, 2.0, -20.0}) {
    RudderSchedule r(gear, 1.0);
    r.order(0.0, command);
    double delta = 1.0;
    const double dt = 1e-5;
    for (double t = 0; t < 20.0; t += dt) {
      const double d1 = std::clamp((command - delta) / 1.0, -5.0, 5.0);
      delta += dt * d1;
      if (std::fmod(t + dt / 2, 1.0) < dt) {
        EXPECT_NEAR(r.angle(t + dt), delta, 1e-3) << "command " << command << " t " << t;
        EXPECT_NEAR(r.rate(t + dt), std::clamp(command - delta, -5.0, 5.0), 2e-3);
      }
    }
    EXPECT_NEAR(r.angle(r.arrival_time()), command, 1e-3 * 5.0);
  }
}
