// The study's text report, report.txt (docs/study.md section 5): what was studied, the
// inputs and key parameters per case, the failed cases, and the Monte-Carlo statistics
// with the share of samples that pass each IMO criterion.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fmt/format.h>

#include "shipman/study/results.hpp"
#include "study_text.hpp"

namespace shipman {
namespace {

using study_text::Columns;
using study_text::columns;
using study_text::Display;
using study_text::display_of;
using study_text::ends_with;
using study_text::find_metric;

std::string fixed(double v, int width) {
  // Enough digits for the magnitude, never more than 5 significant ones.
  const double a = std::abs(v);
  const int decimals = a >= 1000 ? 0 : a >= 100 ? 1 : a >= 10 ? 2 : a >= 1 ? 3 : 4;
  return fmt::format("{:>{}.{}f}", v, width, decimals);
}

std::string cell(const std::optional<double>& v, const Display& d, int width) {
  if (!v) return fmt::format("{:>{}}", "-", width);
  return fixed(*v * d.factor, width);
}

/// The short table of the report: these metrics when present, in this order.
std::vector<std::pair<std::string, std::string>> key_columns(const std::vector<std::string>& metrics) {
  std::vector<std::pair<std::string, std::string>> out;  // metric, heading
  auto has = [&](const std::string& m) { return std::find(metrics.begin(), metrics.end(), m) != metrics.end(); };
  if (has("stability_C")) out.emplace_back("stability_C", "C");
  // The 35 deg port turn when there is one, else the first turn.
  std::string turn;
  for (const auto& m : metrics)
    if (m.rfind("turn_", 0) == 0 && ends_with(m, "_advance_90_m")) {
      const std::string pre = m.substr(0, m.size() - std::string("_advance_90_m").size());
      if (turn.empty() || pre == "turn_+35") turn = pre;
    }
  if (!turn.empty()) {
    const std::string a = turn.substr(5);
    for (const auto& [suffix, head] : std::vector<std::pair<std::string, std::string>>{
             {"_advance_90_m", "ADV"}, {"_tactical_diameter_m", "TD"}, {"_steady_radius_m", "R"}, {"_steady_speed_kn", "U"}})
      if (has(turn + suffix)) out.emplace_back(turn + suffix, head + a);
  }
  std::string zig;
  for (const auto& m : metrics)
    if (m.rfind("zigzag_", 0) == 0 && ends_with(m, "_overshoot_1_deg")) {
      zig = m.substr(0, m.size() - std::string("_overshoot_1_deg").size());
      break;
    }
  if (!zig.empty())
    for (const auto& [suffix, head] : std::vector<std::pair<std::string, std::string>>{
             {"_overshoot_1_deg", "OS1"}, {"_overshoot_2_deg", "OS2"}, {"_period_s", "PERIOD"}, {"_min_speed_kn", "UMIN"}})
      if (has(zig + suffix)) out.emplace_back(zig + suffix, head);
  if (has("spiral_loop_width_deg")) out.emplace_back("spiral_loop_width_deg", "LOOP W");
  if (has("spiral_loop_height_deg_s")) out.emplace_back("spiral_loop_height_deg_s", "LOOP H");
  // The crash stop: track reach and head reach in L, time to stop.
  for (const auto& [m, head] : std::vector<std::pair<std::string, std::string>>{
           {"crash_stop_track_reach_L", "TRACK"}, {"crash_stop_head_reach_L", "HEAD"}, {"crash_stop_time_to_stop_s", "TSTOP"}})
    if (has(m)) out.emplace_back(m, head);
  return out;
}

std::string imo_label(const std::string& metric) {
  // "imo_turning_ability_port_advance_pass" -> "turning ability port advance",
  // "imo_10_10_zig_zag_port_first_first_overshoot_pass" -> "10/10 zig-zag port first first overshoot"
  std::string s = metric.substr(4, metric.size() - 4 - std::string("_pass").size());
  std::replace(s.begin(), s.end(), '_', ' ');
  for (std::size_t at; (at = s.find("zig zag")) != std::string::npos;) s.replace(at, 7, "zig-zag");
  if (s.size() > 5 && std::isdigit(static_cast<unsigned char>(s[0])))
    if (const auto sp = s.find(' '); sp != std::string::npos && sp + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[sp + 1])))
      s[sp] = '/';
  return s;
}

}  // namespace

