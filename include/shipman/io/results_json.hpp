#pragma once
/// results.json: every number of the prediction report (schema: docs/results.md).
/// SI units and degrees, except speeds in knots, power in kW and revolutions in rpm; each
/// key carries its unit as a suffix; missing values are null.

#include <nlohmann/json.hpp>

#include "shipman/prediction/results.hpp"

namespace shipman {

nlohmann::ordered_json results_json(const Prediction& p);

/// One history row per sample: t_s, rudder_deg, advance_m, transfer_m, speed_kn,
/// heading_deg, yaw_rate_deg_s, drift_deg.
nlohmann::ordered_json history_json(const Trajectory& trajectory);

/// The "imo" section: L, V, L/V, the verdict, each criterion (value, limit, margin,
/// verdict, note) and the measures of the maneuvers it was judged on.
nlohmann::ordered_json imo_json(const ImoResult& imo);

/// results.json's "crash_stop" without its history: the measures of `run` (SI; those of
/// the stop null when it did not stop), the assumptions of `data`, the run's status;
/// `length` [m] gives track_reach_l.
nlohmann::ordered_json crash_stop_measures_json(const CrashStopRun& run, const StoppingData& data, double length);

}  // namespace shipman
