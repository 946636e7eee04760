// Overlays of a study's cases: their turning circles, zig-zags, spirals, speeds and
// revolutions on common axes (src/study/study_figures.hpp; the figures are
// shipman/report/maneuver_figures.hpp's), coloured by the first swept input.

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <utility>

#include "shipman/core/units.hpp"
#include "shipman/report/plots.hpp"
#include "study/study_figures.hpp"

namespace shipman::study_figures {
namespace {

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
    l.color = series_color(settings, k++);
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

/// How the overlays colour their cases: by the value of the first swept input (a
/// colour scale), else each case in its own colour.
struct CaseColours {
  const SweptInput* by = nullptr;
  std::map<const CaseResult*, int> colour;
  std::map<const CaseResult*, std::size_t> order;
};

/// Settings whose series colours are those of `shown`, in that order.
PlotSettings coloured(const PlotSettings& base, const CaseColours& cc, const std::vector<const CaseResult*>& shown) {
  PlotSettings s = base;
  s.series_colors.clear();
  for (const CaseResult* c : shown) s.series_colors.push_back(cc.colour.at(c));
  return s;
}

/// An overlay made readable at many cases: the legend outside the axes; with more than
/// kNamedOverlay cases coloured by an input, the per-case entries give way to a colour bar
/// and one black entry per kind of line ("heading ψ", "rudder δ").
constexpr std::size_t kNamedOverlay = 8;
void readable(Figure& f, const CaseColours& cc, const std::vector<const CaseResult*>& shown) {
  f.legend = LegendPlace::Right;
  f.aspect = std::max(f.equal_scales ? f.aspect : 0.0, 0.62);
  if (!cc.by || shown.size() <= kNamedOverlay) return;
  std::vector<PlotLine> keys;
  for (PlotLine& l : f.lines) {
    if (l.legend.empty()) continue;
    for (const CaseResult* c : shown) {
      if (l.legend == c->name) {
        l.legend.clear();
      } else if (l.legend.rfind(c->name + ": ", 0) == 0) {
        const std::string kind = l.legend.substr(c->name.size() + 2);
        l.legend.clear();
        if (std::none_of(keys.begin(), keys.end(), [&](const PlotLine& k) { return k.legend == kind; })) {
          PlotLine k;
          k.legend = kind;
          k.color = 1;
          k.style = l.style;
          k.width = l.width;
          k.draw_line = l.draw_line;
          k.symbol = l.symbol;
          k.symbol_scale = l.symbol_scale;
          keys.push_back(std::move(k));
        }
      }
      if (l.legend.empty()) break;
    }
  }
  for (PlotLine& k : keys) f.lines.push_back(std::move(k));
  // Labels in the cases' colours (the zig-zags' overshoots) would pile up: drop them.
  const auto per_case = std::count_if(f.texts.begin(), f.texts.end(), [](const PlotText& t) { return t.color >= kScaleColor0; });
  if (per_case > static_cast<std::ptrdiff_t>(kNamedOverlay))
    f.texts.erase(std::remove_if(f.texts.begin(), f.texts.end(), [](const PlotText& t) { return t.color >= kScaleColor0; }),
                  f.texts.end());
  f.color_bar = ColorBar{cc.by->label(), cc.by->lo, cc.by->hi};
}

/// The overlays being made: the cases with a kept prediction, their colours, and the
/// figures so far.
class Overlays {
 public:
  Overlays(const StudyResults& r, const std::vector<SweptInput>& swept, std::vector<const CaseResult*> cases)
      : cases_(std::move(cases)) {
    for (const SweptInput& s : swept) {
      bool all = true;
      for (const CaseResult* c : cases_) all = all && s.values[static_cast<std::size_t>(c - r.cases.data())];
      if (all) {
        cc_.by = &s;
        break;
      }
    }
    for (std::size_t k = 0; k < cases_.size(); ++k) {
      const auto v = cc_.by ? cc_.by->values[static_cast<std::size_t>(cases_[k] - r.cases.data())] : std::nullopt;
      cc_.colour[cases_[k]] = v ? scale_color(cc_.by->t(*v)) : series_color(k);
    }
    base_ = plot_settings(*cases_.front()->prediction);
    base_.subtitle = r.title;
  }

