#pragma once
/// The steering gear's response to rudder orders (docs/model.md sections 8.1 and 8.2): after a time lag
/// the rudder moves at constant rate to the ordered angle and stays there; or, for the
/// servo model, moves at the rate limit until within rate*T of the order and then
/// approaches it exponentially with time constant T (the closed-form solution of
/// delta' = clamp((delta_c - delta)/T, +-rate)).

#include <optional>

#include "shipman/model/ship.hpp"

namespace shipman {

class RudderSchedule {
 public:
  /// Rudder at rest at `initial_angle` [rad] (positive = port) from t = 0.
  RudderSchedule(const SteeringGear& gear, double initial_angle);

  /// Orders `command` [rad, measured from zero] at time `t` [s], starting from the angle
  /// the rudder has at t. Commands are clamped by the caller to the gear's maximum.
  void order(double t, double command);

  double angle(double t) const;  ///< delta(t) [rad]
  double rate(double t) const;   ///< d(delta)/dt [rad/s]
  double command() const { return command_; }
  double order_time() const { return t_order_; }
  /// Time at which the rudder reaches the ordered angle [s]; for the servo, the time at
  /// which it is within 1e-3 of the rate-limited distance (about 7 T after the rate phase).
  double arrival_time() const;
  /// The first time > t at which the motion changes (start of motion, arrival), if any.
  std::optional<double> next_breakpoint(double t) const;

 private:
  double rate_phase_end() const;  // end of motion at the rate limit
  SteeringGear gear_;
  double t_order_ = 0;
  double start_ = 0;
  double command_ = 0;
};

}  // namespace shipman
