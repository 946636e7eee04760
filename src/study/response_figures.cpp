// A study's measures against its inputs, with the IMO limits, and the Monte-Carlo
// histograms (src/study/study_figures.hpp; limits: docs/imo.md).

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <string_view>
#include <tuple>
#include <utility>

#include "report/value_range.hpp"
#include "study/study_figures.hpp"
#include "study_text.hpp"

namespace shipman::study_figures {
namespace {

using study_text::ends_with;

double to_display_of(const StudyResults& r, const std::string& metric) { return study_text::display_of(metric, r.display).factor; }

/// The IMO limit of a measure that has one (docs/imo.md), in the measure's display
/// units: every imo_*_value (from its imo_*_limit, which depends on L/V for the 10/10
/// zig-zag), the 35 deg turns' tactical diameter (5 L) and advance (4.5 L), and the 20/20
/// zig-zag's first overshoot (25 deg). Per case; empty when the measure has none.

std::optional<double> imo_limit(const StudyResults& r, const CaseResult& c, const std::string& metric, bool length_varied) {
  if (metric.rfind("imo_", 0) == 0 && ends_with(metric, "_value"))
    return metric_of(c, metric.substr(0, metric.size() - 6) + "_limit");
  // The crash stop's track reach: 15 L, or 20 L for a ship with the large-ship allowance.
  if (metric == "crash_stop_track_reach_L") return metric_of(c, "crash_stop_track_reach_limit_L");
  if (metric == "crash_stop_track_reach_m" && !length_varied)
    if (const auto l = metric_of(c, "crash_stop_track_reach_limit_L")) return *l * r.length * to_display_of(r, metric);
  const double to_display = study_text::display_of(metric, r.display).factor;
  const bool turn35 = metric.rfind("turn_+35_", 0) == 0 || metric.rfind("turn_-35_", 0) == 0;
  if (turn35 && !length_varied && ends_with(metric, "_tactical_diameter_m")) return 5 * r.length * to_display;
  if (turn35 && !length_varied && ends_with(metric, "_advance_90_m")) return 4.5 * r.length * to_display;
  if (metric.rfind("zigzag_20_20_", 0) == 0 && ends_with(metric, "_overshoot_1_deg")) return 25.0;
  return std::nullopt;
}

std::string imo_limit_legend(const std::string& metric, double limit, bool constant) {
  const bool reach = metric == "crash_stop_track_reach_L" || metric == "imo_stopping_ability_track_reach_value";
  if (reach && constant) return fmt::format("IMO limit {:g} L (5.5{})", limit, limit > 15 ? ", large ship" : "");
  if (reach || metric == "crash_stop_track_reach_m") return "IMO limit 15 L, 20 L large ship (5.5)";
  if (metric.rfind("imo_", 0) == 0) return "IMO MSC.137(76) limit";
  if (ends_with(metric, "_tactical_diameter_m")) return "IMO limit 5 L (MSC.137(76) 5.2.2)";
  if (ends_with(metric, "_advance_90_m")) return "IMO limit 4.5 L (MSC.137(76) 5.2.1)";
  return "IMO limit 25° (MSC.137(76) 5.4.3)";
}

/// The cases of a response figure that share the values of the other swept inputs: one
/// line (points), the IMO limit at each (limits), and Monte-Carlo samples around them.
struct Group {
  std::string label;
  std::optional<double> colour_value;
  std::vector<std::pair<double, double>> points;   // x, y
  std::vector<std::pair<double, double>> limits;   // x, limit
  std::vector<std::pair<double, double>> samples;  // Monte-Carlo around the points: x, y
};

/// What a response figure draws: the groups, the other swept inputs (one colours the
/// groups), the nominal case of a Monte-Carlo, and how many points there are.
struct Response {
  std::vector<Group> groups;
  std::vector<const SweptInput*> others;
  std::optional<std::pair<double, double>> nominal;
  std::size_t points = 0;
};

Response response_of(const StudyResults& r, const std::vector<SweptInput>& swept, std::size_t axis,
                     const std::string& metric, bool length_varied) {
  const SweptInput& X = swept[axis];
  const study_text::Display shown = study_text::display_of(metric, r.display);
  const bool mc = r.kind == "monte_carlo";  // alone; around cases or a grid: `around`
  const bool around = monte_carlo(r.kind) && !mc;
  Response out;
  if (!mc)
    for (std::size_t k = 0; k < swept.size(); ++k)
      if (k != axis) out.others.push_back(&swept[k]);
  for (std::size_t i = 0; i < r.cases.size(); ++i) {
    const CaseResult& c = r.cases[i];
    const auto x = X.values[i];
    if (!x) continue;
    const auto y = metric_of(c, metric);
    const auto limit = imo_limit(r, c, metric, length_varied);
    if (!y && !limit) continue;
    std::string label;
    for (const SweptInput* o : out.others) {
      if (!label.empty()) label += ", ";
      label += o->values[i] ? o->value_text(*o->values[i]) : o->short_name() + " as in the base file";
    }
    auto g = std::find_if(out.groups.begin(), out.groups.end(), [&](const Group& q) { return q.label == label; });
    if (g == out.groups.end()) {
      out.groups.push_back({label, out.others.size() == 1 ? out.others[0]->values[i] : std::nullopt, {}, {}, {}});
      g = out.groups.end() - 1;
    }
    if (y && around && c.role == CaseRole::Sample) {
      g->samples.emplace_back(*x, *y * shown.factor);
    } else if (y) {
      g->points.emplace_back(*x, *y * shown.factor);
      ++out.points;
      if (c.role == CaseRole::Nominal && mc) out.nominal = std::make_pair(*x, *y * shown.factor);
    }
    if (limit) g->limits.emplace_back(*x, *limit);
  }
  return out;
}

/// The colour of group `k`: by the other input's value, one colour for a Monte-Carlo,
/// else the series' colours.
int group_colour(const Response& s, std::size_t k, bool mc) {
  const Group& g = s.groups[k];
  if (s.others.size() == 1 && g.colour_value) return scale_color(s.others[0]->t(*g.colour_value));
  return mc ? series_color(0) : series_color(k);
}

/// Each group's samples (dots) and its line of points.
void add_groups(Figure& f, Response& s, bool mc, bool bar, ValueRange& ys) {
  for (std::size_t k = 0; k < s.groups.size(); ++k) {
    Group& g = s.groups[k];
    std::sort(g.points.begin(), g.points.end());
    std::sort(g.limits.begin(), g.limits.end());
    const int colour = group_colour(s, k, mc);
    PlotLine l;
    l.color = colour;
    l.series = true;
    l.symbol = "●";
    l.symbol_scale = mc ? 0.35 : 0.7;
    l.draw_line = !mc;
    l.width = 1.6;
    l.legend = mc ? "samples" : bar ? "" : g.label;
    for (const auto& [x, y] : g.points) {
      l.x.push_back(x);
      l.y.push_back(y);
      ys.add(y);
    }
    if (!g.samples.empty()) {
      PlotLine dots;
      dots.color = colour;
      dots.series = true;
      dots.symbol = "●";
      dots.symbol_scale = 0.3;
      dots.draw_line = false;
      if (k == 0) dots.legend = "samples (line: the nominal cases)";
      for (const auto& [x, y] : g.samples) {
        dots.x.push_back(x);
        dots.y.push_back(y);
        ys.add(y);
      }
      f.lines.push_back(std::move(dots));
    }
    if (!l.x.empty()) f.lines.push_back(std::move(l));
  }
}

/// The IMO limit, dashed: one line when it is the same for every case, else one per group.
void add_limits(Figure& f, const Response& s, const SweptInput& X, const std::string& metric, ValueRange& ys) {
  std::vector<std::pair<double, double>> limits;
  bool constant = true;
  for (const auto& g : s.groups)
    for (const auto& p : g.limits) {
      if (!limits.empty() && std::abs(p.second - limits.front().second) > 1e-9 * std::abs(limits.front().second)) constant = false;
      limits.push_back(p);
    }
  if (limits.empty()) return;
  bool first = true;
  auto limit_line = [&](std::vector<double> lx, std::vector<double> ly, int colour) {
    PlotLine l;
    l.x = std::move(lx);
    l.y = std::move(ly);
    l.color = colour;
    l.style = 2;
    l.width = 2.2;
    l.series = true;
    if (first) l.legend = imo_limit_legend(metric, limits.front().second, constant);
    first = false;
    for (double y : l.y) ys.add(y);
    f.lines.push_back(std::move(l));
  };
  if (constant) {
    limit_line({X.lo, X.hi}, {limits.front().second, limits.front().second}, series_color(1));
    return;
  }
  const bool by_value = s.others.size() == 1;
  for (const Group& g : s.groups) {
    std::vector<double> lx, ly;
    for (const auto& [x, y] : g.limits) lx.push_back(x), ly.push_back(y);
    limit_line(lx, ly, by_value && g.colour_value ? scale_color(s.others[0]->t(*g.colour_value)) : series_color(1));
  }
}

}  // namespace

/// The cases that share the values of the other swept inputs form one line, coloured by
/// the other input when there is one (a colour bar when there are many lines), else each
/// in its colour; Monte-Carlo samples are a scatter with the nominal case marked. The IMO
/// limit is drawn dashed where the measure has one.
std::optional<Figure> response_figure(const StudyResults& r, const std::vector<SweptInput>& swept, std::size_t axis,
                                      const std::string& metric, bool length_varied) {
  const SweptInput& X = swept[axis];
  const bool mc = r.kind == "monte_carlo";
  Response s = response_of(r, swept, axis, metric, length_varied);
  if (s.points < 2) return std::nullopt;
  Figure f;
  f.name = "input_" + study_text::file_safe(X.column.key, 80) + "__" + study_text::file_safe(metric, 80);
  f.group = "inputs";
  f.title = fmt::format("{} against {}", metric, X.column.key);
  f.subtitle = r.title;
  f.x_label = X.label();
  f.y_label = metric_label(metric, r.display);
  ValueRange ys;
  const bool bar = s.others.size() == 1 && s.groups.size() > 10;
  add_groups(f, s, mc, bar, ys);
  add_limits(f, s, X, metric, ys);
  if (s.nominal) {
    PlotLine n;
    n.x = {s.nominal->first};
    n.y = {s.nominal->second};
    n.draw_line = false;
    n.symbol = "◆";
    n.symbol_scale = 1.3;
    n.color = series_color(1);
    n.legend = "nominal";
    f.lines.push_back(std::move(n));
  }
  const double dx = X.hi - X.lo;
  f.x_min = X.lo - 0.05 * dx;
  f.x_max = X.hi + 0.05 * dx;
  std::tie(f.y_min, f.y_max) = ys.padded(0.08);
  f.legend = LegendPlace::Right;
  if (bar) f.color_bar = ColorBar{s.others[0]->label(), s.others[0]->lo, s.others[0]->hi};
  return f;
}

std::optional<Figure> histogram_figure(const StudyResults& r, const std::string& metric) {
  std::vector<double> v;
  std::optional<double> nominal;
  for (const auto& c : r.cases)
    for (const auto& [name, x] : c.metrics)
      if (name == metric && x) {
        if (c.role == CaseRole::Sample) v.push_back(*x);
        if (c.role == CaseRole::Nominal) nominal = *x;
      }
  if (v.size() < 2) return std::nullopt;
  // As the summary shows it (study_text.hpp; units from shipman/model/ship.hpp).
  const study_text::Display shown = study_text::display_of(metric, r.display);
  const double factor = shown.factor;
  for (double& x : v) x *= factor;
  std::sort(v.begin(), v.end());
  const double lo = v.front(), hi = v.back();
  const std::size_t bins = std::clamp<std::size_t>(static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(v.size())))), 5, 40);
  const double width = hi > lo ? (hi - lo) / static_cast<double>(bins) : 1.0;
  std::vector<int> count(bins, 0);
  for (double x : v) ++count[std::min(bins - 1, static_cast<std::size_t>((x - lo) / width))];
  Figure f;
  f.name = "histogram_" + metric;
  f.group = "histogram";
  f.title = fmt::format("Monte-Carlo: {} over {} samples (nominal, 5 and 95 % marked)", metric, v.size());
  f.subtitle = r.title;
  f.x_label = metric_label(metric, r.display);  // the name without its SI suffix, the unit as displayed
  f.y_label = "samples";
  f.x_min = lo - width;
  f.x_max = hi + width;
  f.y_min = 0;
  f.y_max = *std::max_element(count.begin(), count.end()) * 1.15;
  for (std::size_t b = 0; b < bins; ++b) {
    if (!count[b]) continue;
    const double x0 = lo + width * static_cast<double>(b), x1 = x0 + width;
    PlotLine bar;
    bar.x = {x0, x1, x1, x0, x0};
    bar.y = {0, 0, static_cast<double>(count[b]), static_cast<double>(count[b]), 0};
    bar.color = 1;
    bar.width = 0.8;
    bar.fill = series_color(0);
    if (b == 0) {
      bar.legend = "samples";
      bar.series = true;
    }
    f.lines.push_back(std::move(bar));
  }
  auto vertical = [&](double x, int style, int color, const std::string& legend) {
    PlotLine l;
    l.x = {x, x};
    l.y = {0, f.y_max};
    l.style = style;
    l.color = color;
    l.legend = legend;
    f.lines.push_back(std::move(l));
  };
  vertical(percentile(v, 0.05), 2, series_color(1), "5 % and 95 %");
  vertical(percentile(v, 0.95), 2, series_color(1), "");
  if (nominal) vertical(*nominal * factor, 1, series_color(2), "nominal");
  return f;
}

}  // namespace shipman::study_figures
