#pragma once
/// Validation of what a prediction runs and how: the maneuvers (PredictionSpec, the ship
/// file's [maneuvers]) and the options (PredictionOptions, a study's [options], the CLI's
/// --step, --rtol ...). Each check lives here once; the ship-file loader, the study loader,
/// the CLI and predict() all call these functions. Every problem carries the ship-file key
/// of the value it concerns ("maneuvers.zigzag[0].rudder_deg", "options.step_s"); a file
/// reader fills in file and line, the CLI maps keys to its option names. The checks of the
/// ship's own data are shipman/model/validate.hpp's.

#include <string>
#include <vector>

#include "shipman/core/errors.hpp"
#include "shipman/maneuver/simulator.hpp"
#include "shipman/model/ship.hpp"
#include "shipman/prediction/options.hpp"
#include "shipman/prediction/spec.hpp"

namespace shipman {

/// The most rudder settings of one way of a spiral (DSM1 down to DSM4) validate() lets run.
inline constexpr double kMaxSpiralSteps = 1000;

/// Every problem of a maneuver specification for `ship`: rudder angles non-zero (turning
/// parameters positive) and within steering.max_angle, zig-zag angles and duration
/// positive, the spiral's DSM decreasing with DSMD dividing them, the reverse spiral's
/// sweep (1 to kMaxSweepRates rates) and gains, positive time limits. Keys are those of
/// the ship file's [maneuvers] section.
std::vector<InputProblem> validate(const PredictionSpec& spec, const ShipData& ship);

/// Every problem of the integrator options (keys "options.step_s", "options.rtol",
/// "options.max_step_s", as in a study file).
std::vector<InputProblem> validate(const PredictionOptions& options);

/// The bounds of each integrator option, shared by the CLI (`--step`, `--rtol`,
/// `--max-step`) and study files (`options.step_s`, `options.rtol`, `options.max_step_s`):
/// "" when `value` is inside, else "expected ..., found VALUE".
std::string classic_step_problem(double seconds);  ///< 1e-6 to 100 s
std::string tolerance_problem(double tolerance);   ///< 1e-14 to 1e-2
std::string max_step_problem(double seconds);      ///< 1e-6 to 1e4 s
/// A history interval (HistoryOptions): 0, or 1e-3 to 1e5 s; with the classic integrator
/// of `integrator` a whole number of its steps.
std::string history_interval_problem(double seconds, const IntegratorOptions& integrator);

/// A reverse-spiral sweep FROM, TO, STEP [deg/s]: "" when it can be run (STEP > 0, at
/// most kMaxSweepRates rates), else why not.
std::string yaw_rate_sweep_problem(double from, double to, double step);

}  // namespace shipman
