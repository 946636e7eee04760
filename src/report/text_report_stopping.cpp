// report.txt's crash-stop pages (docs/stopping.md) and the IMO page (docs/imo.md).
#include <cmath>
#include <fmt/format.h>

#include "report/distance_decimals.hpp"
#include "report/text_pages.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/crash_stop_history.hpp"
#include "shipman/report/text_report.hpp"
#include "shipman/stopping/crash_stop.hpp"

namespace shipman::text {
namespace {

using report::dotted;
using units::deg;

/// The crash stop's measures, the approach and the assumptions.
void crash_stop_measures(TextReport& r, const CrashStopRun& run, const StoppingData& data) {
  const Prediction& p = r.p;
  const Printing& pr = r.pr;
  Pages& pages = r.pages;
  const CrashStopMeasures& m = run.measures;
  const double L = p.ship.particulars.length_between_perpendiculars;
  const int dd = std::max(1, r.decimals);
  r.begin("CRASH STOP (FULL ASTERN)");
  pages.line(fmt::format("CRASH STOP: FULL ASTERN ORDERED AT TIME 0 FROM {:.2f} KNOTS, RUDDER TO {:g} DEG AND HELD",
                         p.ship.approach_speed / units::kKnot, deg(data.rudder)));
  pages.line("");
  auto distance = [&](const std::string& name, double metres) {
    pages.line(fmt::format("  {} = {:>12}  {:<4}({:.2f} L)", dotted(name), fmt::format("{:.{}f}", metres / pr.length, dd),
                           pr.length_name, metres / L));
  };
  if (!m.stopped)
    pages.line("  NOT STOPPED: " + upper(run.result.message.empty() ? std::string("no stop") : run.result.message));
  distance("TRACK REACH", m.track_reach);
  distance("HEAD REACH", m.head_reach);
  distance("LATERAL DEVIATION AT STOP (+ STARBOARD)", m.lateral_deviation);
  distance("LARGEST LATERAL DEVIATION", m.largest_lateral_deviation);
  pages.line(fmt::format("  {} = {:12.1f}  DEG", dotted("HEADING CHANGE AT STOP (+ STARBOARD)"), deg(m.heading_change)));
  pages.line(fmt::format("  {} = {:12.1f}  SEC", dotted("TIME TO STOP"), m.time_to_stop));
  pages.line(fmt::format("  {} = {:>12}  SEC", dotted("SHAFT REVERSAL TIME (REVS THROUGH ZERO)"),
                         m.shaft_reversal_time ? fmt::format("{:.1f}", *m.shaft_reversal_time) : "-"));
  pages.line("");
  pages.line(fmt::format("  {} = {:12.1f}  RPM", dotted("APPROACH REVOLUTIONS N0"), m.approach_revolutions * 60));
  pages.line(fmt::format("  {} = {:12.2f}  {}", dotted("APPROACH TORQUE Q0 (PER SHAFT)"), m.approach_torque / pr.torque,
                         pr.torque_name));
  pages.line(fmt::format("  {} = {:12.0f}  {}", dotted("APPROACH POWER P0 (PER SHAFT)"), m.approach_power / pr.power,
                         pr.power_name));
  pages.line("");
  pages.line("  ENGINE:    " + upper(data.assumptions_engine));
  pages.line("  PROPELLER: " + upper(data.assumptions_propeller));
  pages.line(fmt::format("  INTEGRATION: FIXED-STEP RUNGE-KUTTA 4, STEP {:.3f} SEC", run.time_step));
}

/// The crash stop's history every twice the report's print interval (20 s at full
/// scale), paginated as the other histories.
void crash_stop_history(TextReport& r, const CrashStopRun& run) {
  const Prediction& p = r.p;
  const Printing& pr = r.pr;
  Pages& pages = r.pages;
  const int dd = std::max(1, r.decimals);
  const std::vector<CrashStopRow> rows = crash_stop_rows(run, 2 * p.spec.history_interval);
  const int rows_per_page = 50;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (i % rows_per_page == 0) {
      if (i > 0) {
        pages.begin();
        pages.line("CRASH STOP (CONTINUED)");
      }
      pages.line("");
      pages.line(fmt::format("{:>8}{:>8}{:>8}{:>12}{:>12}{:>10}{:>11}{:>11}{:>9}  {}", "TIME", "SPEED U", "REVS",
                             "THRUST", "TORQUE", "POWER", "ADVANCE", "TRANSFER", "HEADING", "ENGINE"));
      pages.line(fmt::format("{:>8}{:>8}{:>8}{:>12}{:>12}{:>10}{:>11}{:>11}{:>9}  {}", "SEC", "KNOTS", "RPM",
                             pr.force_name, pr.torque_name, pr.power_name, pr.length_name, pr.length_name, "DEG",
                             "PHASE"));
      pages.line("");
    }
    const CrashStopRow& row = rows[i];
    pages.line(fmt::format("{:8.1f}{:8.2f}{:8.1f}{:12.2f}{:12.2f}{:10.0f}{:11.{}f}{:11.{}f}{:9.1f}  {}", row.t,
                           row.u / units::kKnot, row.revolutions * 60, row.thrust / pr.force, row.torque / pr.torque,
                           row.power / pr.power, row.advance / pr.length, dd, row.transfer / pr.length, dd,
                           deg(row.heading), upper(std::string(row.phase))));
  }
  pages.line("");
  pages.line("(THRUST, TORQUE AND POWER OF ONE PROPELLER; POWER = 2 PI N Q, NEGATIVE WHEN THE WATER DRIVES THE SHAFT)");
}

/// The criteria with their values, limits, margins and verdicts, and the verdict.
void imo_criteria(std::string& out, const imo::Assessment& a, const Printing& pr) {
  auto line = [&out](const std::string& s) { out += s + "\n"; };
  line("IMO STANDARDS FOR SHIP MANOEUVRABILITY (RESOLUTION MSC.137(76), MSC/CIRC.1053)");
  line("");
  line(fmt::format("L = {:.1f} {} (LENGTH BETWEEN PERPENDICULARS)   V = {:.2f} KNOTS = {:.3f} M/SEC (APPROACH SPEED)   L/V = {:.1f} SEC",
                   a.length / pr.length, pr.length_name, a.speed / units::kKnot, a.speed, a.l_over_v()));
  line("");
  line(fmt::format("{:<56}{:>7}{:>10}{:>10}{:>10}  {}", "CRITERION", "PARA.", "VALUE", "LIMIT", "MARGIN", "VERDICT"));
  line("");
  for (const imo::Criterion& c : a.criteria) {
    const std::string unit = c.unit == "L" ? " L" : " D";
    auto cell = [&](const std::optional<double>& v) {
      return v ? fmt::format("{:>10}", fmt::format("{:.2f}{}", *v, unit)) : fmt::format("{:>10}", "-");
    };
    const char* verdict = !c.assessed() ? "NOT ASSESSED" : c.passes() ? "PASS" : "FAIL";
    line(fmt::format("{:<56}{:>7}{}{}{}  {}", upper(c.name), c.reference, cell(c.value), cell(c.limit),
                     c.assessed() ? cell(c.margin()) : cell(std::nullopt), verdict));
    if (!c.assessed() && !c.note.empty()) line("      " + upper(c.note));
  }
  line("");
  line("(VALUES IN SHIP LENGTHS L OR IN DEG (D); MARGIN = LIMIT - VALUE, POSITIVE WHEN THE CRITERION IS MET)");
  line("");
  line("VERDICT: " + upper(a.summary()));
  line("");
}

/// The measures of the IMO maneuvers: initial turning, the zig-zags' overshoots.
void imo_maneuvers(std::string& out, const ImoResult& imo, const Printing& pr, int dd) {
  const imo::Assessment& a = imo.assessment;
  auto line = [&out](const std::string& s) { out += s + "\n"; };
  line("INITIAL TURNING (10 DEG RUDDER, TO 10 DEG CHANGE OF HEADING)");
  line(fmt::format("{:>10}{:>10}{:>14}{:>12}{:>10}", "RUDDER", "TIME", "DISTANCE", "ADVANCE", "DIST/L"));
  line(fmt::format("{:>10}{:>10}{:>14}{:>12}{:>10}", "DEG", "SEC", pr.length_name, pr.length_name, ""));
  for (const InitialTurningResult& r : imo.initial) {
    const InitialTurning& m = r.measures;
    line(fmt::format("{:10.1f}{:>10}{:>14}{:>12}{:>10}", deg(m.rudder), m.time ? fmt::format("{:.1f}", *m.time) : "-",
                     m.distance ? fmt::format("{:.{}f}", *m.distance / pr.length, dd) : "-",
                     m.advance ? fmt::format("{:.{}f}", *m.advance / pr.length, dd) : "-",
                     m.distance ? fmt::format("{:.2f}", *m.distance / a.length) : "-") +
         (r.run.result.ok() ? "" : "  FAILED"));
  }
  line("");
  line("ZIG-ZAGS (OVERSHOOT ANGLES IN DEG)");
  for (const ZigzagResult& z : imo.zigzags) {
    std::string ov = fmt::format("  {:.0f}/{:.0f} FIRST RUDDER TO {:<10}", deg(z.run.spec.rudder), deg(z.run.spec.heading),
                                 z.run.spec.first_side < 0 ? "STARBOARD" : "PORT");
    for (std::size_t i = 0; i < std::min<std::size_t>(z.measures.overshoots.size(), 6); ++i)
      ov += fmt::format("{:7.1f}", deg(z.measures.overshoots[i]));
    if (!z.run.result.ok()) ov += "  FAILED";
    line(ov);
  }
  line("");
}

/// The stopping ability: the crash stop's reaches, or why it is not assessed.
void imo_stopping(std::string& out, const ImoResult& imo, const Printing& pr, int dd) {
  const imo::Assessment& a = imo.assessment;
  auto line = [&out](const std::string& s) { out += s + "\n"; };
  const imo::Criterion* stopping = nullptr;
  for (const imo::Criterion& c : a.criteria)
    if (c.reference == "5.5") stopping = &c;
  if (imo.stop && imo.stop->measures.stopped && stopping && stopping->assessed()) {
    const CrashStopMeasures& m = imo.stop->measures;
    line(fmt::format("STOPPING ABILITY (CRASH STOP: FULL ASTERN FROM {:.2f} KNOTS, RUDDER {:g} DEG)",
                     a.speed / units::kKnot, deg(imo.stop_rudder)));
    auto measure = [&](const std::string& name, double metres) {
      line(fmt::format("  {} {:>12} {:<4}{:>8.2f} L", dotted(name, 36), fmt::format("{:.{}f}", metres / pr.length, dd),
                       pr.length_name, metres / a.length));
    };
    measure("TRACK REACH", m.track_reach);
    measure("HEAD REACH", m.head_reach);
    measure("LATERAL DEVIATION (AT STOP, + STBD)", m.lateral_deviation);
    measure("LARGEST LATERAL DEVIATION", m.largest_lateral_deviation);
    line(fmt::format("  {} {:>12.1f} SEC", dotted("TIME TO STOP", 36), m.time_to_stop));
    line(fmt::format("  {} {:>12} SEC", dotted("SHAFT REVERSAL TIME (N = 0)", 36),
                     m.shaft_reversal_time ? fmt::format("{:.1f}", *m.shaft_reversal_time) : "-"));
    line(fmt::format("  TRACK REACH LIMIT {:g} L{}", stopping->limit,
                     stopping->limit > imo::kTrackReachLimit ? " (THE ADMINISTRATION'S ALLOWANCE FOR A LARGE SHIP)" : ""));
    line("  THE STOPPING FIGURES REST ON THESE ASSUMPTIONS:");
    line("    ENGINE:    " + upper(imo.stop_assumptions_engine));
    line("    PROPELLER: " + upper(imo.stop_assumptions_propeller));
  } else {
    std::string why = stopping && !stopping->note.empty() ? stopping->note : std::string("no crash stop was run");
    if (why.rfind("not assessed: ", 0) == 0) why.erase(0, 14);  // the line says it already
    line("STOPPING ABILITY IS NOT ASSESSED: " + upper(why));
  }
}

}  // namespace

void crash_stop_pages(TextReport& r) {
  if (!r.p.crash_stop || !r.p.ship.stopping) return;
  crash_stop_measures(r, *r.p.crash_stop, *r.p.ship.stopping);
  crash_stop_history(r, *r.p.crash_stop);
}

void imo_page(TextReport& r) {
  if (!r.p.imo) return;
  r.begin("IMO MANOEUVRABILITY CRITERIA");
  std::string table = imo_table(*r.p.imo, r.pr.imperial);
  table.pop_back();
  r.lines(table);
}

}  // namespace shipman::text

namespace shipman {

std::string imo_table(const ImoResult& imo, bool imperial) {
  const text::Printing pr(imperial);
  std::string out;
  text::imo_criteria(out, imo.assessment, pr);
  const int dd = distance_decimals(imo.assessment.length / pr.length);
  text::imo_maneuvers(out, imo, pr, dd);
  text::imo_stopping(out, imo, pr, dd);
  return out;
}

}  // namespace shipman
