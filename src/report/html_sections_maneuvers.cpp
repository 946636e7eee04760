// report.html's maneuver sections (docs/plots.md, "The HTML report"): turning circles,
// zig-zags, the spiral and the reverse spiral, the pull-outs (docs/maneuvers.md).
#include <cmath>
#include <fmt/format.h>

#include "report/html_sections.hpp"

namespace shipman::html {
namespace {

using units::deg;

/// History rows every `interval` seconds, as the text report's pages 5-8.
void history(Page& page, const std::string& summary, const Trajectory& tr, double interval, const Units& u,
             double t_end, int distance_decimals) {
  if (tr.empty()) return;
  const int dd = std::max(1, distance_decimals);
  std::vector<std::vector<std::string>> rows;
  for (double t = 0; t <= std::min(t_end, tr.back().t) + 1e-9; t += interval) {
    const State x = tr.at(t);
    rows.push_back({num(t, 1), num(deg(tr.rudder_at(t)), 1), num(x.x0 / u.length, dd), num(x.y0 / u.length, dd),
                    num(x.speed() / units::kKnot, 2), num(deg(x.psi), 1), num(deg(x.r), 3), num(deg(x.drift()), 1)});
  }
  page.line("<details><summary>" + esc(summary) + "</summary>");
  page.table({th("time", "s"), th("rudder angle", "deg"), th("advance", u.length_name), th("transfer", u.length_name),
              th("speed", "kn"), th("heading", "deg"), th("yaw rate", "deg/s"), th("drift angle", "deg")},
             rows, "history");
  page.line("</details>");
}

}  // namespace

void turning_section(HtmlReport& r) {
  const Prediction& p = r.p;
  const Units& u = r.u;
  Page& page = r.page;
  const int dd = r.dd;
  if (p.turning_parameters.empty() && p.turning_circles.empty()) return;
  page.line("<section id=\"turning\"><h2>Turning circles</h2>");
  if (!p.turning_parameters.empty()) {
    std::vector<std::vector<std::string>> rows;
    for (const TurningResult& t : p.turning_parameters) {
      const TurningParameters& q = t.parameters;
      rows.push_back({num(deg(q.rudder), 1), num(scaled(q.advance_90, u.length), dd),
                      num(scaled(q.transfer_90, u.length), dd), num(scaled(q.max_advance, u.length), dd),
                      num(scaled(q.tactical_diameter, u.length), dd), num(q.time_90, 1), num(q.time_180, 1),
                      num(scaled(q.max_transfer, u.length), dd), num(scaled(q.steady_radius, u.length), dd),
                      num(q.steady_drift ? std::optional<double>(deg(*q.steady_drift)) : std::nullopt, 1),
                      num(scaled(q.steady_speed, units::kKnot), 2), status_text(t.run.result)});
    }
    page.table({th("rudder angle", "deg"), th("advance (90°)", u.length_name), th("transfer (90°)", u.length_name),
                th("max. advance", u.length_name), th("tactical diameter", u.length_name), th("time to 90°", "s"),
                th("time to 180°", "s"), th("max. transfer", u.length_name), th("steady radius", u.length_name),
                th("steady drift", "deg"), th("final speed", "kn"), th("run")},
               rows, "", "Turning-circle parameters (rudder + to port; a port turn has negative transfer)");
  }
  r.figures("turning");
  for (const TurningResult& t : p.turning_circles) {
    if (t.run.trajectory.empty()) continue;
    history(page, fmt::format("History of the {:.1f}° rudder turn, every {:g} s", deg(t.run.command),
                              p.spec.history_interval),
            t.run.trajectory, p.spec.history_interval, u, t.run.trajectory.back().t, dd);
    if (!t.run.result.ok()) page.line("<p class=\"fail\">Maneuver failed: " + esc(t.run.result.message) + "</p>");
  }
  page.line("</section>");
}

void zigzag_section(HtmlReport& r) {
  const Prediction& p = r.p;
  const Units& u = r.u;
  Page& page = r.page;
  const int dd = r.dd;
  if (p.zigzags.empty()) return;
  page.line("<section id=\"zigzag\"><h2>Zig-zag maneuvers</h2>");
  std::vector<std::vector<std::string>> rows;
  auto list = [](const std::vector<double>& v, double scale, int decimals) {
    std::string s;
    for (double x : v) s += (s.empty() ? "" : ", ") + num(x / scale, decimals);
    return s.empty() ? std::string("–") : s;
  };
  for (const ZigzagResult& z : p.zigzags) {
    rows.push_back({fmt::format("{:g}°/{:g}°", std::round(deg(z.run.spec.rudder) * 10) / 10,
                                std::round(deg(z.run.spec.heading) * 10) / 10),
                    z.run.spec.first_side < 0 ? "starboard" : "port", list(z.measures.overshoots, units::kDegree, 1),
                    z.measures.reach_times.empty() ? "–" : num(z.measures.reach_times.front(), 1),
                    num(z.measures.period, 1), list(z.run.execute_times, 1.0, 1), status_text(z.run.result)});
  }
  page.table({th("zig-zag δ/ψ"), th("first rudder to"), th("overshoot angles", "deg"), th("time to 1st execute", "s"),
              th("period", "s"), th("execute times", "s"), th("run")},
             rows, "", "Zig-zag measures (overshoot: heading beyond ±ψ after each reversal)");
  r.figures("zigzag");
  for (const ZigzagResult& z : p.zigzags) {
    if (z.run.trajectory.empty()) continue;
    history(page, fmt::format("History of the {:g}°/{:g}° zig-zag, first rudder to {}, every {:g} s",
                              std::round(deg(z.run.spec.rudder) * 10) / 10,
                              std::round(deg(z.run.spec.heading) * 10) / 10,
                              z.run.spec.first_side < 0 ? "starboard" : "port", p.spec.history_interval),
            z.run.trajectory, p.spec.history_interval, u, z.run.spec.duration, dd);
    if (!z.run.result.ok()) page.line("<p class=\"fail\">Maneuver failed: " + esc(z.run.result.message) + "</p>");
  }
  page.line("</section>");
}

void spiral_section(HtmlReport& r) {
  const Prediction& p = r.p;
  const Units& u = r.u;
  Page& page = r.page;
  const int dd = r.dd;
  if (!p.spiral && !p.reverse_spiral) return;
  const double L = p.ship.particulars.length_between_perpendiculars;
  page.line("<section id=\"spiral\"><h2>Spiral</h2>");
  r.figures("spiral");  // before the long tables
  if (p.spiral) {
    std::vector<std::vector<std::string>> rows;
    for (const SpiralPoint& s : p.spiral->points)
      rows.push_back({num(deg(s.rudder), 1), num(deg(s.steady_yaw_rate), 3),
                      num(s.speed > 0 ? L * s.steady_yaw_rate / s.speed : 0.0, 3), num(s.time_to_steady, 0),
                      num(s.speed / units::kKnot, 2), num(deg(s.drift), 1), num(scaled(s.radius, u.length), dd),
                      s.steady ? "steady" : "not steady"});
    page.table({th("rudder angle", "deg"), th("steady yaw rate", "deg/s"), th("L/R", "–"),
                th("time to steady state", "s"), th("speed", "kn"), th("drift angle", "deg"),
                th("turning radius", u.length_name), th("state")},
               rows, "", "Spiral steps in the order executed");
    if (!p.spiral->run.result.ok())
      page.line("<p class=\"fail\">Maneuver failed: " + esc(p.spiral->run.result.message) + "</p>");
  }
  if (p.reverse_spiral) {
    page.line("<h3 id=\"reverse_spiral\">Reverse spiral (Bech)</h3>");
    page.line("<p class=\"note\">An autopilot holds each commanded yaw rate; the mean rudder angle it needs is "
              "recorded. Its points are the diamonds on the spiral plots.</p>");
    std::vector<std::vector<std::string>> rows;
    for (const ReversePoint& r : p.reverse_spiral->points)
      rows.push_back({num(deg(r.commanded_yaw_rate), 3), num(deg(r.mean_yaw_rate), 4), num(deg(r.mean_rudder), 2),
                      num(r.speed / units::kKnot, 2), num(r.time, 0),
                      r.rudder_limited ? "rudder at its limit" : r.steady ? "steady" : "not steady"});
    page.table({th("commanded yaw rate", "deg/s"), th("mean yaw rate", "deg/s"), th("mean rudder angle", "deg"),
                th("speed", "kn"), th("time taken", "s"), th("state")},
               rows, "", "Reverse-spiral points in the order run");
    if (!p.reverse_spiral->result.ok())
      page.line("<p class=\"fail\">Maneuver failed: " + esc(p.reverse_spiral->result.message) + "</p>");
  }
  page.line("</section>");
}

void pull_out_section(HtmlReport& r) {
  const Prediction& p = r.p;
  Page& page = r.page;
  if (p.pull_outs.empty()) return;
  page.line("<section id=\"pull_out\"><h2>Pull-out tests</h2>");
  if (p.initial_condition == InitialCondition::StraightEquilibrium)
    page.line(fmt::format("<p class=\"note\">Steady turn, then the rudder back to the straight-course angle {} deg: "
                          "a directionally stable ship settles to zero yaw rate after a turn to either side.</p>",
                          num(deg(p.initial_rudder), 2)));
  else
    page.line(fmt::format("<p class=\"note\">Steady turn, then the rudder back to the initial angle {} deg (the "
                          "1965 neutral angle, v = 0): a directionally stable ship settles to the same yaw rate after "
                          "a turn to either side, not zero, as that start is not a straight-course equilibrium of "
                          "the nonlinear model.</p>",
                          num(deg(p.initial_rudder), 2)));
  std::vector<std::vector<std::string>> rows;
  for (const PullOutResult& r : p.pull_outs) {
    const double end = r.run.trajectory.empty() ? r.run.t_release : r.run.trajectory.back().t;
    rows.push_back({num(deg(r.run.rudder), 1), num(r.run.t_release, 0), num(deg(r.measures.release_yaw_rate), 4),
                    num(deg(r.measures.residual_yaw_rate), 4), num(end - r.run.t_release, 0),
                    status_text(r.run.result)});
  }
  page.table({th("rudder angle", "deg"), th("released at", "s"), th("yaw rate at release", "deg/s"),
              th("residual yaw rate", "deg/s"), th("run after release", "s"), th("run")},
             rows);
  for (const auto& [i, k] : opposite_pull_outs(p.pull_outs)) {
    const auto &a = p.pull_outs[i], &b = p.pull_outs[k];
    const bool stable = pull_out_stable(a.measures, b.measures);
    page.line(fmt::format("<p>{:g}°/{:g}°: the residual rates differ by {} deg/s — <span class=\"{}\">{}</span>.</p>",
                          std::round(deg(a.run.rudder) * 10) / 10, std::round(deg(b.run.rudder) * 10) / 10,
                          num(deg(std::abs(a.measures.residual_yaw_rate - b.measures.residual_yaw_rate)), 4),
                          stable ? "pass" : "fail",
                          stable ? "directionally stable" : "directionally unstable (the ship keeps turning)"));
  }
  r.figures("pull_out");
  page.line("</section>");
}

}  // namespace shipman::html
