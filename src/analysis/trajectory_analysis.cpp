// Measures from a trajectory: crossings and maxima located as docs/model.md section 5.3 says,
// the turning, zig-zag and spiral measures of sections 9.1-9.3, the pull-out and reverse
// spiral of docs/imo.md sections 2 and 3.
#include "shipman/analysis/trajectory_analysis.hpp"

#include <cmath>
#include <functional>

#include "core/root_finding.hpp"

namespace shipman {
namespace {

constexpr double kQuarterTurn = 1.5707963267948966;

/// First time at which f(t) >= 0, f < 0 at the first sample. FirstSample: a sample time;
/// Interpolated: the crossing on the Hermite interpolant, by TOMS 748 to 4 eps relative
/// (core/root_finding.hpp), the bracket's end where f >= 0; the sample time, as for
/// FirstSample, when the root finder does not converge (it needs a state that is not
/// finite for that).
std::optional<double> first_crossing(const Trajectory& tr, const std::function<double(const State&)>& f,
                                     EventLocation location) {
  const auto& s = tr.samples();
  for (std::size_t i = 1; i < s.size(); ++i) {
    if (f(s[i].x) < 0) continue;
    if (location == EventLocation::FirstSample) return s[i].t;
    auto g = [&](double t) { return f(tr.at(t)); };
    const double a = s[i - 1].t, b = s[i].t, ga = g(a), gb = g(b);
    if (!(a < b && ga < 0 && gb >= 0)) return b;  // (the interpolant passes through the samples)
    const auto root = bracketed_root(g, a, b, ga, gb);
    return root ? root->hi : b;
  }
  return std::nullopt;
}

/// Time of the largest value of g over samples [first, last], refined between the
/// neighbouring samples by golden-section search when interpolating.
double argmax(const Trajectory& tr, const std::function<double(const State&)>& g, std::size_t first,
              std::size_t last, EventLocation location) {
  const auto& s = tr.samples();
  std::size_t best = first;
  for (std::size_t i = first; i <= last; ++i)
    if (g(s[i].x) > g(s[best].x)) best = i;
  if (location == EventLocation::FirstSample) return s[best].t;
  double a = s[best > 0 ? best - 1 : 0].t, b = s[std::min(best + 1, s.size() - 1)].t;
  const double phi = 0.6180339887498949;
  double c = b - phi * (b - a), d = a + phi * (b - a);
  for (int k = 0; k < 100 && b - a > 1e-9; ++k) {
    if (g(tr.at(c)) > g(tr.at(d))) {
      b = d;
    } else {
      a = c;
    }
    c = b - phi * (b - a);
    d = a + phi * (b - a);
  }
  const double t = 0.5 * (a + b);
  return g(tr.at(t)) >= g(s[best].x) ? t : s[best].t;
}

}  // namespace

TurningParameters turning_parameters(const Trajectory& tr, double rudder, EventLocation location) {
  TurningParameters p;
  p.rudder = rudder;
  if (tr.size() < 2) return p;
  const double psi0 = tr.front().x.psi;
  const double side = tr.back().x.psi >= psi0 ? 1.0 : -1.0;
  auto change = [&](const State& x) { return side * (x.psi - psi0); };
  auto at_heading = [&](double angle) {
    return first_crossing(tr, [&](const State& x) { return change(x) - angle; }, location);
  };
  p.time_90 = at_heading(kQuarterTurn);
  p.time_180 = at_heading(2 * kQuarterTurn);
  if (p.time_90) {
    const State x = tr.at(*p.time_90);
    p.advance_90 = x.x0;
    p.transfer_90 = x.y0;
  }
  if (p.time_180) p.tactical_diameter = std::abs(tr.at(*p.time_180).y0);
  // Maxima within the first full turn.
  std::size_t last = tr.size() - 1;
  for (std::size_t i = 0; i < tr.size(); ++i)
    if (change(tr[i].x) > 4 * kQuarterTurn) {
      last = i;
      break;
    }
  const std::optional<double> t_adv = argmax(tr, [](const State& x) { return x.x0; }, 0, last, location);
  p.max_advance = tr.at(*t_adv).x0;
  const std::optional<double> t_tr = argmax(tr, [&](const State& x) { return side * x.y0; }, 0, last, location);
  p.max_transfer = tr.at(*t_tr).y0;
  const State& end = tr.back().x;
  p.steady_speed = end.speed();
  p.steady_drift = end.drift();
  if (end.r != 0) p.steady_radius = end.speed() / std::abs(end.r);
  // The rudder's arrival at its order: within 1 % of the travel (the servo approaches it
  // exponentially), first at a sample.
  const double travel = std::abs(rudder - tr.front().rudder);
  for (const Sample& s : tr.samples())
    if (std::abs(s.rudder - rudder) <= 0.01 * travel + 1e-12) {
      p.rudder_arrival = s.t;
      break;
    }
  auto before_arrival = [&](const std::optional<double>& t) { return t && (!p.rudder_arrival || *t < *p.rudder_arrival); };
  if (before_arrival(p.time_90)) p.time_90 = p.advance_90 = p.transfer_90 = std::nullopt;
  if (before_arrival(p.time_180)) p.time_180 = p.tactical_diameter = std::nullopt;
  if (before_arrival(t_adv)) p.max_advance = std::nullopt;
  if (before_arrival(t_tr)) p.max_transfer = std::nullopt;
  if (!p.rudder_arrival) p.steady_speed = p.steady_drift = p.steady_radius = std::nullopt;
  return p;
}

ZigzagMeasures zigzag_measures(const Trajectory& tr, const std::vector<double>& executes,
                               double heading, EventLocation location) {
  ZigzagMeasures m;
  if (tr.empty()) return m;
  const double psi0 = tr.front().x.psi;
  const auto& s = tr.samples();
  for (std::size_t k = 0; k + 1 < executes.size(); ++k)
    m.reach_times.push_back(executes[k + 1] - executes[k]);
  for (std::size_t k = 1; k < executes.size(); ++k) {
    const double t_from = executes[k];
    const double t_to = k + 1 < executes.size() ? executes[k + 1] : s.back().t;
    // Side of the heading at this reversal.
    const double side = tr.at(t_from).psi - psi0 >= 0 ? 1.0 : -1.0;
    std::size_t first = 0, last = 0;
    bool any = false;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s[i].t < t_from - 1e-9 || s[i].t > t_to + 1e-9) continue;
      if (!any) first = i;
      last = i;
      any = true;
    }
    if (!any) break;
    auto excursion = [&](const State& x) { return side * (x.psi - psi0); };
    const double t_max = argmax(tr, excursion, first, last, location);
    // An extreme at the window's end is not an overshoot yet (the run ended first).
    if (k + 1 >= executes.size() && std::abs(t_max - s.back().t) < 1e-9) break;
    m.overshoots.push_back(excursion(tr.at(t_max)) - heading);
    m.overshoot_times.push_back(t_max);
  }
  if (executes.size() >= 4) m.period = executes[3] - executes[1];
  return m;
}

