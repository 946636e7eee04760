#pragma once
/// Maneuver measures from a recorded trajectory (never from the model, so the same code
/// serves sea-trial data). Definitions: docs/maneuvers.md; events between samples as
/// docs/model.md section 5.3 locates them; the measures of docs/model.md sections 9.1-9.3 and
/// docs/imo.md sections 1-3.

#include <optional>
#include <vector>

#include "shipman/core/enum_names.hpp"
#include "shipman/core/state.hpp"

namespace shipman {

/// How an event between samples is dated.
enum class EventLocation {
  FirstSample,   ///< the first sample at which it is reached (the 1965 report's way)
  Interpolated,  ///< located between samples on the cubic Hermite interpolant
};
/// The names of EventLocation in files, on the command line and in results.json (name_of, parse_name).
template <>
struct EnumNames<EventLocation> {
  static constexpr std::array<EnumName<EventLocation>, 2> table{
      {{EventLocation::Interpolated, "interpolated"}, {EventLocation::FirstSample, "first_step_reached"}}};
};

/// Turning-circle parameters (the report's page 4). Lengths [m], times [s], angles [rad],
/// speeds [m/s]; an event the run did not reach is empty.
struct TurningParameters {
  double rudder = 0;  ///< ordered angle [rad]
  std::optional<double> advance_90, transfer_90, max_advance, tactical_diameter;
  std::optional<double> time_90, time_180, max_transfer;
  std::optional<double> steady_radius, steady_drift, steady_speed;
  /// When the rudder reached the ordered angle (to 1 % of its travel) [s]; empty: never
  /// in the run. A measure is of the turn at that rudder only when the rudder had reached
  /// it: events before the arrival (90 deg, 180 deg of heading change, the maxima) and,
  /// without an arrival, the steady turn are left empty.
  std::optional<double> rudder_arrival;
};

/// The parameters of a turn that could not be measured (its run failed): the rudder only.
inline TurningParameters unmeasured_turn(double rudder) {
  TurningParameters p;
  p.rudder = rudder;
  return p;
}

/// Parameters of a turn started at the trajectory's first sample. Transfer and maximum
/// transfer keep their sign (port negative); the tactical diameter is |transfer at 180|.
/// Maxima of advance and transfer are taken within the first 360 deg of heading change.
/// The steady turn is the last sample. Measures the rudder had not reached `rudder` for
/// are empty (TurningParameters::rudder_arrival).
TurningParameters turning_parameters(const Trajectory& trajectory, double rudder,
                                     EventLocation location);

/// Zig-zag measures (ITTC usage, docs/maneuvers.md).
struct ZigzagMeasures {
  std::vector<double> overshoots;     ///< heading beyond psi_c after each reversal [rad]
  std::vector<double> overshoot_times;///< when each extreme heading occurs [s]
  std::vector<double> reach_times;    ///< order k to heading psi_c on the new side [s]
  std::optional<double> period;       ///< execute 1 to execute 3: one full cycle [s]
};
/// `execute_times` are the rudder orders (the first at t = 0), `heading` psi_c [rad].
ZigzagMeasures zigzag_measures(const Trajectory& trajectory,
                               const std::vector<double>& execute_times, double heading,
                               EventLocation location);

/// Distance travelled along the track from the first sample to time t [m] (integral of
/// the total speed, Simpson's rule on the Hermite interpolant).
double track_distance(const Trajectory& trajectory, double t);

/// Initial turning (IMO): the heading change `angle` [rad] is reached at `time` [s], having
/// travelled `distance` [m] along the track, at `advance` [m] along the original course.
struct InitialTurning {
  double rudder = 0;
  std::optional<double> time, distance, advance;
};
InitialTurning initial_turning(const Trajectory& trajectory, double rudder, double angle,
                               EventLocation location);

/// Pull-out: yaw rate at release and the residual yaw rate at the end [rad/s].
struct PullOutMeasures {
  double rudder = 0;
  double release_yaw_rate = 0;
  double residual_yaw_rate = 0;
};
PullOutMeasures pull_out_measures(const Trajectory& trajectory, double rudder, double t_release);

/// The pull-out verdict from a turn to each side: a directionally stable ship settles to
/// the same residual yaw rate after both (zero when the rudder returns to the
/// straight-course angle); an unstable one keeps turning, each side its own way, so
/// the residual rates differ by the height of its spiral loop. Stable when they differ
/// by less than `tolerance` [rad/s] (default 0.005 deg/s).
inline constexpr double kPullOutTolerance = 0.005 * 3.141592653589793 / 180;
bool pull_out_stable(const PullOutMeasures& a, const PullOutMeasures& b, double tolerance = kPullOutTolerance);

/// One steady spiral point (the report's pages 9-10).
struct SpiralPoint {
  double rudder = 0;           ///< [rad]
  double steady_yaw_rate = 0;  ///< [rad/s]
  double time_to_steady = 0;   ///< from the order [s]
  double speed = 0;            ///< total speed U [m/s]
  double drift = 0;            ///< [rad]
  std::optional<double> radius;///< U/|r| [m]; empty when r = 0
  bool steady = false;         ///< false: the step ended before the motion was steady
};
/// The point at the end of a step [t_start, t_end].
SpiralPoint spiral_point(const Trajectory& trajectory, double rudder, double t_start, double t_end,
                         bool steady);

}  // namespace shipman
