// The key parameters of one prediction (docs/study.md, "Key parameters").

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fmt/format.h>
#include <map>

#include "shipman/analysis/imo.hpp"
#include "shipman/core/units.hpp"
#include "shipman/study/results.hpp"

namespace shipman {
namespace {

std::optional<double> deg(const std::optional<double>& rad) {
  if (!rad) return std::nullopt;
  return units::deg(*rad);
}
std::optional<double> knots(const std::optional<double>& ms) {
  if (!ms) return std::nullopt;
  return *ms / units::kKnot;
}

/// Revolutions [rpm] at forward speed u [m/s] on the plant's curve n(u) of the X fit,
/// linear between the EHP speeds (and along the end segments beyond them).
std::optional<double> rpm_at(const std::optional<XFitResult>& fit, double u) {
  if (!fit || fit->rows.size() < 2) return std::nullopt;
  const auto& rows = fit->rows;
  std::size_t i = 1;
  while (i + 1 < rows.size() && rows[i].speed < u) ++i;
  const auto& a = rows[i - 1];
  const auto& b = rows[i];
  const double n = a.revolutions + (b.revolutions - a.revolutions) * (u - a.speed) / (b.speed - a.speed);
  return n / units::kRpm;
}

std::string slug(std::string_view s) {
  std::string out;
  for (unsigned char c : s) {
    if (std::isalnum(c)) out += static_cast<char>(std::tolower(c));
    else if (!out.empty() && out.back() != '_') out += '_';
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out;
}

std::string angle_tag(double rad) {
  const double d = std::round(units::deg(rad) * 1e6) / 1e6;
  return fmt::format("{}{:g}", d > 0 ? "+" : "", d);
}

}  // namespace

SpiralLoop spiral_loop(const std::vector<SpiralPoint>& points, double length, double tolerance) {
  SpiralLoop loop;
  if (points.size() < 3) return loop;
  // The descending sweep ends at the lowest rudder angle (DSM4, run once).
  std::size_t low = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (points[i].rudder < points[low].rudder) low = i;
  auto lr = [&](const SpiralPoint& p) { return p.speed > 0 ? length * p.steady_yaw_rate / p.speed : 0.0; };
  std::vector<double> visited, differing;
  for (const auto& p : points) visited.push_back(p.rudder);
  for (std::size_t j = low + 1; j < points.size(); ++j) {
    const SpiralPoint& up = points[j];
    for (std::size_t i = 0; i <= low; ++i) {
      const SpiralPoint& down = points[i];
      if (std::abs(down.rudder - up.rudder) > 1e-9) continue;
      const double dr = std::abs(down.steady_yaw_rate - up.steady_yaw_rate);
      if (dr > tolerance) {
        differing.push_back(up.rudder);
        loop.height = std::max(loop.height, dr);
        loop.height_l_over_r = std::max(loop.height_l_over_r, std::abs(lr(down) - lr(up)));
      }
      break;
    }
  }
  if (differing.empty()) return loop;
  std::sort(visited.begin(), visited.end());
  visited.erase(std::unique(visited.begin(), visited.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }),
                visited.end());
  const double lo = *std::min_element(differing.begin(), differing.end());
  const double hi = *std::max_element(differing.begin(), differing.end());
  // Half a step beyond the outermost differing angles (the loop's edges lie between
  // the last angle where the sweeps differ and the first where they agree).
  double lower = lo, upper = hi;
  for (double v : visited) {
    if (v < lo - 1e-9) lower = (v + lo) / 2;
  }
  for (auto it = visited.rbegin(); it != visited.rend(); ++it)
    if (*it > hi + 1e-9) upper = (*it + hi) / 2;
  loop.width = upper - lower;
  return loop;
}

namespace {

/// The metrics being collected: a value that is not finite is kept as not measured, and a
/// prefix used twice (two turns at the same rudder) is numbered.
class Metrics {
 public:
  void add(std::string name, std::optional<double> v) {
    if (v && !std::isfinite(*v)) v.reset();
    list_.emplace_back(std::move(name), v);
  }
  std::string unique(const std::string& prefix) {
    const int k = ++seen_[prefix];
    return k == 1 ? prefix : fmt::format("{}_{}", prefix, k);
  }
  std::vector<Metric> list() && { return std::move(list_); }

