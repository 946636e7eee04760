#pragma once
/// CSV time histories at the integrator's resolution; headers carry units.

#include <cstddef>
#include <string>

#include "shipman/core/atomic_file.hpp"
#include "shipman/core/state.hpp"

namespace shipman {

/// The history as a CSV text. Columns: t [s], rudder [deg], advance [m], transfer [m],
/// speed [kn], heading [deg], yaw rate [deg/s], drift [deg], u [m/s], v [m/s]; every
/// number in its shortest round-trip form.
std::string history_csv(const Trajectory& trajectory);

/// The same text in pieces of 1024 rows (the header with the first), to be rendered and
/// written one after another (OutputFiles) without the whole text in memory: a classic
/// spiral's 34 000 rows are 5.8 MB. `trajectory` must outlive the content.
PiecewiseContent history_csv_pieces(const Trajectory& trajectory);

}  // namespace shipman
