// Plots of a study: overlays of the cases' maneuvers (shipman/report/maneuver_figures.hpp
// builds the figures) and histograms of Monte-Carlo parameters. Plotting is optional: any
// failure is returned as a message, never thrown.

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>

#include "shipman/core/errors.hpp"
#include "shipman/core/units.hpp"
#include "shipman/report/plots.hpp"
#include "shipman/study/study_plots.hpp"
#include "study_text.hpp"

namespace shipman {
namespace {

std::string tag(double rad) {
  const double d = std::round(units::deg(rad) * 1e6) / 1e6;
  return fmt::format("{}{:g}", d > 0 ? "+" : "", d);
}

bool ends_with(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// Histogram of one metric over the samples, with the nominal value and the 5 and 95 %
/// percentiles marked.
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
  const std::string& unit = shown.unit;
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
  // The name without its SI suffix, the unit as displayed.
  std::string bare = metric;
  for (const char* suffix : {"_m", "_deg_s", "_deg", "_kn", "_rpm", "_s"})
    if (ends_with(bare, suffix)) {
      bare.resize(bare.size() - std::string_view(suffix).size());
      break;
    }
  f.x_label = unit.empty() ? metric : fmt::format("{} [{}]", bare, unit);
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

/// Revolutions against speed on each case's plant curve (the X fit's rows): Figure 5.
std::optional<Figure> rpm_figure(const std::vector<const CaseResult*>& cases, const PlotSettings& settings) {
  Figure f;
  f.name = "rpm_speed";
  f.group = "propulsion";
  f.title = "Propeller revolutions against ship speed (power-plant law)";
  f.subtitle = settings.subtitle;
  f.x_label = "ship speed u [kn]";
  f.y_label = "revolutions n [rpm]";
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  std::size_t k = 0;
  for (const CaseResult* c : cases) {
    const auto& fit = c->prediction->xfit;
    if (!fit) continue;
    PlotLine l;
    l.legend = c->name;
    l.series = true;
    l.color = series_color(k++);
    l.symbol = "●";
    l.symbol_scale = 0.6;
    for (const auto& row : fit->rows) {
      l.x.push_back(row.speed / units::kKnot);
      l.y.push_back(row.revolutions / units::kRpm);
    }
    for (double x : l.x) xmin = std::min(xmin, x), xmax = std::max(xmax, x);
    for (double y : l.y) ymin = std::min(ymin, y), ymax = std::max(ymax, y);
    f.lines.push_back(std::move(l));
  }
  if (f.lines.empty()) return std::nullopt;
  const double dy = std::max(1.0, ymax - ymin);
  f.x_min = std::floor(xmin);
  f.x_max = std::ceil(xmax);
  f.y_min = std::floor(ymin - 0.1 * dy);
  f.y_max = std::ceil(ymax + 0.1 * dy);
  f.legend = LegendPlace::BottomRight;
  return f;
}

std::vector<Figure> overlay_figures(const StudyResults& r) {
  std::vector<const CaseResult*> cases;
  for (const auto& c : r.cases)
    if (c.prediction) cases.push_back(&c);
  std::vector<Figure> out;
  if (cases.empty()) return out;
  PlotSettings settings = plot_settings(*cases.front()->prediction);
  settings.subtitle = r.title;
  auto keep = [&](std::optional<Figure> f, const std::string& name) {
    if (!f) return;
    f->name = name;
    out.push_back(std::move(*f));
  };
  // Turning circles, by rudder angle.
  std::vector<double> angles;
  for (const CaseResult* c : cases)
    for (const auto& t : c->prediction->turning_circles)
      if (std::find(angles.begin(), angles.end(), t.run.command) == angles.end()) angles.push_back(t.run.command);
  for (double a : angles) {
    std::vector<TurningSeries> tracks;
    std::vector<TimeSeries> speed;
    for (const CaseResult* c : cases)
      for (const auto& t : c->prediction->turning_circles)
        if (t.run.command == a) {
          tracks.push_back({c->name, t.run.trajectory, t.parameters});
          speed.push_back({c->name, t.run.trajectory});
          break;
        }
    keep(turning_circle_figure(tracks, settings), "turning_" + tag(a));
    keep(speed_figure(speed, settings, fmt::format("{:g} deg turning circle", std::abs(units::deg(a)))), "speed_turning_" + tag(a));
  }
  // Zig-zags, by position in the spec.
  std::size_t zigzags = 0;
  for (const CaseResult* c : cases) zigzags = std::max(zigzags, c->prediction->zigzags.size());
  for (std::size_t k = 0; k < zigzags; ++k) {
    std::vector<ZigzagSeries> series;
    std::vector<TimeSeries> speed;
    std::string name;
    for (const CaseResult* c : cases) {
      if (k >= c->prediction->zigzags.size()) continue;
      const auto& z = c->prediction->zigzags[k];
      if (name.empty())
        name = fmt::format("{:g}_{:g}_{}", std::round(units::deg(z.run.spec.rudder) * 1e6) / 1e6,
                           std::round(units::deg(z.run.spec.heading) * 1e6) / 1e6, z.run.spec.first_side < 0 ? "starboard" : "port");
      ZigzagSeries s{c->name, z.run.trajectory, z.run.spec.heading, z.run.execute_times, std::nullopt};
      if (z.run.result.ok()) s.measures = z.measures;
      series.push_back(std::move(s));
      speed.push_back({c->name, z.run.trajectory});
    }
    keep(zigzag_figure(series, settings), "zigzag_" + name);
    keep(speed_figure(speed, settings, "zig-zag " + name), "speed_zigzag_" + name);
  }
  // Spirals: r and L/R against rudder.
  std::vector<SpiralSeries> spirals;
  for (const CaseResult* c : cases)
    if (c->prediction->spiral) spirals.push_back({c->name, c->prediction->spiral->points});
  if (!spirals.empty()) {
    keep(spiral_figure(spirals, settings, SpiralQuantity::YawRate), "spiral_r");
    keep(spiral_figure(spirals, settings, SpiralQuantity::LengthOverRadius), "spiral_LR");
  }
  keep(rpm_figure(cases, settings), "rpm_speed");
  return out;
}

std::vector<std::string> default_histograms(const StudyResults& r) {
  std::vector<std::string> names;
  std::vector<std::string> all;
  for (const auto& c : r.cases)
    for (const auto& [n, v] : c.metrics)
      if (std::find(all.begin(), all.end(), n) == all.end()) all.push_back(n);
  auto first = [&](std::string_view prefix, std::string_view suffix) {
    for (const auto& n : all)
      if (n.rfind(prefix, 0) == 0 && ends_with(n, suffix)) {
        names.push_back(n);
        return;
      }
  };
  first("turn_+35", "_tactical_diameter_m");
  if (names.empty()) first("turn_", "_tactical_diameter_m");
  first("turn_+35", "_advance_90_m");
  first("zigzag_20_20", "_overshoot_1_deg");
  if (names.size() < 3) first("zigzag_", "_overshoot_1_deg");
  first("zigzag_20_20", "_overshoot_2_deg");
  return names;
}

}  // namespace

StudyPlots write_study_plots(const StudyResults& r, const std::filesystem::path& dir, const std::vector<std::string>& formats) {
  StudyPlots out;
  std::vector<PlotFormat> fmts;
  for (const auto& f : formats) {
    if (f == "svg") fmts.push_back(PlotFormat::Svg);
    else if (f == "png") fmts.push_back(PlotFormat::Png);
    else if (f == "pdf") fmts.push_back(PlotFormat::Pdf);
  }
  if (fmts.empty()) return out;
  std::vector<Figure> figures;
  try {
    figures = overlay_figures(r);
    if (r.kind == "monte_carlo") {
      for (const auto& m : r.histograms.empty() ? default_histograms(r) : r.histograms) {
        if (auto f = histogram_figure(r, m)) figures.push_back(std::move(*f));
        else out.problem += fmt::format("{}no histogram of \"{}\": not a parameter measured by two samples or more",
                                        out.problem.empty() ? "" : "; ", m);
      }
    }
  } catch (const std::exception& e) {
    out.problem = std::string("plots not drawn: ") + e.what();
    return out;
  }
  if (figures.empty()) return out;
  try {
    check_plot_drivers(fmts);
    std::error_code ec;
    std::filesystem::create_directories(dir / "plots", ec);
    if (ec) throw OutputError(fmt::format("cannot create {}: {}", (dir / "plots").string(), ec.message()));
    for (const Figure& f : figures) write_figure(f, dir / "plots", fmts, out.written);
  } catch (const std::exception& e) {
    out.problem += std::string(out.problem.empty() ? "" : "; ") +
                   "plots not written (the study's other outputs are complete): " + e.what();
  }
  return out;
}

}  // namespace shipman
