#pragma once
/// The standard maneuvers (docs/model.md sections 9.1-9.3; the pull-out and the reverse spiral
/// of docs/imo.md sections 2 and 3) as rudder-order programs run on the
/// simulator. Each returns the recorded trajectory and how the run ended; the measures
/// (advance, overshoot ...) are computed from the trajectory by shipman/analysis.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "shipman/core/state.hpp"
#include "shipman/maneuver/simulator.hpp"
#include "shipman/model/hull_model.hpp"

namespace shipman {

/// What every maneuver needs: the model, the steering gear and the integrator, and the
/// initial condition of docs/model.md section 8.3 (straight course at u0, rudder at neutral).
struct ManeuverContext {
  const HullModel* model = nullptr;
  SteeringGear gear;
  IntegratorOptions integrator;
  State initial;              ///< normally u = u0, v = r = 0
  double initial_rudder = 0;  ///< [rad], normally the neutral angle
};

/// Turning circle: rudder ordered to `command` [rad] at t = 0 and held until the heading
/// has changed by `heading_change` [rad] or `t_max` [s] has passed.
struct TurningRun {
  double command = 0;
  Trajectory trajectory;
  RunResult result;
};
TurningRun run_turning_circle(const ManeuverContext& ctx, double command, double heading_change,
                              double t_max);

/// Zig-zag delta/psi: `rudder` and `heading` are magnitudes [rad]; the first order is to
/// `first_side` (+1 port, -1 starboard); runs for `duration` [s].
struct ZigzagSpec {
  double rudder = 0;
  double heading = 0;
  int first_side = -1;
  double duration = 0;
};
struct ZigzagRun {
  ZigzagSpec spec;
  Trajectory trajectory;
  std::vector<double> execute_times;  ///< rudder orders [s], the first at 0
  std::vector<double> commands;       ///< the rudder ordered at each execute [rad]
  RunResult result;
};
ZigzagRun run_zigzag(const ManeuverContext& ctx, const ZigzagSpec& spec);

/// Spiral: rudder from DSM1 down to DSM4 and back in steps DSMD1..3 (docs/model.md section 9.3).
/// A step is steady when, over the last `steady_window` seconds (after the rudder has
/// reached its angle), the yaw rate changed by less than `yaw_rate_tolerance` and the
/// total speed by less than `speed_tolerance` (docs/maneuvers.md).
struct SpiralSpec {
  std::array<double, 4> dsm{};   ///< DSM1..DSM4 [rad], decreasing
  std::array<double, 3> dsmd{};  ///< DSMD1..DSMD3 [rad], > 0
  std::optional<double> max_step_time;  ///< [s]; the report's 60/120 s sloped loop
  double step_time_cap = 3600;          ///< [s] when no max_step_time: give up, not steady
  double steady_window = 10;            ///< [s]
  double yaw_rate_tolerance = 1e-4 * 3.141592653589793 / 180;  ///< [rad/s]
  double speed_tolerance = 1e-4;        ///< [m/s]
};
/// What is wrong with a spiral's DSM/DSMD, or "" when it is valid: DSM1..DSM4 must
/// decrease and each DSMD must divide its segment into whole steps.
std::string spiral_spec_problem(const SpiralSpec& spec);

/// The rudder angles of the spiral in the order executed.
std::vector<double> spiral_rudder_sequence(const SpiralSpec& spec);

struct SpiralStepRun {
  double rudder = 0;   ///< ordered angle [rad]
  double t_start = 0;  ///< time of the order [s]
  double t_end = 0;    ///< time the step ended [s]
  bool steady = false; ///< false: ended by max_step_time or the cap
};
struct SpiralRun {
  Trajectory trajectory;
  std::vector<SpiralStepRun> steps;
  RunResult result;
};
SpiralRun run_spiral(const ManeuverContext& ctx, const SpiralSpec& spec);

/// Pull-out: turn with `rudder` [rad] until steady (`steady` criterion of a spiral step,
/// at most `turn_time` s), then rudder back to the initial angle and run `decay_time` s.
struct PullOutRun {
  double rudder = 0;
  double t_release = 0;  ///< when the rudder was returned [s]
  Trajectory trajectory;
  RunResult result;
};
PullOutRun run_pull_out(const ManeuverContext& ctx, double rudder, double turn_time,
                        double decay_time, const SpiralSpec& steady);

/// Reverse spiral (Bech): an autopilot holds each commanded yaw rate in turn; the rudder
/// it needs is recorded. PI law on the yaw-rate error every `control_period` s:
/// delta_c = clamp(Kp (r - r_c) + Ki * integral(r - r_c), +-max); the steering gear
/// follows the order. A point is steady when over `settle_window` s the yaw rate stayed
/// within `tolerance` of r_c and the rudder moved less than `rudder_tolerance`.
struct ReverseSpiralSpec {
  std::vector<double> yaw_rates;  ///< commanded r_c [rad/s], in the order run
  double kp = 20.0;               ///< [rad of rudder per rad/s] = [s]
  double ki = 0.5;                ///< [rad of rudder per rad]
  double control_period = 1.0;    ///< [s]
  double max_time = 1800;         ///< per point [s]
  double settle_window = 60;      ///< [s]
  double tolerance = 2e-3 * 3.141592653589793 / 180;         ///< [rad/s]
  double rudder_tolerance = 0.02 * 3.141592653589793 / 180;  ///< [rad]
};
struct ReversePoint {
  double commanded_yaw_rate = 0;  ///< [rad/s]
  double mean_yaw_rate = 0;       ///< over the settle window [rad/s]
  double mean_rudder = 0;         ///< [rad]
  double speed = 0;               ///< [m/s]
  double time = 0;                ///< time taken [s]
  bool steady = false;
  bool rudder_limited = false;    ///< the autopilot's order reached the maximum rudder
};
struct ReverseSpiralRun {
  std::vector<ReversePoint> points;
  Trajectory trajectory;
  RunResult result;
};
ReverseSpiralRun run_reverse_spiral(const ManeuverContext& ctx, const ReverseSpiralSpec& spec);

/// The commanded yaw rates of a sweep from `from` to `to` in steps of `step` > 0 (all in
/// deg/s; `to` included when `step` divides the range to 1e-9): how many there are, and
/// the rates themselves in rad/s, in order. At most kMaxSweepRates are run.
std::size_t yaw_rate_sweep_size(double from, double to, double step);
std::vector<double> yaw_rate_sweep(double from, double to, double step);
inline constexpr std::size_t kMaxSweepRates = 1001;

}  // namespace shipman
