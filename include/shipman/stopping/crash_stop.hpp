#pragma once
/// The crash-stop maneuver (docs/stopping.md section 5): from the approach course, full
/// astern ordered at t = 0 and the rudder ordered to `StoppingData::rudder` (the steering
/// gear moves it, as in every maneuver); the run ends when the ship is dead in the water, its
/// forward speed down to zero. It runs on the one simulator (maneuver/simulator.hpp) with the
/// stopping model's 8 states and the engine's phase as the model's mode: fixed-step RK4, a
/// step in which the engine's phase changes cut where it changes, the end located on the
/// cubic Hermite interpolant of the last step.

#include <cstddef>
#include <optional>

#include "shipman/core/state.hpp"
#include "shipman/maneuver/maneuvers.hpp"
#include "shipman/maneuver/simulator.hpp"
#include "shipman/stopping/stopping_model.hpp"

namespace shipman {

/// The trajectory columns of a crash stop beside the six states (Trajectory::column), in
/// this order: the stopping model's two further states, then its forces and the engine phase.
enum CrashStopColumn : std::size_t {
  kColumnRevolutions = 0,  ///< n [rev/s], "revolutions_rev_s"
  kColumnTrack,            ///< distance run along the track [m], "track_m"
  kColumnThrust,           ///< of one propeller [N], + ahead, "thrust_N"
  kColumnTorque,           ///< propeller torque [N m], "torque_N_m"
  kColumnEngineTorque,     ///< [N m], "engine_torque_N_m"
  kColumnResistance,       ///< R(u) [N], "resistance_N"
  kColumnBlend,            ///< weight of the manoeuvring model, 0..1, "blend"
  kColumnPitchAngle,       ///< beta [rad], "pitch_angle_rad"
  kColumnEnginePhase,      ///< the EnginePhase as a number, "engine_phase"
  kCrashStopColumns
};

/// The engine phase of trajectory sample `i`.
EnginePhase engine_phase_at(const Trajectory& trajectory, std::size_t i);

/// The IMO measures of a stop (MSC/Circ.1053; docs/stopping.md section 5). Distances [m], times [s].
struct CrashStopMeasures {
  bool stopped = false;          ///< the forward speed reached zero within the time limit
  double time_to_stop = 0;       ///< time at u = 0
  double track_reach = 0;        ///< distance run along the path to u = 0
  double head_reach = 0;         ///< advance along the approach course at u = 0
  double lateral_deviation = 0;  ///< transfer at u = 0, + to starboard
  double largest_lateral_deviation = 0;  ///< largest |transfer| up to u = 0
  double heading_change = 0;     ///< at u = 0 [rad], + to starboard
  std::optional<double> shaft_reversal_time;  ///< the revolutions first reached zero
  double approach_revolutions = 0;  ///< n0 [rev/s]
  double approach_torque = 0;       ///< Q0 [N m]
  double approach_power = 0;        ///< P0 [W] per shaft
};

struct CrashStopOptions {
  double time_step = 0;   ///< [s]; 0: L / u0 / 200, within [0.005, 0.5] s
  double time_limit = 0;  ///< [s]; 0: StoppingData::time_limit
};

struct CrashStopRun {
  /// Every step from t = 0 to the end, with the columns of CrashStopColumn.
  Trajectory trajectory;
  CrashStopMeasures measures;
  RunResult result;  ///< EventReached/Completed when stopped; TimeLimit/Failed otherwise
  double time_step = 0;  ///< the step used [s]
};

/// The step a run of `model` uses under `options`.
double crash_stop_time_step(const StoppingModel& model, const CrashStopOptions& options);

/// Runs the crash stop from `initial` (u, v, r, psi, x0, y0 of the approach course) with
/// the rudder at `initial_rudder` [rad] moved by `gear` (constant rate or servo,
/// maneuver/rudder.hpp) to the stop's rudder angle.
CrashStopRun run_crash_stop(const StoppingModel& model, const State& initial, double initial_rudder,
                            const SteeringGear& gear, const CrashStopOptions& options = {});

/// The crash stop of a prediction: `data` on ctx's hull model, from ctx's approach course
/// and rudder. Throws InputError when the approach has no self-propulsion point.
CrashStopRun run_crash_stop(const ManeuverContext& ctx, const StoppingData& data, const CrashStopOptions& options = {});

}  // namespace shipman