namespace {

/// The report's lines, each written with its newline.
struct Lines {
  std::string text;
  void operator()(const std::string& s) { text += s + "\n"; }
};

/// How many cases ended how.
struct Outcomes {
  std::size_t ok = 0, failed = 0, invalid = 0;
};
Outcomes outcomes(const StudyResults& r) {
  Outcomes n;
  for (const auto& c : r.cases) {
    n.ok += c.status == "ok";
    n.failed += c.status == "failed";
    n.invalid += c.status == "invalid";
  }
  return n;
}

/// The title, the files, the kind of study and how its cases ended.
void header(Lines& line, const StudyResults& r, const Outcomes& n) {
  line("SHIPMAN STUDY: " + r.title);
  if (!r.description.empty()) line(r.description);
  line("");
  line(fmt::format("  STUDY FILE   {}", r.file));
  line(fmt::format("  BASE SHIP    {} (\"{}\")", r.base_file, r.ship_title));
  if (monte_carlo(r.kind)) {
    const std::size_t points = r.total_cases / (r.sample_count + 1);
    line(fmt::format("  KIND         Monte-Carlo: {} samples and the nominal case, seed {}{}", r.sample_count, r.seed.value_or(0),
                     r.kind == "monte_carlo" ? "" : fmt::format(", around each of {} points ({})", points, r.kind.substr(14))));
    for (std::size_t i = 0; i < r.sampling.size(); ++i)
      line(fmt::format("  {:<12} {}", i == 0 ? "SAMPLED" : "", r.sampling[i]));
  } else {
    line(fmt::format("  KIND         {} ({} case{})", r.kind, r.total_cases, r.total_cases == 1 ? "" : "s"));
  }
  line(fmt::format("  CASES        {} run: {} ok, {} failed, {} invalid{}", r.cases.size(), n.ok, n.failed, n.invalid,
                   r.complete() ? "" : fmt::format(" (of {}: INCOMPLETE)", r.total_cases)));
  line("");
}

/// What each case set, as written in the ship file's terms.
void inputs_per_case(Lines& line, const StudyResults& r) {
  line("INPUTS PER CASE (AS WRITTEN IN THE SHIP FILE'S TERMS)");
  line("");
  std::size_t w = 4;
  for (const auto& c : r.cases) w = std::max(w, c.name.size());
  for (const auto& c : r.cases) {
    std::string set;
    for (const auto& i : c.inputs) set += (set.empty() ? "" : ", ") + i.key + " = " + i.text;
    line(fmt::format("  {:>4}  {:<{}}  {}", c.index, c.name, w, set.empty() ? "(the base ship)" : set));
  }
  line("");
}

/// The key parameters of each case, in the columns `keys` (metric, heading).
void key_parameters_per_case(Lines& line, const StudyResults& r,
                             const std::vector<std::pair<std::string, std::string>>& keys) {
  line(fmt::format("KEY PARAMETERS PER CASE (LENGTHS IN {}, SPEEDS IN KNOTS, ANGLES IN DEG, TIMES IN S, RATES IN DEG/S; C IN 1E-5)",
                   display_units(r.display).length.report_name));
  line("");
  for (const auto& [metric, head] : keys) line(fmt::format("  {:<8} {}", head, metric));
  line("");
  std::size_t w = 4;
  for (const auto& c : r.cases) w = std::max(w, std::min<std::size_t>(c.name.size(), 28));
  std::string head = fmt::format("  {:>4}  {:<{}}  {:<7}", "#", "CASE", w, "STATUS");
  for (const auto& [metric, h] : keys) head += fmt::format(" {:>9}", h);
  line(head);
  for (const auto& c : r.cases) {
    std::string row = fmt::format("  {:>4}  {:<{}}  {:<7}", c.index, c.name.substr(0, 28), w, c.status);
    for (const auto& [metric, h] : keys) {
      const auto* m = find_metric(c, metric);
      row += " " + cell(m ? *m : std::nullopt, display_of(metric, r.display), 9);
    }
    line(row);
  }
  line("");
}

/// The failed and invalid cases with their messages, the first 50.
void failures(Lines& line, const StudyResults& r, const Outcomes& n) {
  line("FAILED AND INVALID CASES");
  line("");
  std::size_t shown = 0;
  for (const auto& c : r.cases) {
    if (c.status == "ok") continue;
    if (++shown > 50) {
      line(fmt::format("  ... and {} more (summary.csv)", n.failed + n.invalid - 50));
      break;
    }
    line(fmt::format("  {:>4}  {}  {}: {}", c.index, c.name, c.status, c.message));
  }
  line("");
}

/// The statistics of each measured parameter over the samples (the IMO ones apart).
void parameter_statistics(Lines& line, const StudyResults& r, const std::vector<MetricStatistics>& stats) {
  line(fmt::format("MONTE-CARLO STATISTICS OVER THE SAMPLES THAT MEASURED EACH PARAMETER (N); NOMINAL = EVERY INPUT AT ITS MEAN"));
  line(fmt::format("(LENGTHS IN {}; PERCENTILES LINEAR BETWEEN ORDER STATISTICS; SD WITH N - 1)",
                   display_units(r.display).length.report_name));
  line("");
  line(fmt::format("  {:<46} {:>6} {:>10} {:>10} {:>10} {:>10} {:>10} {:>10} {:>5}", "PARAMETER", "UNIT", "NOMINAL", "MEAN", "SD",
                   "P5", "P50", "P95", "N"));
  for (const auto& s : stats) {
    if (s.name.rfind("imo_", 0) == 0 || s.n == 0) continue;
    const Display d = display_of(s.name, r.display);
    line(fmt::format("  {:<46} {:>6} {} {} {} {} {} {} {:>5}", s.name, d.unit, cell(s.nominal, d, 10), fixed(s.mean * d.factor, 10),
                     fixed(s.sd * d.factor, 10), fixed(s.p5 * d.factor, 10), fixed(s.p50 * d.factor, 10),
                     fixed(s.p95 * d.factor, 10), s.n));
  }
  line("");
}

bool is_imo_pass(const std::string& name) { return name.rfind("imo_", 0) == 0 && ends_with(name, "_pass"); }

/// The share of the samples that pass each IMO criterion, with the nominal verdict and the
/// percentiles of the criterion's value; nothing when no criterion was assessed.
void imo_statistics(Lines& line, const std::vector<MetricStatistics>& stats) {
  if (std::none_of(stats.begin(), stats.end(), [](const MetricStatistics& s) { return is_imo_pass(s.name); })) return;
  line("IMO MSC.137(76) CRITERIA: SHARE OF THE SAMPLES THAT PASS (OF THOSE ASSESSED); VALUES IN L OR DEG");
  line("");
  line(fmt::format("  {:<46} {:>8} {:>10} {:>10} {:>10} {:>10} {:>5}", "CRITERION", "NOMINAL", "VALUE P5", "P50", "P95",
                   "PASS", "N"));
  for (const auto& s : stats) {
    if (!is_imo_pass(s.name)) continue;
    std::string verdict = !s.nominal ? "-" : *s.nominal > 0.5 ? "PASS" : "FAIL";
    const std::string value_name = s.name.substr(0, s.name.size() - 5) + "_value";
    const auto v = std::find_if(stats.begin(), stats.end(), [&](const MetricStatistics& x) { return x.name == value_name; });
    const bool has_v = v != stats.end() && v->n > 0;
    if (s.name == "imo_all_pass") {
      line(fmt::format("  {:<46} {:>8} {:>10} {:>10} {:>10} {:>9.1f}% {:>5}", "all criteria", verdict, "", "", "", 100 * s.mean, s.n));
      continue;
    }
    line(fmt::format("  {:<46} {:>8} {} {} {} {:>9.1f}% {:>5}", imo_label(s.name), verdict,
                     has_v ? fixed(v->p5, 10) : fmt::format("{:>10}", "-"), has_v ? fixed(v->p50, 10) : fmt::format("{:>10}", "-"),
                     has_v ? fixed(v->p95, 10) : fmt::format("{:>10}", "-"), s.n ? 100 * s.mean : 0.0, s.n));
  }
  line("  (stopping ability is not assessed: the model has no astern thrust)");
  line("");
}

/// The Monte-Carlo statistics: once, or once per point of a Monte-Carlo around cases or a grid.
void monte_carlo_statistics(Lines& line, const StudyResults& r) {
  const auto all_stats = study_statistics(r);
  std::vector<std::string> stat_points;  // one "" for a plain Monte-Carlo
  for (const auto& s : all_stats)
    if (stat_points.empty() || stat_points.back() != s.point) stat_points.push_back(s.point);
  for (const auto& point : stat_points) {
    std::vector<MetricStatistics> stats;
    for (const auto& s : all_stats)
      if (s.point == point) stats.push_back(s);
    if (!point.empty()) {
      line("MONTE-CARLO AROUND THE POINT " + point);
      line("");
    }
    parameter_statistics(line, r, stats);
    imo_statistics(line, stats);
  }
}

}  // namespace

std::string study_report(const StudyResults& r) {
  const Columns cols = columns(r);
  const Outcomes n = outcomes(r);
  Lines line;
  header(line, r, n);
  const auto keys = key_columns(cols.metrics);
  const bool per_case = r.cases.size() <= 200;
  if (per_case && !monte_carlo(r.kind) && !cols.inputs.empty()) inputs_per_case(line, r);
  if (per_case && !keys.empty()) {
    key_parameters_per_case(line, r, keys);
  } else if (!per_case) {
    line(fmt::format("KEY PARAMETERS PER CASE: see summary.csv ({} cases)", r.cases.size()));
    line("");
  }
  if (n.failed + n.invalid > 0) failures(line, r, n);
  monte_carlo_statistics(line, r);
  line("Every case: summary.csv; each case's results: cases/NNNN_NAME/results.json (docs/study.md).");
  return line.text;
}

}  // namespace shipman
