#pragma once
/// Everything a prediction gives (Prediction, docs/results.md): the results of each maneuver
/// with its measures, the IMO assessment, and what the readers of a Prediction (the reports,
/// results.json) share. Data only; predict() is shipman/prediction.hpp.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "shipman/analysis/imo.hpp"
#include "shipman/analysis/stability.hpp"
#include "shipman/analysis/trajectory_analysis.hpp"
#include "shipman/core/provenance.hpp"
#include "shipman/maneuver/maneuvers.hpp"
#include "shipman/model/hull_model.hpp"
#include "shipman/model/ship.hpp"
#include "shipman/prediction/options.hpp"
#include "shipman/prediction/spec.hpp"
#include "shipman/propulsion/xfit.hpp"
#include "shipman/stopping/crash_stop.hpp"

namespace shipman {

struct TurningResult {
  TurningRun run;
  TurningParameters parameters;
};
struct ZigzagResult {
  ZigzagRun run;
  ZigzagMeasures measures;
};
struct SpiralResult {
  SpiralRun run;
  std::vector<SpiralPoint> points;
};

struct InitialTurningResult {
  TurningRun run;
  InitialTurning measures;
};
struct PullOutResult {
  PullOutRun run;
  PullOutMeasures measures;
};
/// The IMO assessment and the maneuvers it was measured on.
struct ImoResult {
  imo::Assessment assessment;
  std::vector<TurningResult> turns;             ///< 35 deg (or maximum), port and starboard
  std::vector<InitialTurningResult> initial;    ///< 10 deg, port and starboard
  std::vector<ZigzagResult> zigzags;            ///< 10/10 and 20/20, first to starboard and port
  std::optional<CrashStopRun> stop;             ///< 5.5, when the ship has a [stopping] table
  /// What the stop rests on (StoppingData::assumptions_engine, _propeller) and its rudder [rad].
  std::string stop_assumptions_engine, stop_assumptions_propeller;
  double stop_rudder = 0;
};

struct Prediction {
  /// Version, date, recorded command line and the ship file as predict() was given it;
  /// the file's SHA-256 is the caller's to add (the CLI adds ShipFile::sha256).
  Provenance provenance;
  ShipData ship;
  PredictionSpec spec;
  PredictionOptions options;
  std::optional<XFitResult> xfit;  ///< present when the X coefficients were fitted
  Coefficients coefficients;       ///< as used (fitted X0..XUUU in place)
  Stability stability;
  /// The start the runs used: the ship file's `[model] initial_condition`, else the options'.
  InitialCondition initial_condition = InitialCondition::StraightEquilibrium;
  double initial_rudder = 0;       ///< rudder angle the runs start from, and pull-outs return to [rad]
  State initial_state;             ///< the straight course the runs start from
  std::vector<TurningResult> turning_parameters;  ///< +a, -a, +b, -b, ...
  std::vector<TurningResult> turning_circles;
  std::vector<ZigzagResult> zigzags;
  std::optional<SpiralResult> spiral;
  std::vector<PullOutResult> pull_outs;
  std::optional<ReverseSpiralRun> reverse_spiral;
  std::optional<ImoResult> imo;
  std::optional<CrashStopRun> crash_stop;  ///< spec.crash_stop on a ship with [stopping]
  std::vector<std::string> warnings;  ///< suspicious data, maneuvers that failed
};

/// The pairs (i, k), i < k, of pull-outs from opposite sides that both completed, in
/// order: each gives a stable/unstable verdict (pull_out_stable).
std::vector<std::pair<std::size_t, std::size_t>> opposite_pull_outs(const std::vector<PullOutResult>& pull_outs);

/// The model the prediction simulates: the Abkowitz model with the coefficients as used, or
/// the ship's MMG model.
HullModel prediction_model(const Prediction& p);

}  // namespace shipman