double track_distance(const Trajectory& tr, double t) {
  const auto& s = tr.samples();
  double total = 0;
  for (std::size_t i = 0; i + 1 < s.size() && s[i].t < t; ++i) {
    const double a = s[i].t, b = std::min(s[i + 1].t, t);
    const double m = 0.5 * (a + b);
    total += (b - a) / 6.0 * (tr.at(a).speed() + 4 * tr.at(m).speed() + tr.at(b).speed());
  }
  return total;
}

InitialTurning initial_turning(const Trajectory& tr, double rudder, double angle, EventLocation location) {
  InitialTurning out;
  out.rudder = rudder;
  if (tr.size() < 2) return out;
  const double psi0 = tr.front().x.psi;
  out.time = first_crossing(tr, [&](const State& x) { return std::abs(x.psi - psi0) - angle; }, location);
  if (out.time) {
    out.distance = track_distance(tr, *out.time);
    out.advance = tr.at(*out.time).x0;
  }
  return out;
}

PullOutMeasures pull_out_measures(const Trajectory& tr, double rudder, double t_release) {
  PullOutMeasures m;
  m.rudder = rudder;
  m.release_yaw_rate = tr.at(t_release).r;
  m.residual_yaw_rate = tr.back().x.r;
  return m;
}

bool pull_out_stable(const PullOutMeasures& a, const PullOutMeasures& b, double tolerance) {
  return std::abs(a.residual_yaw_rate - b.residual_yaw_rate) < tolerance;
}

SpiralPoint spiral_point(const Trajectory& tr, double rudder, double t_start, double t_end,
                         bool steady) {
  SpiralPoint p;
  p.rudder = rudder;
  const State x = tr.at(t_end);
  p.steady_yaw_rate = x.r;
  p.time_to_steady = t_end - t_start;
  p.speed = x.speed();
  p.drift = x.drift();
  if (x.r != 0) p.radius = x.speed() / std::abs(x.r);
  p.steady = steady;
  return p;
}

}  // namespace shipman
