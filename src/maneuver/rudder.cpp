// The steering gear: constant rate after the lag (docs/model.md section 8.1), the servo
// (section 8.2).
#include "shipman/maneuver/rudder.hpp"

#include <cmath>

namespace shipman {

RudderSchedule::RudderSchedule(const SteeringGear& gear, double initial_angle)
    : gear_(gear), start_(initial_angle), command_(initial_angle) {}

void RudderSchedule::order(double t, double command) {
  start_ = angle(t);
  t_order_ = t;
  command_ = command;
}

double RudderSchedule::rate_phase_end() const {
  const double distance = std::abs(command_ - start_);
  const double linear = gear_.model == SteeringModel::Servo
                            ? std::max(0.0, distance - gear_.rate * gear_.servo_time_constant)
                            : distance;
  return t_order_ + gear_.time_lag + linear / gear_.rate;
}

double RudderSchedule::arrival_time() const {
  if (gear_.model == SteeringModel::ConstantRate) return rate_phase_end();
  return rate_phase_end() + 7.0 * gear_.servo_time_constant;  // e^-7 < 1e-3
}

double RudderSchedule::angle(double t) const {
  const double moving = t - t_order_ - gear_.time_lag;
  if (moving <= 0 || command_ == start_) return start_;
  const double direction = command_ > start_ ? 1.0 : -1.0;
  const double t_rate_end = rate_phase_end();
  if (t <= t_rate_end) return start_ + direction * gear_.rate * moving;
  if (gear_.model == SteeringModel::ConstantRate) return command_;
  // Exponential approach from the remaining gap.
  const double T = gear_.servo_time_constant;
  const double gap = std::min(std::abs(command_ - start_), gear_.rate * T);
  return command_ - direction * gap * std::exp(-(t - t_rate_end) / T);
}

double RudderSchedule::rate(double t) const {
  const double moving = t - t_order_ - gear_.time_lag;
  if (moving <= 0 || command_ == start_) return 0;
  const double direction = command_ > start_ ? 1.0 : -1.0;
  const double t_rate_end = rate_phase_end();
  if (t < t_rate_end) return direction * gear_.rate;
  if (gear_.model == SteeringModel::ConstantRate) return 0;
  return (command_ - angle(t)) / gear_.servo_time_constant;
}

std::optional<double> RudderSchedule::next_breakpoint(double t) const {
  if (command_ == start_) return std::nullopt;
  const double begin = t_order_ + gear_.time_lag;
  if (t < begin && gear_.time_lag > 0) return begin;
  const double end = rate_phase_end();
  if (t < end) return end;
  return std::nullopt;
}

}  // namespace shipman
