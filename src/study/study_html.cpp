// A study's report.html (shipman/study/study_plots.hpp; docs/study.md section 5): what was
// studied, the cases with their inputs and key measures, the failed cases, the
// Monte-Carlo statistics, then the plots drawn, by group.

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <string_view>

#include "report/html_parts.hpp"
#include "shipman/study/study_plots.hpp"
#include "study/study_figures.hpp"
#include "study_text.hpp"

namespace shipman {
namespace {

namespace H = html_parts;
using study_figures::metric_label;
using study_figures::metric_of;
using study_text::ends_with;

std::string esc(std::string_view t) { return H::escape(t); }

/// The page's text, line by line.
struct Page {
  std::string text;
  void operator()(const std::string& t) { text += t + "\n"; }
};

/// How many cases ended how.
struct Outcomes {
  std::size_t ok = 0, failed = 0, invalid = 0;
};

/// "inputs", "histograms" or "overlays": the section a plot goes in.
std::string group_of(const HtmlPlot& p) {
  return p.group == "inputs" ? std::string("inputs") : p.group == "histogram" ? std::string("histograms") : std::string("overlays");
}

/// The page's sections (id, heading), those with nothing to show left out.
std::vector<std::pair<std::string, std::string>> sections_of(const std::vector<HtmlPlot>& plots, const Outcomes& n,
                                                             bool statistics) {
  auto any_plots = [&](const std::string& id) {
    return std::any_of(plots.begin(), plots.end(), [&](const HtmlPlot& p) { return group_of(p) == id; });
  };
  std::vector<std::pair<std::string, std::string>> sections;
  sections.emplace_back("cases", "Cases and key measures");
  if (n.failed + n.invalid) sections.emplace_back("failed", "Failed and invalid cases");
  if (statistics) sections.emplace_back("statistics", "Monte-Carlo statistics");
  if (any_plots("inputs")) sections.emplace_back("inputs", "Measures against the inputs");
  if (any_plots("overlays")) sections.emplace_back("overlays", "Overlays of the cases");
  if (any_plots("histograms")) sections.emplace_back("histograms", "Histograms");
  return sections;
}

/// The head, the title with what was studied, and the contents.
void head(Page& line, const StudyResults& r, const Outcomes& n, const std::vector<std::pair<std::string, std::string>>& sections) {
  line("<!DOCTYPE html>");
  line("<html lang=\"en\"><head><meta charset=\"utf-8\">");
  line("<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">");
  line("<meta name=\"generator\" content=\"shipman\">");
  line("<title>" + esc(r.title) + " — shipman study</title>");
  line("<style>" + H::style() +
       "table.cases td:nth-child(2), table.cases td:nth-child(3) { text-align: left; white-space: nowrap; }\n"
       "table.cases { font-size: 0.9em; }\n</style>");
  line("</head><body>");
  line("<header><h1>" + esc(r.title) + "</h1>");
  if (!r.description.empty()) line("<p class=\"meta\">" + esc(r.description) + "</p>");
  line("<p class=\"meta\">" +
       esc(fmt::format("Study file {}; base ship {} (\"{}\"). {}: {} case{}, {} ok, {} failed, {} invalid.", r.file, r.base_file,
                       r.ship_title,
                       monte_carlo(r.kind) ? fmt::format("{}: Monte-Carlo, {} samples and the nominal case, seed {}", r.kind, r.sample_count,
                                                            r.seed.value_or(0))
                                               : r.kind,
                       r.cases.size(), r.cases.size() == 1 ? "" : "s", n.ok, n.failed, n.invalid)) +
       "</p>");
  line("<p class=\"meta\">Rudder angles + to port; heading, yaw rate and transfer + to starboard. Every number is also in "
       "summary.csv and study.json beside this page; each case's results in cases/NNNN_NAME/results.json.</p>");
  line("</header>");
  line("<nav><h2 id=\"contents\">Contents</h2><ol>");
  for (const auto& [id, name] : sections) line("<li><a href=\"#" + id + "\">" + esc(name) + "</a></li>");
  line("</ol></nav>");
}

/// The heading row of the cases' table: #, case, status, each input over its unit, each
/// key measure over its display unit, the IMO verdict.
std::vector<std::string> cases_head(const StudyResults& r, const std::vector<InputColumn>& columns,
                                    const std::vector<std::string>& measures, bool imo) {
  std::vector<std::string> head{H::th("#"), H::th("case"), H::th("status")};
  for (const auto& col : columns) {
    const std::string unit = !col.unit.empty() ? col.unit : col.scale != 1 ? fmt::format("×{:g}", col.scale) : "";
    head.push_back(H::th(col.key, unit));
  }
  for (const auto& m : measures) {
    // "turn_+35_tactical_diameter_m" -> "turn +35 tactical diameter" over its unit.
    const auto d = study_text::display_of(m, r.display);
    std::string name = metric_label(m, r.display);
    if (const auto bracket = name.find(" ["); bracket != std::string::npos) name.resize(bracket);
    std::replace(name.begin(), name.end(), '_', ' ');
    head.push_back(H::th(name, d.unit));
  }
  if (imo) head.push_back(H::th("IMO verdict"));
  return head;
}

/// One case's row: inputs (numbers in their column's unit), key measures in display units.
std::vector<std::string> case_row(const StudyResults& r, const CaseResult& c, const std::vector<InputColumn>& columns,
                                  const std::vector<std::string>& measures, bool imo) {
  std::vector<std::string> row{std::to_string(c.index), c.name, c.status};
  for (const auto& col : columns) {
    const StudyInput* i = study_text::find_input(c, col.key);
    row.push_back(!i ? "" : col.numeric ? fmt::format("{:.6g}", *input_number(*i, col)) : i->text);
  }
  for (const auto& m : measures) {
    const auto v = metric_of(c, m);
    const auto d = study_text::display_of(m, r.display);
    const double shown = v ? std::abs(*v * d.factor) : 0;
    row.push_back(H::num(v ? std::optional<double>(*v * d.factor) : std::nullopt, shown >= 100 ? 0 : shown >= 10 ? 1 : shown >= 1 ? 2 : 4));
  }
  if (imo) {
    const auto v = metric_of(c, "imo_all_pass");
    row.push_back(!v ? "–" : *v > 0.5 ? "pass" : "fail");
  }
  return row;
}

/// The cases, the first 200, with their inputs and key measures.
void cases_section(Page& line, const StudyResults& r) {
  std::vector<InputColumn> columns;
  for (const auto& k : study_text::columns(r).inputs) columns.push_back(input_column(r, k));
  std::vector<std::string> measures;
  for (const auto& m : study_figures::response_metrics(r, {}, true))
    if (m.rfind("imo_", 0) != 0) measures.push_back(m);
  const bool imo = std::any_of(r.cases.begin(), r.cases.end(), [](const CaseResult& c) { return metric_of(c, "imo_all_pass").has_value(); });
  line("<section id=\"cases\"><h2>Cases and key measures</h2>");
  constexpr std::size_t kRows = 200;
  std::vector<std::vector<std::string>> rows;
  for (const auto& c : r.cases) {
    if (rows.size() >= kRows) break;
    rows.push_back(case_row(r, c, columns, measures, imo));
  }
  line.text += H::table(cases_head(r, columns, measures, imo), rows, "cases",
                        fmt::format("Inputs as in summary.csv; lengths in {}, speeds in kn, angles in deg, times in s{}",
                                    display_units(r.display).length.name,
                                    r.cases.size() > kRows ? fmt::format("; the first {} of {} cases", kRows, r.cases.size()) : ""));
  line("</section>");
}

/// The failed and invalid cases with their messages, the first 50.
void failures_section(Page& line, const StudyResults& r, const Outcomes& n) {
  line("<section id=\"failed\"><h2>Failed and invalid cases</h2><ul>");
  std::size_t shown = 0;
  for (const auto& c : r.cases) {
    if (c.status == "ok") continue;
    if (++shown > 50) {
      line(fmt::format("<li>… and {} more (summary.csv)</li>", n.failed + n.invalid - 50));
      break;
    }
    line("<li class=\"warning\">" + esc(fmt::format("{} {}: {}: {}", c.index, c.name, c.status, c.message)) + "</li>");
  }
  line("</ul></section>");
}

/// The Monte-Carlo statistics of every measured parameter (the limits left out).
void statistics_section(Page& line, const StudyResults& r, const std::vector<MetricStatistics>& stats) {
  line("<section id=\"statistics\"><h2>Monte-Carlo statistics</h2>");
  std::vector<std::vector<std::string>> srows;
  for (const auto& st : stats) {
    if (st.n == 0 || ends_with(st.name, "_limit")) continue;
    const auto d = study_text::display_of(st.name, r.display);
    const bool pass = ends_with(st.name, "_pass");
    auto v = [&](double x) { return H::num(x * d.factor, 3); };
    srows.push_back({});
    if (!st.point.empty()) srows.back().push_back(st.point);
    const std::vector<std::string> cells{st.name, pass ? "share passing" : d.unit, H::num(st.nominal ? std::optional(*st.nominal * d.factor) : std::nullopt, 3),
                     v(st.mean), v(st.sd), v(st.p5), v(st.p50), v(st.p95), std::to_string(st.n)};
    srows.back().insert(srows.back().end(), cells.begin(), cells.end());
  }
  std::vector<std::string> shead;
  if (!stats.front().point.empty()) shead.push_back(H::th("point"));
  for (const char* h : {"parameter", "unit", "nominal", "mean", "sd", "p5", "p50", "p95", "n"}) shead.push_back(H::th(h));
  line.text += H::table(shead, srows, "", "Over the samples that measured each parameter (n); sd with n − 1; percentiles linear between order statistics");
  line("</section>");
}

/// The plots of each plot section, in the order of `sections`.
void plot_sections(Page& line, const std::vector<HtmlPlot>& plots, const std::vector<std::pair<std::string, std::string>>& sections) {
  for (const auto& [id, heading] : sections) {
    if (id != "inputs" && id != "overlays" && id != "histograms") continue;
    line("<section id=\"" + id + "\"><h2>" + esc(heading) + "</h2>");
    if (id == "inputs")
      line("<p class=\"note\">Each key measure against each input that takes two or more values; cases that share the "
           "other inputs are joined. Dashed: the IMO MSC.137(76) limit (docs/imo.md).</p>");
    std::vector<HtmlPlot> these;
    for (const auto& p : plots)
      if (group_of(p) == id) these.push_back(p);
    line.text += H::figures(these);
    line("</section>");
  }
}

}  // namespace

std::string study_html_report(const StudyResults& r, const std::vector<HtmlPlot>& plots) {
  Outcomes n;
  for (const auto& c : r.cases) {
    n.ok += c.status == "ok";
    n.failed += c.status == "failed";
    n.invalid += c.status == "invalid";
  }
  const auto stats = study_statistics(r);
  const auto sections = sections_of(plots, n, !stats.empty());
  Page line;
  head(line, r, n, sections);
  cases_section(line, r);
  if (n.failed + n.invalid) failures_section(line, r, n);
  if (!stats.empty()) statistics_section(line, r, stats);
  plot_sections(line, plots, sections);
  line("<footer>Written by shipman study (docs/study.md).</footer>");
  line("</body></html>");
  return line.text;
}

}  // namespace shipman
