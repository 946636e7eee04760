// The checks of what a prediction runs and how (shipman/prediction/validate.hpp): the
// maneuvers of a PredictionSpec (docs/ship-file.md [maneuvers], docs/maneuvers.md) and the
// bounds of the options (docs/cli.md, docs/study.md section 1.2).

#include "shipman/prediction/validate.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "model/validation_detail.hpp"
#include "shipman/core/units.hpp"

namespace shipman {
namespace {

using validation_detail::deg_text;
using validation_detail::indexed;
using validation_detail::Problems;

/// A rudder angle [rad] of `key` against the gear's maximum.
void within_gear(Problems& P, const ShipData& ship, const std::string& key, double angle) {
  if (!std::isfinite(angle)) {
    P.add(key, fmt::format("expected a finite rudder angle in degrees, found {}", angle));
    return;
  }
  if (std::abs(angle) > ship.steering.max_angle * (1 + 1e-12) + 1e-15)
    P.add(key, fmt::format("rudder angle {} deg exceeds steering.max_angle ({} deg)", deg_text(std::abs(angle)),
                           deg_text(ship.steering.max_angle)));
}

void positive_time(Problems& P, const std::string& key, double seconds) {
  if (!(seconds > 0 && std::isfinite(seconds)))
    P.add(key, fmt::format("must be {}, found {}", std::isfinite(seconds) ? "positive" : "a positive finite time in seconds",
                           seconds));
}

std::string bounded(double v, double lo, double hi, std::string_view expected) {
  if (v >= lo && v <= hi) return "";
  return fmt::format("expected {}, found {}", expected, v);
}

}  // namespace

std::vector<InputProblem> validate(const PredictionSpec& spec, const ShipData& ship) {
  Problems P;
  const std::string tp = "maneuvers.turning_parameter_rudder_deg";
  for (std::size_t i = 0; i < spec.turning_parameter_rudders.size(); ++i) {
    const double a = spec.turning_parameter_rudders[i];
    if (!(a > 0))
      P.add(indexed(tp, i), fmt::format("expected a positive magnitude (each is run to port and starboard), found {}",
                                        deg_text(a)));
    within_gear(P, ship, indexed(tp, i), a);
  }
  const std::string tc = "maneuvers.turning_circle_rudder_deg";
  for (std::size_t i = 0; i < spec.turning_circle_rudders.size(); ++i) {
    if (spec.turning_circle_rudders[i] == 0) P.add(indexed(tc, i), "a turning circle needs a non-zero rudder angle");
    within_gear(P, ship, indexed(tc, i), spec.turning_circle_rudders[i]);
  }
  if (!(spec.turning_heading_change >= units::rad(180) * (1 - 1e-12) && spec.turning_heading_change <= units::rad(3600)))
    P.add("maneuvers.turning_heading_change_deg",
          fmt::format("expected 180 deg (the tactical diameter) to 3600 deg, found {}",
                      std::isfinite(spec.turning_heading_change) ? deg_text(spec.turning_heading_change)
                                                                 : fmt::format("{}", spec.turning_heading_change)));
  positive_time(P, "maneuvers.turning_time_limit_s", spec.turning_time_limit);
  positive_time(P, "maneuvers.history_interval_s", spec.history_interval);
  const std::string po = "maneuvers.pull_out_rudder_deg";
  for (std::size_t i = 0; i < spec.pull_out_rudders.size(); ++i) {
    if (spec.pull_out_rudders[i] == 0)
      P.add(indexed(po, i), "a pull-out needs a non-zero rudder angle (port +, starboard -)");
    within_gear(P, ship, indexed(po, i), spec.pull_out_rudders[i]);
  }
  if (!spec.pull_out_rudders.empty()) {
    positive_time(P, "maneuvers.pull_out_turn_time_s", spec.pull_out_turn_time);
    positive_time(P, "maneuvers.pull_out_decay_time_s", spec.pull_out_decay_time);
  }
  for (std::size_t i = 0; i < spec.zigzags.size(); ++i) {
    const ZigzagSpec& z = spec.zigzags[i];
    const std::string key = fmt::format("maneuvers.zigzag[{}]", i);
    if (!(z.rudder > 0)) P.add(key + ".rudder_deg", fmt::format("must be positive, found {}", deg_text(z.rudder)));
    within_gear(P, ship, key + ".rudder_deg", z.rudder);
    if (!(z.heading > 0 && z.heading < units::rad(180)))
      P.add(key + ".heading_deg", fmt::format("expected a heading change above 0 and below 180 deg, found {}",
                                              std::isfinite(z.heading) ? deg_text(z.heading) : fmt::format("{}", z.heading)));
    positive_time(P, key + ".duration_s", z.duration);
    if (z.first_side != 1 && z.first_side != -1)
      P.add(key + ".first", fmt::format("expected +1 (port) or -1 (starboard), found {}", z.first_side));
  }
  if (spec.spiral) {
    const SpiralSpec& s = *spec.spiral;
    const std::string dsm = "maneuvers.spiral.dsm_deg", dsmd = "maneuvers.spiral.dsmd_deg";
    for (double a : s.dsm) within_gear(P, ship, dsm, a);
    bool steps_positive = true;
    for (double d : s.dsmd)
      if (!(d > 0 && std::isfinite(d))) {
        P.add(dsmd, fmt::format("steps must be positive finite angles, found {}", std::isfinite(d) ? deg_text(d) : fmt::format("{}", d)));
        steps_positive = false;
      }
    const bool decreasing = s.dsm[0] > s.dsm[1] && s.dsm[1] > s.dsm[2] && s.dsm[2] > s.dsm[3];
    if (!decreasing) P.add(dsm, "DSM1..DSM4 must decrease strictly");
    if (decreasing && steps_positive) {
      double steps = 0;  // the rudder settings of one way down, as a double: no overflow
      for (std::size_t i = 0; i < 3; ++i) steps += (s.dsm[i] - s.dsm[i + 1]) / s.dsmd[i];
      if (!(steps <= kMaxSpiralSteps))
        P.add(dsmd, fmt::format("{:.4g} rudder settings each way; at most {} are run (make DSMD1..DSMD3 larger)", steps,
                                kMaxSpiralSteps));
      else if (const std::string why = spiral_spec_problem(s); !why.empty()) P.add(dsmd, why);
    }
    if (s.max_step_time) positive_time(P, "maneuvers.spiral.max_step_time_s", *s.max_step_time);
  }
  if (spec.reverse_spiral) {
    const ReverseSpiralSpec& r = *spec.reverse_spiral;
    const std::string key = "maneuvers.reverse_spiral";
    if (r.yaw_rates.empty()) P.add(key + ".step_deg_s", "the sweep has no yaw rates");
    if (r.yaw_rates.size() > kMaxSweepRates)
      P.add(key + ".step_deg_s", fmt::format("{} yaw rates; at most {} are run", r.yaw_rates.size(), kMaxSweepRates));
    positive_time(P, key + ".max_time_s", r.max_time);
    for (std::size_t i = 0; i < r.yaw_rates.size(); ++i)
      if (!std::isfinite(r.yaw_rates[i])) {
        P.add(key + ".from_deg_s", fmt::format("yaw rate {} is not a finite number: {}", i, r.yaw_rates[i]));
        break;
      }
    if (!(r.kp > 0 && std::isfinite(r.kp))) P.add(key + ".gain_s", fmt::format("must be a positive finite number, found {}", r.kp));

  }
  return P.list;
}

std::string classic_step_problem(double seconds) {
  return bounded(seconds, 1e-6, 100, "a time step in seconds, 1e-6 to 100");
}
std::string tolerance_problem(double tolerance) {
  return bounded(tolerance, 1e-14, 1e-2, "a tolerance from 1e-14 to 1e-2");
}
std::string max_step_problem(double seconds) {
  return bounded(seconds, 1e-6, 1e4, "a largest step in seconds, 1e-6 to 1e4");
}

std::string history_interval_problem(double seconds, const IntegratorOptions& integrator) {
  if (seconds == 0) return {};
  if (auto why = bounded(seconds, 1e-3, 1e5, "an interval in seconds, 1e-3 to 1e5 (or \"step\" for every step)"); !why.empty())
    return why;
  if (integrator.kind == IntegratorKind::Classic) {
    const double steps = seconds / integrator.classic_step;
    if (std::abs(steps - std::round(steps)) > 1e-9 * std::max(1.0, steps) || std::round(steps) < 1)
      return fmt::format("with the classic integrator, a whole number of its {:g} s steps, found {:g}",
                         integrator.classic_step, seconds);
  }
  return {};
}

std::vector<InputProblem> validate(const PredictionOptions& o) {
  Problems P;
  if (auto why = classic_step_problem(o.integrator.classic_step); !why.empty()) P.add("options.step_s", why);
  if (auto why = tolerance_problem(o.integrator.rel_tol); !why.empty()) P.add("options.rtol", why);
  else if (auto why_abs = tolerance_problem(o.integrator.abs_tol); !why_abs.empty()) P.add("options.rtol", why_abs);
  if (auto why = max_step_problem(o.integrator.max_step); !why.empty()) P.add("options.max_step_s", why);
  if (auto why = history_interval_problem(o.history.interval, o.integrator); !why.empty())
    P.add("options.history_interval_s", why);
  else if (auto why_reverse = history_interval_problem(o.history.reverse_spiral_interval, {}); !why_reverse.empty())
    P.add("options.history_interval_s", why_reverse);
  return P.list;
}

std::string yaw_rate_sweep_problem(double from, double to, double step) {
  if (!(step > 0)) return fmt::format("must be positive, found {}", step);
  if (!std::isfinite(step)) return fmt::format("must be a finite number, found {}", step);
  if (!std::isfinite(from) || !std::isfinite(to)) return "FROM and TO must be finite";
  if (std::abs(from) > 90 || std::abs(to) > 90)
    return fmt::format("FROM and TO must be yaw rates within +-90 deg/s, found {} and {}", from, to);
  const double n = std::floor(std::abs(to - from) / step + 1e-9) + 1;  // as a double: no overflow
  if (!(n <= static_cast<double>(kMaxSweepRates)))
    return fmt::format("{:.4g} yaw rates from {} to {} deg/s; at most {} are run", n, from, to, kMaxSweepRates);
  return "";
}

}  // namespace shipman
