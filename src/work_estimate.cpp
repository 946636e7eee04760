#include "shipman/work_estimate.hpp"

#include "shipman/model/abkowitz.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <fmt/format.h>

#include "shipman/analysis/stability.hpp"
#include "shipman/core/state.hpp"
#include "shipman/maneuver/maneuvers.hpp"

namespace shipman {
namespace {

/// One group of runs: how many, each up to how long, whether their histories are written.
struct Group {
  double runs = 0;
  double seconds_each = 0;
  bool written = false;  ///< CSV and results.json history (turning circles, zig-zags, pull-outs...)
  bool in_json = false;  ///< a results.json history
  std::string what;
  std::string key;
  bool kept = false;  ///< in results.json even when a study drops the histories (pull-outs)
};

}  // namespace

HistoryRowBytes history_row_bytes() { return {}; }

TurnRate linear_turn_rate(const ShipData& ship) {
  const double L = ship.particulars.length_between_perpendiculars, u0 = ship.approach_speed;
  const HullModel model = hull_model(ship);
  const Coefficients c = model.linear_derivatives();
  const Stability s = linear_stability(c, L, u0, 0);
  TurnRate rate;
  rate.rudder_rate = ship.steering.rate;
  const double neutral = c[Coef::ND] != 0 ? -c[Coef::N0] / c[Coef::ND] : NAN;
  if (!(s.C > 0) || !std::isfinite(s.r_delta_slope) || !std::isfinite(neutral)) return rate;
  rate.yaw_rate_per_rudder = std::abs(s.r_delta_slope);
  rate.neutral_rudder = neutral;
  return rate;
}

double turn_duration_bound(double command, double heading_change, double time_limit, const TurnRate& rate) {
  const double effective = std::min(std::abs(command), kLinearRudderLimit) - std::abs(rate.neutral_rudder);
  if (!(rate.yaw_rate_per_rudder > 0) || !(rate.rudder_rate > 0) || !(effective > 0)) return time_limit;
  const double travel = (std::abs(command) + std::abs(rate.neutral_rudder)) / rate.rudder_rate;
  const double turning = heading_change * kTurnRateSafetyFactor / (rate.yaw_rate_per_rudder * effective);
  const double bound = travel + turning;
  return std::isfinite(bound) ? std::min(bound, time_limit) : time_limit;
}

WorkEstimate estimate_work(const PredictionSpec& spec, const PredictionOptions& options, const TurnRate& rate) {
  std::vector<Group> groups;
  // Each turn is its own group: its bound depends on its rudder angle.
  auto turn_group = [&](double command, double heading, double limit, bool written, const char* what,
                        const std::string& key) {
    const double bound = turn_duration_bound(command, heading, limit, rate);
    for (Group& g : groups)  // turns of equal bound share a group (one line in the message)
      if (g.what == what && g.seconds_each == bound) {
        g.runs += 1;
        return;
      }
    groups.push_back({1, bound, written, written, what, key});
  };
  const std::string turn_key = "maneuvers.turning_time_limit_s";
  for (const double a : spec.turning_parameter_rudders)
    for (const double side : {1.0, -1.0}) turn_group(side * a, spec.turning_heading_change, spec.turning_time_limit,
                                                     false, "turns", turn_key);
  for (const double a : spec.turning_circle_rudders)
    turn_group(a, spec.turning_heading_change, spec.turning_time_limit, true, "turning circles", turn_key);
  for (std::size_t i = 0; i < spec.zigzags.size(); ++i)
    groups.push_back({1, spec.zigzags[i].duration, true, true, "zig-zag",
                      fmt::format("maneuvers.zigzag[{}].duration_s", i)});
  if (spec.spiral) {
    const SpiralSpec& s = *spec.spiral;
    double steps = 0;
    for (std::size_t i = 0; i < 3; ++i) steps += std::round((s.dsm[i] - s.dsm[i + 1]) / s.dsmd[i]);
    groups.push_back({2 * steps + 1, s.max_step_time.value_or(s.step_time_cap), true, false, "spiral steps",
                      s.max_step_time ? "maneuvers.spiral.max_step_time_s" : "maneuvers.spiral.dsmd_deg"});
  }
  groups.push_back({static_cast<double>(spec.pull_out_rudders.size()), spec.pull_out_turn_time + spec.pull_out_decay_time,
                    true, true, "pull-outs", "maneuvers.pull_out_rudder_deg", true});
  if (spec.reverse_spiral)
    groups.push_back({static_cast<double>(spec.reverse_spiral->yaw_rates.size()), spec.reverse_spiral->max_time, true,
                      false, "reverse-spiral points", "maneuvers.reverse_spiral.step_deg_s"});
  if (spec.imo) {  // src/imo_runs.cpp: two turns (35 deg or less, to 180 deg), two initial turns (10 deg), four zig-zags
    groups.push_back({2, turn_duration_bound(0.6108652381980153, std::numbers::pi, 20000, rate), false, false,
                      "IMO turns", "maneuvers.imo"});
    groups.push_back({2, turn_duration_bound(0.17453292519943295, std::numbers::pi / 18, 2000, rate), false, false,
                      "IMO initial turns", "maneuvers.imo"});
    groups.push_back({4, 1500, false, false, "IMO zig-zags", "maneuvers.imo"});
  }
  // The crash stop (spec.crash_stop, and the IMO's own for 5.5) is left out: one run at a
  // fixed step of L / u0 / 200 (at most 0.5 s) up to the ship file's [stopping] time_limit,
  // about 6000 samples of ~150 bytes for the MARINER (under 1 MB), and its length is the
  // ship file's, which this estimate (of the spec and options) does not see.

  const IntegratorOptions& io = options.integrator;
  const bool classic = io.kind == IntegratorKind::Classic;
  const double sample_interval = classic ? io.classic_step : std::min(io.max_step, 1.0);
  const HistoryRowBytes row = history_row_bytes();
  WorkEstimate w;
  double largest = -1;
  double json_rows = 0, csv_rows = 0, kept_rows = 0;
  for (const Group& g : groups) {
    if (!(g.runs > 0)) continue;
    const double seconds = g.runs * g.seconds_each;
    const double samples = g.runs * (std::floor(g.seconds_each / sample_interval) + 2);
    w.runs += static_cast<std::size_t>(g.runs);
    w.simulated_time += seconds;
    w.samples += samples;
    if (g.written) csv_rows += samples;
    if (g.in_json) json_rows += samples;
    if (g.kept) kept_rows += samples;
    if (seconds > largest) {
      largest = seconds;
      w.dominant = g.runs == 1 ? fmt::format("a {} of up to {:g} s", g.what, g.seconds_each)
                               : fmt::format("{:g} {} of up to {:g} s each", g.runs, g.what, g.seconds_each);
      w.dominant_key = g.key;
    }
  }
  w.memory_bytes = w.samples * static_cast<double>(sizeof(Sample)) + json_rows * row.json_in_memory;
  constexpr double kResultsJsonBase = 40e3;  // results.json without histories (tables, IMO, spiral points)
  w.results_json_bytes = kResultsJsonBase + json_rows * row.json;
  w.results_json_without_histories_bytes = kResultsJsonBase + kept_rows * row.json;
  w.output_bytes = w.results_json_bytes + csv_rows * row.csv;
  return w;
}

std::string byte_text(double bytes) {
  if (bytes >= 1e12) return fmt::format("{:.1f} TB", bytes / 1e12);
  if (bytes >= 1e9) return fmt::format("{:.1f} GB", bytes / 1e9);
  if (bytes >= 1e6) return fmt::format("{:.0f} MB", bytes / 1e6);
  if (bytes >= 1e3) return fmt::format("{:.0f} kB", bytes / 1e3);
  return fmt::format("{:.0f} bytes", bytes);
}

std::string work_problem(const WorkEstimate& w, double memory_limit_bytes) {
  if (w.memory_bytes <= memory_limit_bytes) return "";
  return fmt::format("the histories could take up to {} of memory ({:.3g} samples over {:.3g} s simulated, mostly {}), "
                     "above the limit of {}; make the step larger or the maneuvers shorter (or raise the limit, "
                     "docs/cli.md#work-and-memory-bounds)",
                     byte_text(w.memory_bytes), w.samples, w.simulated_time, w.dominant, byte_text(memory_limit_bytes));
}

}  // namespace shipman
