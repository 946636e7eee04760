#pragma once
/// Bounds on the work and memory of a prediction, estimated before anything runs
/// (docs/cli.md "Work and memory bounds"): how long the runs may simulate, how many
/// history samples they may hold, and how large the written outputs may be. predict()
/// refuses a prediction whose histories could not fit (PredictionOptions::memory_limit_bytes);
/// the CLI and studies also warn above a threshold and compare the output with the disk.
///
/// The figures are upper bounds from the planned durations: a turn counts the bound of
/// turn_duration_bound() (from the ship's linear yaw rate, else its time limit), a spiral
/// step its time cap, a reverse-spiral point its max_time. The classic integrator
/// records one sample per step; the adaptive one is counted at one sample per
/// min(max_step, 1 s) of simulated time (its steps are rarely shorter for these models).

#include <cstddef>
#include <string>

#include "shipman/core/errors.hpp"
#include "shipman/prediction.hpp"

namespace shipman {

struct WorkEstimate {
  std::size_t runs = 0;         ///< simulations
  double simulated_time = 0;    ///< at most, summed over the runs [s]
  double samples = 0;           ///< history samples held in memory, at most
  double memory_bytes = 0;      ///< the samples, and the results.json histories as built in memory
  double output_bytes = 0;      ///< CSV histories and results.json of `predict -o`, about [bytes]
  double results_json_bytes = 0;  ///< results.json alone (a study case writes only this), about
  double results_json_without_histories_bytes = 0;  ///< a study case's with [output] histories = false
  std::string dominant;         ///< what takes the most simulated time ("16 turns of up to 20000 s")
  std::string dominant_key;     ///< its ship-file key ("maneuvers.turning_time_limit_s")
};

/// What the ship's data say about how fast it turns (linear theory, docs/model.md section 7):
/// the steady yaw rate per radian of rudder at the approach speed, the neutral rudder angle
/// (-N0/ND) and the rudder rate. An unknown rate (0) bounds every turn by its time limit.
struct TurnRate {
  double yaw_rate_per_rudder = 0;  ///< |r_delta_slope| [(rad/s)/rad]; 0: unknown or unstable ship
  double neutral_rudder = 0;       ///< [rad]
  double rudder_rate = 0;          ///< steering.rate [rad/s]
};
/// The turn rate of `ship`; unknown (0) when the ship is not directionally stable (C <= 0),
/// when the slope or the neutral angle is not finite.
TurnRate linear_turn_rate(const ShipData& ship);

/// The safety factor on the linear yaw rate, and the largest rudder angle it is taken at
/// (the linear range): measured turns of the MARINER take at most 2.1 times the linear time
/// at 5 deg (speed loss and nonlinear damping), and are faster at larger angles.
inline constexpr double kTurnRateSafetyFactor = 4;
inline constexpr double kLinearRudderLimit = 0.08726646259971647;  // 5 deg [rad]

/// How long a turn ordered to `command` [rad] can take to change heading by `heading_change`
/// [rad], at most `time_limit` [s]: the rudder's travel, then the heading change at the
/// linear yaw rate of min(|command|, 5 deg) less the neutral angle, divided by the safety
/// factor. The time limit when the rate is unknown or that rudder does not turn the ship.
double turn_duration_bound(double command, double heading_change, double time_limit, const TurnRate& rate);

/// The bound of one prediction: `spec` run with `options`, for a ship that turns at `rate`
/// (linear_turn_rate; the default bounds every turn by its time limit).
WorkEstimate estimate_work(const PredictionSpec& spec, const PredictionOptions& options, const TurnRate& rate = {});

/// Bytes a written history takes per sample: a CSV row, a results.json row (as dumped with
/// an indent of 2), and a results.json row as built in memory. One place, so that a change
/// to the histories (their columns, a resampling interval) changes every estimate.
struct HistoryRowBytes {
  double csv = 200;
  double json = 330;
  double json_in_memory = 1200;
};
HistoryRowBytes history_row_bytes();

/// Above this much memory predict(), the CLI and studies warn (1 GB).
inline constexpr double kWarnMemoryBytes = 1e9;
/// Above this much output the CLI and studies warn (1 GB).
inline constexpr double kWarnOutputBytes = 1e9;

/// "" when `work` fits in `memory_limit_bytes`, else the refusal: how much it would take,
/// what takes it, and which input to change.
std::string work_problem(const WorkEstimate& work, double memory_limit_bytes);

/// "12.3 GB", "450 MB", "2.1 kB" (decimal units).
std::string byte_text(double bytes);

}  // namespace shipman
