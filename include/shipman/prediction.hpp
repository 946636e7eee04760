#pragma once
/// The prediction of a ship's standard maneuvers: what to run (PredictionSpec), how
/// (PredictionOptions), and everything that comes out (Prediction), as the 1965 program
/// XPMC printed it. This is the library's top-level entry point.

#include <optional>
#include <string>
#include <vector>

#include "shipman/analysis/stability.hpp"
#include "shipman/analysis/trajectory_analysis.hpp"
#include "shipman/maneuver/maneuvers.hpp"
#include "shipman/model/ship.hpp"
#include "shipman/propulsion/xfit.hpp"

namespace shipman {

/// The maneuvers to predict (the report's specification cards). Angles [rad], times [s].
struct PredictionSpec {
  std::vector<double> turning_parameter_rudders;  ///< magnitudes; each run to port, then starboard
  std::vector<double> turning_circle_rudders;     ///< signed (port +); histories printed
  double turning_heading_change = 7.853981633974483;  ///< run each turn to this heading change (450 deg)
  double turning_time_limit = 20000;              ///< give up a turn after this [s]
  double history_interval = 10;                   ///< report's print interval [s]
  std::vector<ZigzagSpec> zigzags;
  std::optional<SpiralSpec> spiral;
};

/// The standard set of the 1965 report: turning parameters 5..40 deg, the 35 deg port
/// history, the 20/20 zig-zag (first to starboard, 550 s), and the spiral 25..-25 deg.
PredictionSpec standard_1965_spec();

/// The rudder angle every maneuver starts from (MODEL.md section 8).
enum class InitialRudder {
  Neutral,         ///< the exact root of f3 = 0 on the straight course
  NeutralRounded,  ///< that root rounded to 0.1 deg, as XPMC printed and used it (1.2 deg)
};

struct PredictionOptions {
  IntegratorOptions integrator;
  Interpolation interpolation = Interpolation::QuarticInJ2;
  InitialRudder initial_rudder = InitialRudder::Neutral;
  EventLocation events = EventLocation::Interpolated;  ///< how page-4 events are dated
};

/// The options that reproduce the 1965 program: the classic integrator with dt = 1 s,
/// events at the first step reached, the neutral rudder rounded to 0.1 deg.
/// (Both are needed to reproduce its page 4 to the printed foot; docs/report.md.)
PredictionOptions classic_1965_options();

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

struct Prediction {
  ShipData ship;
  PredictionSpec spec;
  PredictionOptions options;
  std::optional<XFitResult> xfit;  ///< present when the X coefficients were fitted
  Coefficients coefficients;       ///< as used (fitted X0..XUUU in place)
  Stability stability;
  double initial_rudder = 0;       ///< rudder angle the runs start from [rad]
  State initial_state;             ///< the straight course the runs start from
  std::vector<TurningResult> turning_parameters;  ///< +a, -a, +b, -b, ...
  std::vector<TurningResult> turning_circles;
  std::vector<ZigzagResult> zigzags;
  std::optional<SpiralResult> spiral;
  std::vector<std::string> warnings;  ///< suspicious data, maneuvers that failed
};

/// Fits X coefficients (when the ship has propulsion data), computes the stability, and
/// runs every maneuver of `spec`. A maneuver whose simulation diverges is kept with its
/// failed RunResult and a warning; the others still complete. Throws InputError when the
/// propulsion data cannot give the fit.
Prediction predict(const ShipData& ship, const PredictionSpec& spec,
                   const PredictionOptions& options, const std::string& source_file = "");

/// The model the prediction simulates (coefficients as used).
AbkowitzModel prediction_model(const Prediction& p);

}  // namespace shipman
