// The maneuvers as rudder-order programs: docs/model.md sections 9.1-9.3 (turning circle,
// zig-zag, spiral), docs/imo.md sections 2 and 3 (pull-out, reverse spiral).
#include "shipman/maneuver/maneuvers.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "shipman/core/units.hpp"

namespace shipman {

TurningRun run_turning_circle(const ManeuverContext& ctx, double command, double heading_change,
                              double t_max) {
  Simulator sim(*ctx.model, ctx.gear, ctx.integrator);
  sim.reset(ctx.initial, ctx.initial_rudder);
  sim.order_rudder(command);
  const double psi0 = ctx.initial.psi;
  TurningRun run;
  run.command = command;
  run.result = sim.run_until(t_max, [&](double, const State& x) {
    return std::abs(x.psi - psi0) - heading_change;
  });
  run.trajectory = sim.take_trajectory();
  return run;
}

ZigzagRun run_zigzag(const ManeuverContext& ctx, const ZigzagSpec& spec) {
  Simulator sim(*ctx.model, ctx.gear, ctx.integrator);
  sim.reset(ctx.initial, ctx.initial_rudder);
  ZigzagRun run;
  run.spec = spec;
  const double psi0 = ctx.initial.psi;
  // Rudder to one side turns the ship the other way: port rudder (+) gives psi < 0.
  int side = spec.first_side;
  while (true) {
    const double command = side * spec.rudder;
    sim.order_rudder(command);
    run.execute_times.push_back(sim.time());
    run.commands.push_back(command);
    // Heading side of this order: -side. Event when -side * (psi - psi0) >= heading.
    const int heading_side = -side;
    run.result = sim.run_until(spec.duration, [&](double, const State& x) {
      return heading_side * (x.psi - psi0) - spec.heading;
    });
    if (run.result.status != RunStatus::EventReached) break;
    side = -side;
  }
  run.result.complete_on_time_limit();
  run.trajectory = sim.take_trajectory();
  return run;
}

namespace {

/// The spiral's steadiness test (docs/maneuvers.md), for a rudder arriving at `arrival`:
/// from one window after the arrival, the yaw rate and the speed changed by less than the
/// tolerances over the last window.
StopCondition steady_turn(const SpiralSpec& spec, double arrival) {
  const double settled_from = arrival + spec.steady_window;
  return [settled_from, window = spec.steady_window, r_tol = spec.yaw_rate_tolerance,
          u_tol = spec.speed_tolerance](const Trajectory& tr) {
    const Sample& now = tr.back();
    if (now.t < settled_from - 1e-9) return false;
    const State before = tr.at(now.t - window);
    return std::abs(now.x.r - before.r) < r_tol && std::abs(now.x.speed() - before.speed()) < u_tol;
  };
}

}  // namespace

std::string spiral_spec_problem(const SpiralSpec& spec) {
  for (std::size_t i = 0; i < 3; ++i) {
    const double from = spec.dsm[i], to = spec.dsm[i + 1], step = spec.dsmd[i];
    if (!(to < from)) return fmt::format("DSM{} must be below DSM{}", i + 2, i + 1);
    if (!(step > 0)) return fmt::format("DSMD{} must be positive", i + 1);
    const double steps = (from - to) / step;
    if (!std::isfinite(steps) || std::round(steps) < 1 || std::abs(steps - std::round(steps)) > 1e-9)
      return fmt::format("DSMD{} = {:g} deg does not divide the segment from DSM{} = {:g} deg to DSM{} = "
                         "{:g} deg into whole steps",
                         i + 1, units::deg(step), i + 1, units::deg(from), i + 2, units::deg(to));
  }
  return {};
}

std::vector<double> spiral_rudder_sequence(const SpiralSpec& spec) {
  std::vector<double> down;
  down.push_back(spec.dsm[0]);
  for (std::size_t seg = 0; seg < 3; ++seg) {
    const double from = spec.dsm[seg], to = spec.dsm[seg + 1], step = spec.dsmd[seg];
    const int n = static_cast<int>(std::lround((from - to) / step));
    for (int k = 1; k <= n; ++k) down.push_back(k == n ? to : from - k * step);
  }
  std::vector<double> sequence = down;
  for (std::size_t i = down.size() - 1; i-- > 0;) sequence.push_back(down[i]);
  return sequence;
}

SpiralRun run_spiral(const ManeuverContext& ctx, const SpiralSpec& spec) {
  Simulator sim(*ctx.model, ctx.gear, ctx.integrator);
  sim.reset(ctx.initial, ctx.initial_rudder);
  SpiralRun run;
  for (const double rudder : spiral_rudder_sequence(spec)) {
    sim.order_rudder(rudder);
    SpiralStepRun step;
    step.rudder = rudder;
    step.t_start = sim.time();
    const StopCondition steady = steady_turn(spec, sim.rudder().arrival_time());
    const double limit = step.t_start + spec.max_step_time.value_or(spec.step_time_cap);
    run.result = sim.run_until(limit, {}, steady);
    step.t_end = sim.time();
    step.steady = run.result.status == RunStatus::ConditionMet;
    run.steps.push_back(step);
    if (!run.result.ok()) break;
  }
  run.result.complete_on_time_limit();
  run.trajectory = sim.take_trajectory();
  return run;
}

PullOutRun run_pull_out(const ManeuverContext& ctx, double rudder, double turn_time,
                        double decay_time, const SpiralSpec& steady) {
  Simulator sim(*ctx.model, ctx.gear, ctx.integrator);
  sim.reset(ctx.initial, ctx.initial_rudder);
  sim.order_rudder(rudder);
  PullOutRun run;
  run.rudder = rudder;
  run.result = sim.run_until(turn_time, {}, steady_turn(steady, sim.rudder().arrival_time()));
  if (run.result.ok()) {
    sim.order_rudder(ctx.initial_rudder);
    run.t_release = sim.time();
    run.result = sim.run_until(sim.time() + decay_time);
  }
  run.result.complete_on_time_limit();
  run.trajectory = sim.take_trajectory();
  return run;
}

ReverseSpiralRun run_reverse_spiral(const ManeuverContext& ctx, const ReverseSpiralSpec& spec) {
  Simulator sim(*ctx.model, ctx.gear, ctx.integrator);
  sim.reset(ctx.initial, ctx.initial_rudder);
  ReverseSpiralRun run;
  double integral = 0;
  // Start the integral where the rudder already is, so the autopilot takes over smoothly.
  if (spec.ki != 0) integral = ctx.initial_rudder / spec.ki;
  for (const double target : spec.yaw_rates) {
    ReversePoint point;
    point.commanded_yaw_rate = target;
    const double t_start = sim.time();
    std::vector<std::pair<double, double>> recent;  // (r, rudder) at each control tick
    const std::size_t window = static_cast<std::size_t>(std::lround(spec.settle_window / spec.control_period));
    while (sim.time() - t_start < spec.max_time) {
      const double error = sim.state().r - target;
      integral += error * spec.control_period;
      const double command = std::clamp(spec.kp * error + spec.ki * integral, -ctx.gear.max_angle, ctx.gear.max_angle);
      if (std::abs(command) >= ctx.gear.max_angle) integral -= error * spec.control_period;  // anti-windup
      sim.order_rudder(command);
      run.result = sim.run_until(sim.time() + spec.control_period);
      if (!run.result.ok()) break;
      recent.emplace_back(sim.state().r, sim.rudder().angle(sim.time()));
      if (recent.size() > window) recent.erase(recent.begin());
      if (recent.size() == window) {
        double r_lo = recent.front().first, r_hi = r_lo, d_lo = recent.front().second, d_hi = d_lo;
        for (const auto& [r, d] : recent) {
          r_lo = std::min(r_lo, r);
          r_hi = std::max(r_hi, r);
          d_lo = std::min(d_lo, d);
          d_hi = std::max(d_hi, d);
        }
        if (std::abs(r_lo - target) < spec.tolerance && std::abs(r_hi - target) < spec.tolerance &&
            d_hi - d_lo < spec.rudder_tolerance) {
          point.steady = true;
          break;
        }
      }
    }
    double r_sum = 0, d_sum = 0;
    for (const auto& [r, d] : recent) {
      r_sum += r;
      d_sum += d;
    }
    const double n = recent.empty() ? 1.0 : static_cast<double>(recent.size());
    point.mean_yaw_rate = r_sum / n;
    point.mean_rudder = d_sum / n;
    point.rudder_limited = std::abs(point.mean_rudder) > ctx.gear.max_angle - 1e-3 * units::kDegree;
    point.speed = sim.state().speed();
    point.time = sim.time() - t_start;
    run.points.push_back(point);
    if (!run.result.ok()) break;
  }
  run.result.complete_on_time_limit();
  run.trajectory = sim.take_trajectory();
  return run;
}

std::size_t yaw_rate_sweep_size(double from, double to, double step) {
  return static_cast<std::size_t>(std::floor(std::abs(to - from) / step + 1e-9)) + 1;
}

std::vector<double> yaw_rate_sweep(double from, double to, double step) {
  std::vector<double> rates;
  const std::size_t n = yaw_rate_sweep_size(from, to, step);
  for (std::size_t k = 0; k < n; ++k)
    rates.push_back(units::rad(from + (to > from ? 1 : -1) * static_cast<double>(k) * step));
  return rates;
}

}  // namespace shipman
