#include "shipman/maneuver/maneuvers.hpp"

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
  run.trajectory = sim.take_trajectory();
  return run;
}

std::string spiral_spec_problem(const SpiralSpec& spec) {
  for (std::size_t i = 0; i < 3; ++i) {
    const double from = spec.dsm[i], to = spec.dsm[i + 1], step = spec.dsmd[i];
    if (!(to < from)) return fmt::format("DSM{} must be below DSM{}", i + 2, i + 1);
    if (!(step > 0)) return fmt::format("DSMD{} must be positive", i + 1);
    const double steps = (from - to) / step;
    if (std::abs(steps - std::round(steps)) > 1e-9)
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
    const double settled_from = sim.rudder().arrival_time() + spec.steady_window;
    const StopCondition steady = [&](const Trajectory& tr) {
      const Sample& now = tr.back();
      if (now.t < settled_from - 1e-9) return false;
      const State before = tr.at(now.t - spec.steady_window);
      return std::abs(now.x.r - before.r) < spec.yaw_rate_tolerance &&
             std::abs(now.x.speed() - before.speed()) < spec.speed_tolerance;
    };
    const double limit = step.t_start + spec.max_step_time.value_or(spec.step_time_cap);
    run.result = sim.run_until(limit, {}, steady);
    step.t_end = sim.time();
    step.steady = run.result.status == RunStatus::ConditionMet;
    run.steps.push_back(step);
    if (!run.result.ok()) break;
  }
  run.trajectory = sim.take_trajectory();
  return run;
}

}  // namespace shipman