  /// Turning circles and their speed, one figure each per rudder angle.
  void turning_circles() {
    std::vector<double> angles;
    for (const CaseResult* c : cases_)
      for (const auto& t : c->prediction->turning_circles)
        if (std::find(angles.begin(), angles.end(), t.run.command) == angles.end()) angles.push_back(t.run.command);
    for (double a : angles) {
      std::vector<TurningSeries> tracks;
      std::vector<TimeSeries> speed;
      std::vector<const CaseResult*> shown;
      for (const CaseResult* c : cases_)
        for (const auto& t : c->prediction->turning_circles)
          if (t.run.command == a) {
            tracks.push_back({c->name, t.run.trajectory, t.parameters});
            speed.push_back({c->name, t.run.trajectory});
            shown.push_back(c);
            break;
          }
      const PlotSettings settings = coloured(base_, cc_, shown);
      keep(turning_circle_figure(tracks, settings), "turning_" + tag(a), shown);
      keep(speed_figure(speed, settings, fmt::format("{:g} deg turning circle", std::abs(units::deg(a)))),
           "speed_turning_" + tag(a), shown);
    }
  }

  /// Zig-zags and their speed, one figure each per position in the spec.
  void zigzags() {
    std::size_t zigzags = 0;
    for (const CaseResult* c : cases_) zigzags = std::max(zigzags, c->prediction->zigzags.size());
    for (std::size_t k = 0; k < zigzags; ++k) {
      std::vector<ZigzagSeries> series;
      std::vector<TimeSeries> speed;
      std::string name;
      std::vector<const CaseResult*> shown;
      for (const CaseResult* c : cases_) {
        if (k >= c->prediction->zigzags.size()) continue;
        shown.push_back(c);
        const auto& z = c->prediction->zigzags[k];
        if (name.empty())
          name = fmt::format("{:g}_{:g}_{}", std::round(units::deg(z.run.spec.rudder) * 1e6) / 1e6,
                             std::round(units::deg(z.run.spec.heading) * 1e6) / 1e6,
                             z.run.spec.first_side < 0 ? "starboard" : "port");
        ZigzagSeries s{c->name, z.run.trajectory, z.run.spec.heading, z.run.execute_times, std::nullopt};
        if (z.run.result.ok()) s.measures = z.measures;
        series.push_back(std::move(s));
        speed.push_back({c->name, z.run.trajectory});
      }
      const PlotSettings settings = coloured(base_, cc_, shown);
      keep(zigzag_figure(series, settings), "zigzag_" + name, shown);
      keep(speed_figure(speed, settings, "zig-zag " + name), "speed_zigzag_" + name, shown);
    }
  }

  /// Spirals (r and L/R against rudder), then revolutions against speed.
  void spirals_and_rpm() {
    std::vector<SpiralSeries> spirals;
    std::vector<const CaseResult*> shown;
    for (const CaseResult* c : cases_)
      if (c->prediction->spiral) {
        spirals.push_back({c->name, c->prediction->spiral->points});
        shown.push_back(c);
      }
    if (!spirals.empty()) {
      const PlotSettings settings = coloured(base_, cc_, shown);
      keep(spiral_figure(spirals, settings, SpiralQuantity::YawRate), "spiral_r", shown);
      keep(spiral_figure(spirals, settings, SpiralQuantity::LengthOverRadius), "spiral_LR", shown);
    }
    shown.clear();
    for (const CaseResult* c : cases_)
      if (c->prediction->xfit) shown.push_back(c);
    keep(rpm_figure(shown, coloured(base_, cc_, shown)), "rpm_speed", shown);
  }

  std::vector<Figure> figures() && { return std::move(out_); }

 private:
  void keep(std::optional<Figure> f, const std::string& name, const std::vector<const CaseResult*>& shown) {
    if (!f) return;
    f->name = name;
    readable(*f, cc_, shown);
    out_.push_back(std::move(*f));
  }

  std::vector<const CaseResult*> cases_;
  CaseColours cc_;
  PlotSettings base_;
  std::vector<Figure> out_;
};

}  // namespace

std::vector<Figure> overlay_figures(const StudyResults& r, const std::vector<SweptInput>& swept) {
  std::vector<const CaseResult*> cases;
  for (const auto& c : r.cases)
    if (c.prediction) cases.push_back(&c);
  if (cases.empty()) return {};
  Overlays overlays(r, swept, std::move(cases));
  overlays.turning_circles();
  overlays.zigzags();
  overlays.spirals_and_rpm();
  return std::move(overlays).figures();
}

}  // namespace shipman::study_figures
