#pragma once
/// results.json: every number of the prediction report (schema: docs/results.md).
/// SI units and degrees, except speeds in knots, power in kW and revolutions in rpm; each
/// key carries its unit as a suffix; missing values are null.

#include <nlohmann/json.hpp>

#include "shipman/prediction/results.hpp"

namespace shipman {

nlohmann::ordered_json results_json(const Prediction& p);

/// One history row per sample: t_s, rudder_deg, advance_m, transfer_m, speed_kn,
/// heading_deg, yaw_rate_deg_s, drift_deg; sampled as `options.history` says
/// (docs/results.md section 5).
nlohmann::ordered_json history_json(const Trajectory& trajectory, const PredictionOptions& options);

// The objects results.json is built of (docs/results.md sections 3.5 to 3.11), each as
// results.json has it, so that the Python package's results are the same
// (python/src/prediction_binding.cpp). "run" is the run's status and, when it has one,
// its message (section 4).

/// "stability": C, sigma1..3 (sigma12_imag only when the roots are complex), the slope
/// dr/d(delta), the neutral rudder and the verdict.
nlohmann::ordered_json stability_json(const Stability& stability);

/// One row of "turning_parameters": the turn's measures and its run.
nlohmann::ordered_json turning_parameters_json(const TurningResult& turn);

/// One of "zigzags" without its history: the orders, the measures and the run.
nlohmann::ordered_json zigzag_json(const ZigzagResult& zigzag);

/// "spiral": its steps and the run.
nlohmann::ordered_json spiral_json(const SpiralResult& spiral);

/// One of "pull_outs" without its history: the release and residual yaw rates and the run.
nlohmann::ordered_json pull_out_json(const PullOutResult& pull_out);

/// "reverse_spiral": its points and the run.
nlohmann::ordered_json reverse_spiral_json(const ReverseSpiralRun& run);

/// The "imo" section: L, V, L/V, the verdict, each criterion (value, limit, margin,
/// verdict, note) and the measures of the maneuvers it was judged on.
nlohmann::ordered_json imo_json(const ImoResult& imo);

/// results.json's "crash_stop" without its history: the measures of `run` (SI; those of
/// the stop null when it did not stop), the assumptions of `data`, the run's status;
/// `length` [m] gives track_reach_l.
nlohmann::ordered_json crash_stop_measures_json(const CrashStopRun& run, const StoppingData& data, double length);

}  // namespace shipman
