// The spiral figure: steady yaw rate or L/R against rudder, both sweeps and the reverse spiral (docs/plots.md).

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

Figure spiral_figure(const std::vector<SpiralSeries>& series, const PlotSettings& settings, SpiralQuantity quantity,
                     const std::vector<ReverseSpiralSeries>& reverse) {
  if (series.empty() && reverse.empty()) throw std::invalid_argument("spiral_figure: no series");
  const bool lr = quantity == SpiralQuantity::LengthOverRadius;
  if (lr && !(settings.length > 0)) throw std::invalid_argument("spiral_figure: PlotSettings::length must be > 0 for L/R");
  Figure f;
  f.name = lr ? "spiral_l_over_r" : "spiral";
  f.group = "spiral";
  f.title = lr ? "Spiral: non-dimensional rate of turn L/R against rudder angle"
               : "Spiral: steady yaw rate against rudder angle";
  f.subtitle = subtitle_with(settings, rudder_positive(settings) + ", turn + to starboard");
  f.x_label = "rudder angle δ [deg]   " + rudder_axis_sides(settings);
  state_convention(f, settings);
  const double sign = rudder_sign(settings);
  f.y_label = lr ? "L/R = L·r/U [–]   (starboard turn +)" : "steady yaw rate r [deg/s]   (starboard turn +)";
  // One ship's legend fits in the empty upper-right quadrant; an overlay's long legend
  // would cover the loops of the unstable forms near the origin: below the chart.
  // (Starboard-positive, the mirrored curve leaves the upper left empty.)
  f.legend = series.size() != 1 ? LegendPlace::Below
             : settings.convention == PlotConvention::StarboardPositive ? LegendPlace::TopLeft
                                                                         : LegendPlace::TopRight;
  f.x_grid = {0};
  f.y_grid = {0};
  ValueRange xr, yr;
  const bool single = series.size() == 1;
  PlotLine unsteady = marker("", NAN, NAN, kRing, 1, 2.0);
  std::size_t index = 0;
  for (const auto& s : series) {
    const std::size_t i = index++;
    if (s.points.empty()) continue;
    auto value = [&](const SpiralPoint& p) {
      if (!lr) return deg(p.steady_yaw_rate);
      return p.speed > 0 ? settings.length * p.steady_yaw_rate / p.speed : 0.0;
    };
    // Split into sweeps where the stepping direction changes; the turning point belongs
    // to both so the curve stays connected in the order executed.
    std::vector<std::vector<std::size_t>> sweeps{{0}};
    std::vector<int> directions{0};
    for (std::size_t k = 1; k < s.points.size(); ++k) {
      const double d = s.points[k].rudder - s.points[k - 1].rudder;
      const int dir = d < 0 ? -1 : d > 0 ? 1 : directions.back();
      if (directions.back() != 0 && dir != directions.back()) {
        sweeps.push_back({k - 1});
        directions.push_back(dir);
      }
      directions.back() = dir;
      sweeps.back().push_back(k);
    }
    for (std::size_t w = 0; w < sweeps.size(); ++w) {
      const bool down = directions[w] <= 0;
      PlotLine line;
      line.series = true;
      line.color = single ? series_color(down ? 0 : 1) : series_color(settings, i);
      // Large open down-triangles under small filled up-triangles: where the sweeps
      // coincide (a stable ship) both stay visible.
      line.style = down ? 1 : 2;
      line.width = down ? 2.4 : 1.6;
      line.symbol = down ? kOpenDown : kUp;
      line.symbol_scale = down ? 1.5 : 0.75;
      line.symbol_dy = down ? -0.2 : 0.03;  // the glyphs' centroids on the point
      // "down" is in the internal sign (port +): the sweep from port.
      const std::string dir_name = sign > 0 ? (down ? "rudder stepped down (from port)" : "rudder stepped up (from starboard)")
                                            : (down ? "rudder stepped up (from port)" : "rudder stepped down (from starboard)");
      const bool first_of_kind =
          std::find(directions.begin(), directions.begin() + static_cast<long>(w), directions[w]) ==
          directions.begin() + static_cast<long>(w);
      if (first_of_kind) line.legend = single ? dir_name : s.name + ": " + dir_name;
      for (std::size_t k : sweeps[w]) {
        line.x.push_back(sign * deg(s.points[k].rudder));
        line.y.push_back(value(s.points[k]));
      }
      xr.add(line.x);
      yr.add(line.y);
      f.lines.push_back(std::move(line));
    }
    for (const auto& p : s.points)
      if (!p.steady) {
        unsteady.x.push_back(sign * deg(p.rudder));
        unsteady.y.push_back(value(p));
      }
  }
  std::size_t rindex = 0;
  for (const auto& s : reverse) {
    const std::size_t i = rindex++;
    if (s.points.empty()) continue;
    PlotLine line;
    line.series = true;
    line.color = series_color((single || series.empty() ? 2 : series.size()) + i);
    line.style = 3;
    line.width = 1.6;
    line.symbol = kDiamond;
    line.symbol_scale = 1.0;
    line.legend = s.name;
    for (const ReversePoint& p : s.points) {
      const double y = !lr ? deg(p.mean_yaw_rate) : p.speed > 0 ? settings.length * p.mean_yaw_rate / p.speed : 0.0;
      line.x.push_back(sign * deg(p.mean_rudder));
      line.y.push_back(y);
      if (!p.steady || p.rudder_limited) {
        unsteady.x.push_back(line.x.back());
        unsteady.y.push_back(y);
      }
    }
    xr.add(line.x);
    yr.add(line.y);
    f.lines.push_back(std::move(line));
  }
  if (!unsteady.x.empty()) {
    unsteady.legend = "not steady at the end of the step";
    f.lines.push_back(std::move(unsteady));
  }
  auto [x0, x1] = xr.padded(0.05);
  auto [y0, y1] = yr.padded(0.08);
  f.x_min = x0;
  f.x_max = x1;
  f.y_min = y0;
  f.y_max = y1;
  // A legend below takes page height: give it its own, so the chart keeps its shape.
  std::size_t legend_lines = 0;
  for (const PlotLine& l : f.lines) legend_lines += !l.legend.empty();
  f.aspect = f.legend == LegendPlace::Below ? 0.68 + 0.035 * static_cast<double>(legend_lines) : 0.68;
  return f;
}

}  // namespace shipman