 private:
  std::vector<Metric> list_;
  std::map<std::string, int> seen_;
};

/// Stability, the neutral rudder and the approach revolutions.
void stability_metrics(Metrics& m, const Prediction& p) {
  m.add("stability_C", p.stability.C);
  m.add("stability_sigma1", p.stability.sigma1);
  m.add("stability_sigma2", p.stability.sigma2);
  m.add("stability_stable", p.stability.stable() ? 1.0 : 0.0);
  m.add("neutral_rudder_deg", units::deg(p.stability.neutral_rudder));
  if (p.xfit) m.add("n0_rpm", p.xfit->n0 / units::kRpm);
  // An MMG ship: its constant revolutions n_P, given or solved for self-propulsion at U0.
  else if (p.ship.model_as<MmgParameters>()) m.add("n0_rpm", prediction_model(p).approach_revolutions() / units::kRpm);
}

/// Turns: the table (+a, -a ...) and the turning circles not already in it.
void turn_metrics(Metrics& m, const Prediction& p) {
  const double u0 = p.ship.approach_speed;
  std::vector<const TurningResult*> turns;
  for (const auto& t : p.turning_parameters) turns.push_back(&t);
  for (const auto& t : p.turning_circles)
    if (std::none_of(turns.begin(), turns.end(), [&](const TurningResult* o) { return o->run.command == t.run.command; }))
      turns.push_back(&t);
  for (const TurningResult* t : turns) {
    const std::string pre = m.unique("turn_" + angle_tag(t->run.command));
    const auto& q = t->parameters;
    m.add(pre + "_advance_90_m", q.advance_90);
    m.add(pre + "_transfer_90_m", q.transfer_90);
    m.add(pre + "_max_advance_m", q.max_advance);
    m.add(pre + "_tactical_diameter_m", q.tactical_diameter);
    m.add(pre + "_time_90_s", q.time_90);
    m.add(pre + "_time_180_s", q.time_180);
    m.add(pre + "_steady_radius_m", q.steady_radius);
    m.add(pre + "_steady_drift_deg", deg(q.steady_drift));
    m.add(pre + "_steady_speed_kn", knots(q.steady_speed));
    m.add(pre + "_speed_loss_kn", q.steady_speed ? std::optional<double>((u0 - *q.steady_speed) / units::kKnot) : std::nullopt);
    if (p.xfit) {
      std::optional<double> rpm;
      if (t->run.result.ok() && !t->run.trajectory.empty()) rpm = rpm_at(p.xfit, t->run.trajectory.back().x.u);
      m.add(pre + "_final_rpm", rpm);
    }
  }
}

void zigzag_metrics(Metrics& m, const Prediction& p) {
  const double u0 = p.ship.approach_speed;
  for (const auto& z : p.zigzags) {
    const auto& s = z.run.spec;
    const std::string pre = m.unique(fmt::format("zigzag_{:g}_{:g}_{}", std::round(units::deg(s.rudder) * 1e6) / 1e6,
                                                 std::round(units::deg(s.heading) * 1e6) / 1e6,
                                                 s.first_side < 0 ? "starboard" : "port"));
    const auto& q = z.measures;
    const bool ok = z.run.result.ok();
    m.add(pre + "_overshoot_1_deg", ok && q.overshoots.size() > 0 ? std::optional(units::deg(q.overshoots[0])) : std::nullopt);
    m.add(pre + "_overshoot_2_deg", ok && q.overshoots.size() > 1 ? std::optional(units::deg(q.overshoots[1])) : std::nullopt);
    m.add(pre + "_period_s", ok ? q.period : std::nullopt);
    m.add(pre + "_first_execute_s", ok && !q.reach_times.empty() ? std::optional(q.reach_times[0]) : std::nullopt);
    std::optional<double> lowest;
    if (ok)
      for (const Sample& x : z.run.trajectory.samples()) lowest = std::min(lowest.value_or(x.x.speed()), x.x.speed());
    m.add(pre + "_min_speed_kn", knots(lowest));
    m.add(pre + "_speed_loss_kn", lowest ? std::optional<double>((u0 - *lowest) / units::kKnot) : std::nullopt);
  }
}

void spiral_metrics(Metrics& m, const SpiralResult& spiral, double L) {
  const auto& pts = spiral.points;
  const bool ok = spiral.run.result.ok();
  const SpiralLoop loop = spiral_loop(pts, L);
  m.add("spiral_loop_width_deg", ok ? std::optional(units::deg(loop.width)) : std::nullopt);
  m.add("spiral_loop_height_deg_s", ok ? std::optional(units::deg(loop.height)) : std::nullopt);
  m.add("spiral_loop_height_LR", ok ? std::optional(loop.height_l_over_r) : std::nullopt);
  std::size_t not_steady = 0;
  for (const auto& q : pts) not_steady += q.steady ? 0 : 1;
  m.add("spiral_steps_not_steady", ok ? std::optional(static_cast<double>(not_steady)) : std::nullopt);
  if (!ok || pts.empty()) return;
  std::size_t low = 0;
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (pts[i].rudder < pts[low].rudder) low = i;
  auto point = [&](std::size_t i, const std::string& name) {
    const SpiralPoint& q = pts[i];
    m.add(fmt::format("spiral_r_{}_deg_s", name), units::deg(q.steady_yaw_rate));
    m.add(fmt::format("spiral_LR_{}", name), q.speed > 0 ? std::optional(L * q.steady_yaw_rate / q.speed) : std::nullopt);
  };
  point(0, "at_" + angle_tag(pts[0].rudder));
  point(low, "at_" + angle_tag(pts[low].rudder));
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (std::abs(pts[i].rudder) < 1e-9) point(i, i < low ? "at_0_down" : "at_0_up");
}

/// The crash stop (docs/stopping.md): the distances in L and metres, empty when the ship
/// did not stop within the time limit; the limit of MSC.137(76) 5.5 and the margin.
void crash_stop_metrics(Metrics& m, const Prediction& p, const CrashStopRun& s, double L) {
  const auto& q = s.measures;
  const bool stopped = s.result.ok() && q.stopped;
  const auto when = [&](double v) { return stopped ? std::optional(v) : std::nullopt; };
  const double limit = p.ship.stopping && p.ship.stopping->large_ship_allowance ? imo::kTrackReachLargeShipLimit
                                                                                 : imo::kTrackReachLimit;
  m.add("crash_stop_track_reach_L", when(q.track_reach / L));
  m.add("crash_stop_track_reach_m", when(q.track_reach));
  m.add("crash_stop_head_reach_L", when(q.head_reach / L));
  m.add("crash_stop_head_reach_m", when(q.head_reach));
  m.add("crash_stop_lateral_deviation_L", when(q.lateral_deviation / L));
  m.add("crash_stop_time_to_stop_s", when(q.time_to_stop));
  m.add("crash_stop_shaft_reversal_s", s.result.ok() ? q.shaft_reversal_time : std::nullopt);
  m.add("crash_stop_track_reach_limit_L", limit);
  m.add("crash_stop_track_reach_margin_L", when(limit - q.track_reach / L));
  m.add("crash_stop_pass", stopped ? std::optional(q.track_reach / L <= limit ? 1.0 : 0.0) : std::nullopt);
}

void imo_metrics(Metrics& m, const ImoResult& imo) {
  for (const auto& c : imo.assessment.criteria) {
    const std::string pre = "imo_" + slug(c.name);
    m.add(pre + "_value", c.value);
    m.add(pre + "_limit", c.limit);
    m.add(pre + "_pass", c.assessed() ? std::optional(c.passes() ? 1.0 : 0.0) : std::nullopt);
  }
  m.add("imo_all_pass", imo.assessment.passes() ? 1.0 : 0.0);
}

}  // namespace

std::vector<Metric> case_metrics(const Prediction& p) {
  const double L = p.ship.particulars.length_between_perpendiculars;
  Metrics m;
  stability_metrics(m, p);
  turn_metrics(m, p);
  zigzag_metrics(m, p);
  if (p.spiral) spiral_metrics(m, *p.spiral, L);
  if (p.crash_stop) crash_stop_metrics(m, p, *p.crash_stop, L);
  if (p.imo) imo_metrics(m, *p.imo);
  return std::move(m).list();
}

}  // namespace shipman
