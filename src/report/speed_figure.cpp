// The speed-loss figure: total speed against time (docs/plots.md).

#include "shipman/report/maneuver_figures.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

#include "report/figure_parts.hpp"
#include "report/value_range.hpp"
#include "shipman/core/units.hpp"

namespace shipman {
using namespace figure_parts;
using units::deg;

Figure speed_figure(const std::vector<TimeSeries>& series, const PlotSettings& settings, const std::string& what) {
  if (series.empty()) throw std::invalid_argument("speed_figure: no series");
  Figure f;
  f.name = "speed";
  f.group = "speed";
  f.title = "Speed loss: " + what;
  f.subtitle = settings.subtitle;
  state_convention(f, settings);
  f.x_label = "time after the first rudder order t [s]";
  f.y_label = "total speed U [kn]";
  f.legend = LegendPlace::TopRight;
  ValueRange xr, yr;
  std::size_t index = 0;
  for (const auto& s : series) {
    const int color = series_color(settings, index++);
    if (!usable(s.trajectory)) continue;
    PlotLine l;
    l.legend = s.name;
    l.series = true;
    l.color = color;
    l.width = 2.5;
    l.style = 1 + static_cast<int>((index - 1) / kSeriesColors) % 4;
    const Trajectory& tr = s.trajectory;
    sample_densely(tr, tr.front().t, tr.back().t, [&](double t, const State& x) {
      l.x.push_back(t);
      l.y.push_back(x.speed() / units::kKnot);
    });
    xr.add(l.x);
    yr.add(l.y);
    f.lines.push_back(std::move(l));
  }
  auto [x0, x1] = xr.padded(0.0);
  auto [y0, y1] = yr.padded(0.06);
  f.x_min = x0;
  f.x_max = x1;
  f.y_min = y0;
  // Room for the legend above the curves: one text line per entry.
  f.y_max = y1 + (y1 - y0) * (0.12 + 0.07 * static_cast<double>(std::min<std::size_t>(series.size(), 8)));
  f.aspect = 0.56;
  return f;
}

}  // namespace shipman
