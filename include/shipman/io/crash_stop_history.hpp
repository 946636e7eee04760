#pragma once
/// The crash stop's history as the outputs give it (docs/results.md): rows at a fixed
/// interval or every sample, with the shaft's revolutions, thrust, torque and power, for
/// the text report's CRASH STOP page, results.json's `crash_stop.history` and crash_stop.csv.

#include <string>
#include <string_view>
#include <vector>

#include "shipman/stopping/crash_stop.hpp"

namespace shipman {

/// One row, in SI: every quantity of one propeller (shaft), as the run's trajectory has it.
struct CrashStopRow {
  double t = 0;              ///< [s] after the order
  double u = 0, v = 0;       ///< [m/s], u the forward speed
  double r = 0;              ///< yaw rate [rad/s]
  double heading = 0;        ///< psi [rad]
  double advance = 0;        ///< x0 [m]
  double transfer = 0;       ///< y0 [m]
  double track = 0;          ///< distance run along the track [m]
  double revolutions = 0;    ///< n [rev/s]
  double rudder = 0;         ///< [rad]
  double thrust = 0;         ///< [N], + ahead
  double torque = 0;         ///< propeller torque [N m]
  double engine_torque = 0;  ///< [N m]
  double power = 0;          ///< 2 pi n Q, the propeller's [W]
  double resistance = 0;     ///< R(u) [N]
  double blend = 0;          ///< weight of the manoeuvring model, 0..1
  std::string_view phase;    ///< engine_phase_name
};

/// Rows at t = 0, S, 2 S, ... below the end, and the end sample, for `interval` S [s] > 0
/// (linear between the run's samples, which are one integration step apart); every
/// sample for 0.
std::vector<CrashStopRow> crash_stop_rows(const CrashStopRun& run, double interval);

/// The rows as CSV (docs/results.md section 5): t [s], advance [m], transfer [m], track [m],
/// u [m/s], v [m/s], heading [deg], yaw rate [deg/s], rudder [deg], revolutions [rev/s],
/// thrust [N], torque [N m], engine torque [N m], power [W], resistance [N], blend, phase;
/// every number in its shortest round-trip form.
std::string crash_stop_csv(const std::vector<CrashStopRow>& rows);

}  // namespace shipman
