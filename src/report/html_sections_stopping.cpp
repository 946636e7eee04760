// report.html's crash-stop section (docs/stopping.md) and IMO section (docs/imo.md).
#include <cctype>
#include <cmath>
#include <fmt/format.h>

#include "report/html_sections.hpp"

namespace shipman::html {
namespace {

using units::deg;

/// The criteria with their values, limits, margins and verdicts, and the verdict.
void imo_criteria(HtmlReport& r) {
  const Units& u = r.u;
  Page& page = r.page;
  const imo::Assessment& a = r.p.imo->assessment;
  page.line("<section id=\"imo\"><h2>IMO manoeuvrability criteria</h2>");
  page.line("<p>Resolution MSC.137(76) with MSC/Circ.1053. " +
            esc(fmt::format("L = {} {}, V = {} kn ({} m/s), L/V = {} s.", num(a.length / u.length, 1), u.length_name,
                            num(a.speed / units::kKnot, 2), num(a.speed, 3), num(a.l_over_v(), 1))) +
            "</p>");
  page.line("<div class=\"block\"><h3>Criteria (values and limits in ship lengths L or degrees; margin = limit "
            "− value, positive when met)</h3><table class=\"imo\">");
  page.line("<thead><tr><th>criterion</th><th>paragraph</th><th>value</th><th>limit</th><th>margin</th>"
            "<th>verdict</th><th>note</th></tr></thead><tbody>");
  for (const imo::Criterion& c : a.criteria) {
    const std::string unit = c.unit == "L" ? " L" : c.unit == "deg" ? "°" : " " + c.unit;
    page.raw("<tr><td>" + esc(c.name) + "</td><td>" + esc(c.reference) + "</td>");
    std::string note = c.note;
    if (note.rfind("not assessed: ", 0) == 0) note.erase(0, 14);  // the verdict says it already
    if (c.assessed()) {
      page.raw("<td>" + esc(num(*c.value, 2) + unit) + "</td><td>" + esc(num(c.limit, 2) + unit) + "</td><td>" +
               esc(num(c.margin(), 2) + unit) + "</td>");
      page.raw(c.passes() ? "<td class=\"pass\">pass</td>" : "<td class=\"fail\">fail</td>");
    } else {
      page.raw("<td>–</td><td>" + esc(num(c.limit, 2) + unit) + "</td><td>–</td><td class=\"na\">not assessed</td>");
    }
    page.raw("<td class=\"note\">" + esc(note) + "</td>");
    page.line("</tr>");
  }
  page.line("</tbody></table></div>");
  {
    const imo::Verdict v = a.verdict();
    std::string sentence = a.summary();
    sentence[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(sentence[0])));
    page.line(fmt::format("<p><span class=\"{}\">{}.</span></p>",
                          v == imo::Verdict::Passes ? "pass" : v == imo::Verdict::Fails ? "fail" : "na", esc(sentence)));
  }
}

/// The measures of the IMO maneuvers: initial turning, the zig-zags' overshoots.
void imo_maneuvers(HtmlReport& r) {
  const Prediction& p = r.p;
  const Units& u = r.u;
  Page& page = r.page;
  const int dd = r.dd;
  const imo::Assessment& a = p.imo->assessment;
  if (!p.imo->initial.empty()) {
    std::vector<std::vector<std::string>> rows;
    for (const InitialTurningResult& r : p.imo->initial) {
      const InitialTurning& m = r.measures;
      rows.push_back({num(deg(m.rudder), 1), num(m.time, 1), num(scaled(m.distance, u.length), dd),
                      num(scaled(m.advance, u.length), dd), num(scaled(m.distance, a.length), 2),
                      status_text(r.run.result)});
    }
    page.table({th("rudder angle", "deg"), th("time", "s"), th("track distance", u.length_name),
                th("advance", u.length_name), th("distance", "L"), th("run")},
               rows, "", "Initial turning: 10° rudder to 10° change of heading");
  }
  if (!p.imo->zigzags.empty()) {
    std::vector<std::vector<std::string>> rows;
    for (const ZigzagResult& z : p.imo->zigzags) {
      std::string ov;
      for (std::size_t i = 0; i < std::min<std::size_t>(z.measures.overshoots.size(), 6); ++i)
        ov += (ov.empty() ? "" : ", ") + num(deg(z.measures.overshoots[i]), 1);
      rows.push_back({fmt::format("{:g}°/{:g}°", std::round(deg(z.run.spec.rudder)), std::round(deg(z.run.spec.heading))),
                      z.run.spec.first_side < 0 ? "starboard" : "port", ov.empty() ? "–" : ov,
                      status_text(z.run.result)});
    }
    page.table({th("zig-zag"), th("first rudder to"), th("overshoot angles", "deg"), th("run")}, rows, "",
               "IMO zig-zags");
  }
}

}  // namespace

void crash_stop_section(HtmlReport& r) {
  const Prediction& p = r.p;
  const Units& u = r.u;
  Page& page = r.page;
  const int dd = r.dd;
  const double L = p.ship.particulars.length_between_perpendiculars;
  if (!p.crash_stop || !p.ship.stopping) return;
  const CrashStopRun& run = *p.crash_stop;
  const CrashStopMeasures& m = run.measures;
  const StoppingData& data = *p.ship.stopping;
  const int sd = std::max(1, dd);
  page.line("<section id=\"crash_stop\"><h2>Crash stop</h2>");
  page.line("<p>" + esc(fmt::format("Full astern ordered at t = 0 from {} kn, the rudder to {}° and held ({}). ",
                                    num(p.ship.approach_speed / units::kKnot, 2), num(deg(data.rudder), 1),
                                    status_text(run.result))) +
            "Engine: " + esc(data.assumptions_engine) + ". Propeller: " + esc(data.assumptions_propeller) +
            ". The model is shipman's docs/stopping.md.</p>");
  auto dist = [&](double metres) { return std::vector<std::string>{num(metres / u.length, sd), num(metres / L, 2)}; };
  std::vector<std::vector<std::string>> rows;
  auto add = [&](const std::string& name, const std::vector<std::string>& cells) {
    rows.push_back({name, cells[0], cells[1]});
  };
  if (m.stopped) {
    add("track reach", dist(m.track_reach));
    add("head reach", dist(m.head_reach));
    add("lateral deviation at stop (+ starboard)", dist(m.lateral_deviation));
  }
  add("largest lateral deviation", dist(m.largest_lateral_deviation));
  page.table({th("measure"), th("distance", u.length_name), th("distance", "L")}, rows, "", "Reaches");
  std::vector<std::vector<std::string>> times;
  if (m.stopped) times.push_back({"time to stop", num(m.time_to_stop, 1), "s"});
  times.push_back({"shaft reversal (revolutions through zero)", num(m.shaft_reversal_time, 1), "s"});
  times.push_back({"approach revolutions n₀", num(m.approach_revolutions * 60, 1), "rpm"});
  times.push_back({"approach torque Q₀ (per shaft)", num(m.approach_torque / u.torque, 1), u.torque_name});
  times.push_back({"approach power P₀ (per shaft)", num(m.approach_power / u.power, 0), u.power_name});
  page.table({th("quantity"), th("value"), th("unit")}, times, "", "Times and the approach");
  r.figures("stopping");
  page.line("</section>");
}

void imo_section(HtmlReport& r) {
  if (!r.p.imo) return;
  imo_criteria(r);
  imo_maneuvers(r);
  r.figures("imo");
  r.page.line("</section>");
}

}  // namespace shipman::html
