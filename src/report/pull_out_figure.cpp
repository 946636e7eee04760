// The pull-out figure: yaw rate after the rudder's return, both sides (docs/plots.md).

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

Figure pull_out_figure(const std::vector<PullOutSeries>& series, const PlotSettings& settings) {
  if (series.empty()) throw std::invalid_argument("pull_out_figure: no series");
  Figure f;
  f.name = "pull_out";
  f.group = "pull_out";
  f.title = "Pull-out: yaw rate after the rudder returns to its initial angle";
  f.subtitle = subtitle_with(settings, "turn + to starboard; a stable ship settles to the same rate from both sides");
  f.x_label = "time after the rudder was returned t − t_release [s]";
  f.y_label = "yaw rate r [deg/s]   (starboard turn +)";
  state_convention(f, settings);
  f.legend = LegendPlace::TopRight;
  f.x_grid = {0};
  f.y_grid = {0};
  ValueRange xr, yr;
  std::size_t index = 0;
  for (const auto& s : series) {
    const int color = series_color(settings, index++);
    if (!usable(s.trajectory)) continue;
    const Trajectory& tr = s.trajectory;
    const double t0 = std::max(tr.front().t, s.t_release - 120), t1 = tr.back().t;
    PlotLine l;
    l.legend = s.name;
    l.series = true;
    l.color = color;
    l.width = 2.5;
    l.style = 1 + static_cast<int>((index - 1) / kSeriesColors) % 4;
    sample_densely(tr, t0, t1, [&](double t, const State& x) {
      l.x.push_back(t - s.t_release);
      l.y.push_back(deg(x.r));
    });
    xr.add(l.x);
    yr.add(l.y);
    const double r_end = l.y.back(), t_end = l.x.back();
    PlotText residual{t_end, r_end, fmt::format("residual {:.4f} deg/s", r_end), 1.0, color, 0.8};
    // Starboard turns (r > 0 before release) above their curve, port below.
    const double r_release = deg(tr.at(s.t_release).r);
    residual.dx = -0.6;
    residual.dy = r_release >= 0 ? 1.5 : -1.5;
    f.texts.push_back(residual);
    f.lines.push_back(std::move(l));
  }
  auto [x0, x1] = xr.padded(0.0);
  auto [y0, y1] = yr.padded(0.08);
  const double ymax = std::max(std::abs(y0), std::abs(y1));
  f.x_min = x0;
  f.x_max = x1;
  f.y_min = -ymax * 1.1;
  f.y_max = ymax * 1.3;  // room for the legend
  PlotText released{0, f.y_max, "rudder returned", 0, kAnnotationColor, 0.8};
  released.dx = 0.5;
  released.dy = -1.4;
  f.texts.push_back(released);
  f.aspect = 0.58;
  return f;
}

}  // namespace shipman
