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

double RudderSchedule::arrival_time() const {
  return t_order_ + gear_.time_lag + std::abs(command_ - start_) / gear_.rate;
}

double RudderSchedule::angle(double t) const {
  const double moving = t - t_order_ - gear_.time_lag;
  if (moving <= 0) return start_;
  const double travel = gear_.rate * moving;
  if (travel >= std::abs(command_ - start_)) return command_;
  return command_ > start_ ? start_ + travel : start_ - travel;
}

double RudderSchedule::rate(double t) const {
  if (t <= t_order_ + gear_.time_lag || t >= arrival_time()) return 0;
  return command_ > start_ ? gear_.rate : -gear_.rate;
}

std::optional<double> RudderSchedule::next_breakpoint(double t) const {
  if (command_ == start_) return std::nullopt;
  const double begin = t_order_ + gear_.time_lag;
  if (t < begin && gear_.time_lag > 0) return begin;
  const double end = arrival_time();
  if (t < end) return end;
  return std::nullopt;
}

}  // namespace shipman
