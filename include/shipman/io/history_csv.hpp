#pragma once
/// CSV time histories (docs/results.md section 5): every recorded sample, or samples at a
/// fixed interval; one unit system per file (m, s, m/s, deg), the units in the header.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shipman/core/atomic_file.hpp"
#include "shipman/core/state.hpp"
#include "shipman/maneuver/maneuvers.hpp"

namespace shipman {

/// One row of a written history.
struct HistoryRow {
  double t = 0;        ///< [s]
  State x;
  double rudder = 0;   ///< [rad], + port
  int step = 0;        ///< spiral or reverse-spiral step (1, 2, ...); 0 = none
  std::string_view phase;  ///< "" or the phase's name (static text)
};

/// A history to write: its rows and which of the optional columns it has.
struct HistoryTable {
  std::vector<HistoryRow> rows;
  bool step_column = false;   ///< `step`
  bool phase_column = false;  ///< `phase`
};

/// How a history is sampled: `interval` [s] > 0 for rows at t = t0, t0 + S, t0 + 2 S, ...
/// up to the last sample (t0 the first); 0 for every recorded sample. `classic_step`
/// [s] is given for a classic-integrator trajectory, whose samples are its steps: then
/// the interval is rounded to a whole number of steps and those steps are taken as they
/// are; otherwise rows between samples come from the trajectory's interpolant
/// (Trajectory::at, cubic Hermite on the integrator's states and rates, fourth-order
/// accurate as the integrator's own dense output; the rudder linearly).
struct HistorySampling {
  double interval = 0;
  std::optional<double> classic_step;
};

/// The sampling of `interval` [s] (0: every sample) for runs of `integrator`.
HistorySampling history_sampling(double interval, const IntegratorOptions& integrator);

/// The interval a classic integrator with step `step` can give for `interval`: the
/// nearest whole number of steps, at least one.
double classic_interval(double interval, double step);

/// The rows of `trajectory` sampled as `sampling` says (no step or phase).
std::vector<HistoryRow> history_rows(const Trajectory& trajectory, const HistorySampling& sampling);

/// A spiral's history: `step` is the spiral step (SpiralRun::steps, 1-based) a row is in;
/// `phase` is "steady" inside the last `steady_window` s of a step that ended steady,
/// otherwise "settling".
HistoryTable spiral_history(const SpiralRun& run, double steady_window, const HistorySampling& sampling);

/// A pull-out's history: `phase` "turn" before the rudder was returned, "release" from then on.
HistoryTable pull_out_history(const PullOutRun& run, const HistorySampling& sampling);

/// A reverse spiral's history: `step` is the commanded yaw rate's index (1-based, in the
/// order run), with no phase.
HistoryTable reverse_spiral_history(const ReverseSpiralRun& run, const HistorySampling& sampling);

/// The table as CSV text. Columns: t [s], rudder [deg], advance [m], transfer [m],
/// speed [m/s], heading [deg], yaw rate [deg/s], drift [deg], u [m/s], v [m/s], then
/// step and phase when the table has them; every number in its shortest round-trip form.
std::string history_csv(const HistoryTable& table);
/// Every sample of `trajectory`, no step or phase.
std::string history_csv(const Trajectory& trajectory);

/// The same text in pieces of 1024 rows (the header with the first), to be rendered and
/// written one after another (OutputFiles) without the whole text in memory: a classic
/// spiral's 34 000 rows are 5.8 MB. The content owns the table.
PiecewiseContent history_csv_pieces(HistoryTable table);
/// Every sample of `trajectory`, no step or phase.
PiecewiseContent history_csv_pieces(const Trajectory& trajectory);

}  // namespace shipman
