#pragma once
/// What a prediction runs (the report's specification cards, docs/ship-file.md [maneuvers]):
/// PredictionSpec and the standard 1965 set. Data only; predict() is shipman/prediction.hpp.

#include <optional>
#include <vector>

#include "shipman/maneuver/maneuvers.hpp"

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
  bool imo = false;                     ///< assess the IMO criteria (docs/imo.md)
  std::vector<double> pull_out_rudders; ///< signed [rad]; each a pull-out test
  double pull_out_turn_time = 3600;     ///< longest steady turn before release [s]
  double pull_out_decay_time = 1200;    ///< run after release [s]
  std::optional<ReverseSpiralSpec> reverse_spiral;
  /// The crash stop (docs/stopping.md), run when the ship file has a [stopping] table.
  bool crash_stop = false;
};

/// The standard set: the 1965 report's turning parameters 5..40 deg, the 35 deg port
/// history, the 20/20 zig-zag (first to starboard, 550 s) and the spiral 25..-25 deg;
/// with the IMO pair 10/10 after the 20/20, the IMO assessment, a 20 deg pull-out to
/// either side and a reverse spiral from -0.6 to 0.6 deg/s in steps of 0.05.
PredictionSpec standard_1965_spec();

}  // namespace shipman
