// The zig-zag figure: heading and rudder against time, executes and overshoots (docs/plots.md).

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

Figure zigzag_figure(const std::vector<ZigzagSeries>& series, const PlotSettings& settings) {
  if (series.empty()) throw std::invalid_argument("zigzag_figure: no series");
  Figure f;
  f.name = "zigzag";
  f.group = "zigzag";
  f.title = "Zig-zag: heading ψ and rudder angle δ";
  f.subtitle = subtitle_with(settings, "heading + to starboard, " + rudder_positive(settings));
  state_convention(f, settings);
  f.x_label = "time after the first rudder order t [s]";
  f.y_label = "heading ψ (solid), rudder angle δ (dashed) [deg]";
  f.legend = LegendPlace::Below;
  ValueRange xr, yr;
  std::vector<double> refs;
  bool any_overshoot = false, any_execute = false;
  std::size_t index = 0;
  const bool single = series.size() == 1;
  for (const auto& s : series) {
    const std::size_t i = index++;
    if (!usable(s.trajectory)) continue;
    PlotLine psi, rud;
    psi.legend = single ? "heading ψ" : s.name + ": heading ψ";
    rud.legend = single ? "rudder angle δ" : s.name + ": rudder δ";
    psi.series = rud.series = true;
    // One run: heading and rudder in two colours; several: one colour per run.
    psi.color = single ? series_color(0) : series_color(settings, i);
    rud.color = single ? series_color(1) : series_color(settings, i);
    psi.width = 2.6;
    rud.width = 1.8;
    rud.style = 2;
    const Trajectory& tr = s.trajectory;
    sample_densely(tr, tr.front().t, tr.back().t, [&](double t, const State& x) {
      psi.x.push_back(t);
      psi.y.push_back(deg(x.psi));
    });
    // The rudder moves linearly between samples: draw it at the samples themselves.
    for (const Sample& smp : tr.samples()) {
      rud.x.push_back(smp.t);
      rud.y.push_back(rudder_sign(settings) * deg(smp.rudder));
    }
    xr.add(psi.x);
    yr.add(psi.y);
    yr.add(rud.y);
    f.lines.push_back(std::move(psi));
    f.lines.push_back(std::move(rud));
    if (s.heading > 0) {
      refs.push_back(deg(s.heading));
      refs.push_back(-deg(s.heading));
    }
    PlotLine ex = marker("", NAN, NAN, kRing, single ? series_color(0) : series_color(settings, i), 1.2);
    for (double t : s.execute_times) {
      if (t < tr.front().t || t > tr.back().t) continue;
      ex.x.push_back(t);
      ex.y.push_back(deg(tr.at(t).psi));
    }
    if (!ex.x.empty()) {
      any_execute = true;
      f.lines.push_back(std::move(ex));
    }
    if (s.measures) {
      PlotLine m = marker("", NAN, NAN, kDiamond, single ? series_color(0) : series_color(settings, i), 1.1);
      m.series = true;
      m.legend = single ? "" : s.name + ": overshoots";
      const auto& ms = *s.measures;
      for (std::size_t k = 0; k < ms.overshoots.size() && k < ms.overshoot_times.size(); ++k) {
        const double t = ms.overshoot_times[k];
        const double h = deg(tr.at(t).psi);
        m.x.push_back(t);
        m.y.push_back(h);
        PlotText label{t, h, fmt::format("{:.1f}°", deg(ms.overshoots[k])), 0.5, m.color, 0.8};
        label.dy = h >= 0 ? 1.2 : -1.5;
        f.texts.push_back(label);
      }
      if (!m.x.empty()) {
        any_overshoot = true;
        f.lines.push_back(std::move(m));
      }
    }
  }
  if (any_execute) f.lines.push_back(legend_key("rudder order (execute)", kRing, 1, 1.2));
  if (any_overshoot) f.lines.push_back(legend_key("overshoot beyond ±ψc (labelled)", kDiamond, 1, 1.1));
  std::sort(refs.begin(), refs.end());
  refs.erase(std::unique(refs.begin(), refs.end()), refs.end());
  f.y_grid = refs;
  f.y_grid.push_back(0);
  for (double r : refs) yr.add(r);
  auto [x0, x1] = xr.padded(0.0);
  const double ymax = std::max(std::abs(yr.lo), std::abs(yr.hi)) * 1.25;
  f.x_min = x0;
  f.x_max = x1;
  f.y_min = -ymax;
  f.y_max = ymax;
  f.aspect = 0.58;
  return f;
}

}  // namespace shipman
