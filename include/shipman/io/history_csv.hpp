#pragma once
/// CSV time histories at the integrator's resolution; headers carry units.

#include <string>

#include "shipman/core/state.hpp"

namespace shipman {

/// Columns: t [s], rudder [deg], advance [m], transfer [m], speed [kn], heading [deg],
/// yaw rate [deg/s], drift [deg], u [m/s], v [m/s]. Full double precision.
std::string history_csv(const Trajectory& trajectory);

}  // namespace shipman
