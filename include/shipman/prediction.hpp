#pragma once
/// The prediction of a ship's standard maneuvers: what to run (PredictionSpec), how
/// (PredictionOptions), and everything that comes out (Prediction), as the 1965 program
/// XPMC printed it. This is the library's top-level entry point: predict() and what it
/// needs; the data it takes and gives are declared in shipman/prediction/ (spec.hpp,
/// options.hpp, results.hpp, validate.hpp), which the io and report layers read without
/// depending on the top level.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "shipman/analysis/imo.hpp"
#include "shipman/analysis/stability.hpp"
#include "shipman/analysis/trajectory_analysis.hpp"
#include "shipman/core/provenance.hpp"
#include "shipman/maneuver/maneuvers.hpp"
#include "shipman/model/ship.hpp"
#include "shipman/prediction/options.hpp"
#include "shipman/prediction/results.hpp"
#include "shipman/prediction/spec.hpp"
#include "shipman/prediction/validate.hpp"
#include "shipman/propulsion/xfit.hpp"
#include "shipman/stopping/crash_stop.hpp"

namespace shipman {

/// Runs the IMO maneuvers at the approach speed and assesses MSC.137(76): turning ability
/// at 35 deg (or the maximum) both sides, initial turning at 10 deg both sides, the 10/10
/// and 20/20 zig-zags started to either side, and, when the ship has a [stopping] table, the
/// crash stop's track reach (5.5; docs/stopping.md); without one 5.5 is outside the scope.
ImoResult run_imo(const ManeuverContext& ctx, const ShipData& ship, EventLocation location);

/// One simulation of a prediction: what it was ("turning circle at 35.0 deg rudder",
/// "20.0/20.0 zig-zag", "spiral" ...) and how it ended (result->outcome).
struct RunRecord {
  std::string maneuver;
  const RunResult* result = nullptr;
};

/// Every simulation of the prediction, in report order: the turning-parameter table,
/// turning circles, zig-zags, spiral, pull-outs, reverse spiral, IMO maneuvers. A turning
/// circle that reuses a run of the parameter table is listed once.
std::vector<RunRecord> run_results(const Prediction& p);

/// The failed ones among run_results(p), in the same order.
std::vector<RunRecord> failed_runs(const Prediction& p);

/// Fits X coefficients (when the ship has propulsion data), computes the stability, and
/// runs every maneuver of `spec`. A maneuver whose simulation diverges is kept with its
/// failed RunResult and a warning; the others still complete. Throws InputError with every
/// problem validate() finds in `ship`, `spec` and `options` (shipman/model/validate.hpp),
/// and when the propulsion data cannot give the fit.
/// `source_file` names the file in messages; `key_lines` (ShipFile::key_lines) gives the
/// line of each key, so that a diverging run's warning cites the coefficients that drove
/// it as FILE:LINE. Runs that diverge alike (DivergenceCause::same_as) give one warning,
/// listing the maneuvers affected (divergence_warnings).
Prediction predict(const ShipData& ship, const PredictionSpec& spec,
                   const PredictionOptions& options, const std::string& source_file = "",
                   const std::map<std::string, int>& key_lines = {});

/// One warning per cause among `failed` (failed_runs): what happened, the force or moment
/// and the coefficients that dominate it (with `source_file`:line from `key_lines` when
/// known), the likely cause, and the maneuvers it happened in.
std::vector<std::string> divergence_warnings(const std::vector<RunRecord>& failed, const std::string& source_file,
                                             const std::map<std::string, int>& key_lines);

/// What `shipman check` runs to see whether a ship will diverge: a turning circle at
/// 35 deg (or steering.max_angle) to each side, to 360 deg of heading change or 2000 s,
/// and the 20/20 zig-zag (10/10 when the gear's maximum is below 20 deg) for 550 s.
PredictionSpec trial_spec(const ShipData& ship);

}  // namespace shipman
