// report.txt's maneuver pages (docs/report.md): page 4, the turning-circle parameters;
// pages 5-8, the turning and zig-zag histories; pages 9-10, the spiral; then the pull-outs
// and the reverse spiral (docs/maneuvers.md).
#include <cmath>
#include <fmt/format.h>

#include "report/text_pages.hpp"
#include "shipman/core/units.hpp"

namespace shipman::text {
namespace {

using units::deg;

std::string history_header() {
  return fmt::format("{:>10}{:>10}{:>12}{:>12}{:>10}{:>10}{:>12}{:>10}\n{:>10}{:>10}{:>12}{:>12}{:>10}{:>10}{:>12}{:>10}",
                     "TIME", "RUDDER", "ADVANCE", "TRANSFER", "SPEED", "HEADING", "ANGULAR", "DRIFT",
                     "AFTER EXEC", "ANGLE", "", "", "", "ANGLE", "VELOCITY", "ANGLE");
}

/// History rows every `interval` seconds until the end of the trajectory, paginated.
void history_pages(Pages& pages, const std::string& heading, const Trajectory& tr, double interval,
                   const Printing& pr, double t_end, int distance_decimals) {
  const int rows_per_page = 50;
  const int dd = std::max(1, distance_decimals);
  int row = 0;
  bool first = true;
  for (double t = 0; t <= std::min(t_end, tr.back().t) + 1e-9; t += interval) {
    if (row % rows_per_page == 0) {
      pages.begin();
      pages.line(first ? heading : heading + " (CONTINUED)");
      pages.line("");
      pages.line(history_header());
      pages.line(fmt::format("{:>10}{:>10}{:>12}{:>12}{:>10}{:>10}{:>12}{:>10}", "SEC", "DEG", pr.length_name,
                             pr.length_name, "KNOTS", "DEG", "DEG/SEC", "DEG"));
      pages.line("");
      first = false;
    }
    const State x = tr.at(t);
    pages.line(fmt::format("{:10.1f}{:10.1f}{:12.{}f}{:12.{}f}{:10.2f}{:10.1f}{:12.3f}{:10.1f}", t,
                           deg(tr.rudder_at(t)), x.x0 / pr.length, dd, x.y0 / pr.length, dd,
                           x.speed() / units::kKnot, deg(x.psi), deg(x.r), deg(x.drift())));
    ++row;
  }
}

}  // namespace

void turning_parameters_page(TextReport& r) {
  const Prediction& p = r.p;
  const Printing& pr = r.pr;
  Pages& pages = r.pages;
  const bool truncated = r.truncated, at_steps = r.at_steps;
  const int decimals = r.decimals;
  if (p.turning_parameters.empty()) return;
  r.begin("TURNING CIRCLE PARAMETERS");
  pages.line("TURNING CIRCLE PARAMETERS");
  pages.line(fmt::format("({}; {})",
                         truncated ? std::string("DISTANCES TRUNCATED TO WHOLE UNITS AS XPMC PRINTED THEM")
                         : decimals == 0
                             ? std::string("DISTANCES ROUNDED TO WHOLE UNITS")
                             : fmt::format("DISTANCES ROUNDED TO {:.{}f} {}", std::pow(10.0, -decimals), decimals,
                                           pr.length_name),
                         at_steps ? "TIMES AT THE FIRST STEP REACHED" : "EVENTS LOCATED BETWEEN INTEGRATION STEPS"));
  pages.line("");
  pages.line(fmt::format("{:>8}{:>10}{:>10}{:>10}{:>10}{:>9}{:>9}{:>10}{:>10}{:>9}{:>9}", "RUDDER", "ADVANCE",
                         "TRANSFER", "MAX", "TACT", "TIME FOR", "HDG CHG", "MAX", "STEADY", "STEADY", "FINAL"));
  pages.line(fmt::format("{:>8}{:>10}{:>10}{:>10}{:>10}{:>9}{:>9}{:>10}{:>10}{:>9}{:>9}", "ANGLE", "(90 DEG)",
                         "(90 DEG)", "ADVANCE", "DIAM", "(90)", "(180)", "TRANSFER", "TURN RAD", "DRIFT", "SPEED"));
  pages.line(fmt::format("{:>8}{:>10}{:>10}{:>10}{:>10}{:>9}{:>9}{:>10}{:>10}{:>9}{:>9}", "DEG", pr.length_name,
                         pr.length_name, pr.length_name, pr.length_name, "SEC", "SEC", pr.length_name,
                         pr.length_name, "DEG", "KNOTS"));
  pages.line("");
  // PrintedDistances::Truncated prints XPMC's page 4: distances truncated toward zero,
  // the steady radius rounded (docs/report.md); otherwise everything is rounded.
  auto dist = [&](const std::optional<double>& x, bool truncate = true) {
    if (!x) return fmt::format("{:>10}", "-");
    const double value = *x / pr.length;
    if (decimals > 0) return fmt::format("{:10.{}f}", value, decimals);
    return fmt::format("{:10.0f}", truncated && truncate ? std::trunc(value) : std::round(value));
  };
  auto time = [&](const std::optional<double>& t) {
    if (!t) return fmt::format("{:>9}", "-");
    return at_steps ? fmt::format("{:9.0f}", *t) : fmt::format("{:9.1f}", *t);
  };
  for (const TurningResult& t : p.turning_parameters) {
    const TurningParameters& q = t.parameters;
    pages.line(fmt::format("{:8.1f}{}{}{}{}{}{}{}{}{:>9}{:>9}", deg(q.rudder), dist(q.advance_90), dist(q.transfer_90),
                           dist(q.max_advance), dist(q.tactical_diameter), time(q.time_90), time(q.time_180),
                           dist(q.max_transfer), dist(q.steady_radius, false),
                           q.steady_drift ? fmt::format("{:.1f}", deg(*q.steady_drift)) : "-",
                           q.steady_speed ? fmt::format("{:.2f}", *q.steady_speed / units::kKnot) : "-") +
               (t.run.result.ok() ? "" : "  FAILED"));
  }
}

void turning_circle_pages(TextReport& r) {
  const Prediction& p = r.p;
  const Printing& pr = r.pr;
  Pages& pages = r.pages;
  for (const TurningResult& t : p.turning_circles) {
    const std::string heading = fmt::format("TURNING CIRCLE FOR {:.1f} DEG. RUDDER", deg(t.run.command));
    r.contents.emplace_back(heading, static_cast<int>(pages.count()) + 1);
    history_pages(pages, heading, t.run.trajectory, p.spec.history_interval, pr, t.run.trajectory.back().t, r.decimals);
    if (!t.run.result.ok()) pages.line("  MANEUVER FAILED: " + t.run.result.message);
  }
}

void zigzag_pages(TextReport& r) {
  const Prediction& p = r.p;
  const Printing& pr = r.pr;
  Pages& pages = r.pages;
  for (const ZigzagResult& z : p.zigzags) {
    const std::string heading = fmt::format("{:.1f} DEG. - {:.1f} DEG. ZIG-ZAG MANEUVER", deg(z.run.spec.rudder),
                                            deg(z.run.spec.heading));
    r.contents.emplace_back(heading, static_cast<int>(pages.count()) + 1);
    history_pages(pages, heading, z.run.trajectory, p.spec.history_interval, pr, z.run.spec.duration, r.decimals);
    pages.line("");
    pages.line(fmt::format("FIRST RUDDER ORDER {:.1f} DEG ({})", deg(z.run.spec.first_side * z.run.spec.rudder),
                           z.run.spec.first_side < 0 ? "STARBOARD" : "PORT"));
    std::string ex = "EXECUTE TIMES (SEC)   ";
    for (double e : z.run.execute_times) ex += fmt::format("{:8.1f}", e);
    pages.line(ex);
    std::string ov = "OVERSHOOT ANGLES (DEG)";
    for (double o : z.measures.overshoots) ov += fmt::format("{:8.1f}", deg(o));
    pages.line(ov);
    if (!z.measures.reach_times.empty())
      pages.line(fmt::format("TIME TO FIRST EXECUTE (REACH) = {:.1f} SEC", z.measures.reach_times.front()));
    if (z.measures.period) pages.line(fmt::format("PERIOD (EXECUTE 1 TO EXECUTE 3) = {:.1f} SEC", *z.measures.period));
    if (!z.run.result.ok()) pages.line("  MANEUVER FAILED: " + z.run.result.message);
  }
}

void spiral_pages(TextReport& r) {
  const Prediction& p = r.p;
  const Printing& pr = r.pr;
  Pages& pages = r.pages;
  if (!p.spiral) return;
  const int rows_per_page = 50;
  int row = 0;
  for (const SpiralPoint& s : p.spiral->points) {
    if (row % rows_per_page == 0) {
      const int n = pages.begin();
      if (row == 0) r.contents.emplace_back("SPIRAL MANEUVER", n);
      pages.line(row == 0 ? "SPIRAL MANEUVER" : "SPIRAL MANEUVER (CONTINUED)");
      pages.line("");
      pages.line(fmt::format("{:>10}{:>16}{:>16}{:>16}{:>16}{:>17}", "RUDDER", "STEADY RATE OF", "TIME TO REACH",
                             "SPEED IN", "DRIFT ANGLE IN", "TURNING RADIUS"));
      pages.line(fmt::format("{:>10}{:>16}{:>16}{:>16}{:>16}{:>17}", "ANGLE", "CHANGE OF HDG", "STEADY STATE",
                             "STEADY STATE", "STEADY STATE", "IN STEADY STATE"));
      pages.line(fmt::format("{:>10}{:>16}{:>16}{:>16}{:>16}{:>17}", "DEG", "DEG/SEC", "SEC", "KNOTS", "DEG",
                             pr.length_name));
      pages.line("");
    }
    pages.line(fmt::format("{:10.1f}{:16.3f}{:16.0f}{:16.2f}{:16.1f}{:>17}{}", deg(s.rudder), deg(s.steady_yaw_rate),
                           s.time_to_steady, s.speed / units::kKnot, deg(s.drift),
                           s.radius ? fmt::format("{:.{}f}", *s.radius / pr.length, std::max(1, r.decimals)) : "-",
                           s.steady ? "" : "  (NOT STEADY)"));
    ++row;
  }
  if (!p.spiral->run.result.ok()) pages.line("  MANEUVER FAILED: " + p.spiral->run.result.message);
}

void pull_out_page(TextReport& r) {
  const Prediction& p = r.p;
  Pages& pages = r.pages;
  if (p.pull_outs.empty()) return;
  r.begin("PULL-OUT TESTS");
  pages.line("PULL-OUT TESTS");
  if (p.initial_condition == InitialCondition::StraightEquilibrium) {
    pages.line(fmt::format("(STEADY TURN, THEN RUDDER BACK TO THE STRAIGHT-COURSE ANGLE {:.2f} DEG. A STABLE SHIP SETTLES",
                           deg(p.initial_rudder)));
    pages.line(" TO ZERO YAW RATE FROM BOTH SIDES; AN UNSTABLE ONE KEEPS TURNING, EACH SIDE ITS OWN WAY)");
  } else {
    pages.line(fmt::format("(STEADY TURN, THEN RUDDER BACK TO THE INITIAL ANGLE {:.2f} DEG. A STABLE SHIP SETTLES TO THE",
                           deg(p.initial_rudder)));
    pages.line(" SAME RESIDUAL RATE FROM BOTH SIDES; NOT ZERO, AS THE NEUTRAL ANGLE WITH V = 0 IS NOT A STRAIGHT-COURSE");
    pages.line(" EQUILIBRIUM OF THE NONLINEAR MODEL. AN UNSTABLE SHIP KEEPS TURNING, EACH SIDE ITS OWN WAY)");
  }
  pages.line("");
  pages.line(fmt::format("{:>10}{:>12}{:>16}{:>16}{:>12}", "RUDDER", "RELEASED", "YAW RATE AT", "RESIDUAL", "RUN"));
  pages.line(fmt::format("{:>10}{:>12}{:>16}{:>16}{:>12}", "ANGLE", "AT", "RELEASE", "YAW RATE", "AFTER"));
  pages.line(fmt::format("{:>10}{:>12}{:>16}{:>16}{:>12}", "DEG", "SEC", "DEG/SEC", "DEG/SEC", "SEC"));
  pages.line("");
  for (const PullOutResult& o : p.pull_outs) {
    const double end = o.run.trajectory.size() ? o.run.trajectory.back().t : 0.0;
    // A residual rate that rounds to zero prints as 0.0000, not -0.0000.
    const auto rate4 = [](double rate) { return std::abs(rate) < 0.5e-4 ? 0.0 : rate; };
    pages.line(fmt::format("{:10.1f}{:12.0f}{:16.4f}{:16.4f}{:12.0f}", deg(o.run.rudder), o.run.t_release,
                           rate4(deg(o.measures.release_yaw_rate)), rate4(deg(o.measures.residual_yaw_rate)),
                           end - o.run.t_release) +
               (o.run.result.ok() ? "" : "  FAILED: " + o.run.result.message));
  }
  // A verdict when there is a turn to each side.
  for (const auto& [i, k] : opposite_pull_outs(p.pull_outs)) {
    const auto &a = p.pull_outs[i], &b = p.pull_outs[k];
    const double diff = deg(std::abs(a.measures.residual_yaw_rate - b.measures.residual_yaw_rate));
    pages.line("");
    pages.line(pull_out_stable(a.measures, b.measures)
                   ? fmt::format("{:.1f}/{:.1f} DEG: RESIDUAL RATES DIFFER BY {:.4f} DEG/SEC - DIRECTIONALLY STABLE",
                                 deg(a.run.rudder), deg(b.run.rudder), diff)
                   : fmt::format("{:.1f}/{:.1f} DEG: RESIDUAL RATES DIFFER BY {:.4f} DEG/SEC - DIRECTIONALLY UNSTABLE "
                                 "(THE SHIP KEEPS TURNING)", deg(a.run.rudder), deg(b.run.rudder), diff));
  }
}

void reverse_spiral_pages(TextReport& r) {
  const Prediction& p = r.p;
  Pages& pages = r.pages;
  if (!p.reverse_spiral) return;
  const int rows_per_page = 50;
  int row = 0;
  for (const ReversePoint& pt : p.reverse_spiral->points) {
    if (row % rows_per_page == 0) {
      const int n = pages.begin();
      if (row == 0) r.contents.emplace_back("REVERSE SPIRAL (BECH)", n);
      pages.line(row == 0 ? "REVERSE SPIRAL (BECH): AUTOPILOT HOLDS EACH YAW RATE, MEAN RUDDER RECORDED"
                          : "REVERSE SPIRAL (CONTINUED)");
      pages.line("");
      pages.line(fmt::format("{:>12}{:>12}{:>12}{:>12}{:>12}", "COMMANDED", "MEAN", "MEAN", "SPEED", "TIME"));
      pages.line(fmt::format("{:>12}{:>12}{:>12}{:>12}{:>12}", "YAW RATE", "YAW RATE", "RUDDER", "", "TAKEN"));
      pages.line(fmt::format("{:>12}{:>12}{:>12}{:>12}{:>12}", "DEG/SEC", "DEG/SEC", "DEG", "KNOTS", "SEC"));
      pages.line("");
    }
    pages.line(fmt::format("{:12.3f}{:12.4f}{:12.2f}{:12.2f}{:12.0f}{}", deg(pt.commanded_yaw_rate),
                           deg(pt.mean_yaw_rate), deg(pt.mean_rudder), pt.speed / units::kKnot, pt.time,
                           pt.rudder_limited ? "  (RUDDER LIMIT: NOT REACHABLE)" : pt.steady ? "" : "  (NOT STEADY)"));
    ++row;
  }
  if (!p.reverse_spiral->result.ok()) pages.line("  MANEUVER FAILED: " + p.reverse_spiral->result.message);
}

}  // namespace shipman::text
