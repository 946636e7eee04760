// The crash-stop figures: the track with the stop point, and the speed, revolutions,
// thrust, torque and power against time (docs/plots.md).

#include "shipman/report/maneuver_figures.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

#include "report/distance_decimals.hpp"
#include "report/figure_parts.hpp"
#include "report/value_range.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/crash_stop_history.hpp"

namespace shipman {
using namespace figure_parts;

namespace {

/// Time marks of the run: the shaft through zero and the stop, as dashed vertical lines with labels.
void time_marks(Figure& f, const CrashStopMeasures& m) {
  auto mark = [&](double t, const std::string& text) {
    PlotLine l;
    l.x = {t, t};
    l.y = {f.y_min, f.y_max};
    l.color = kReferenceColor;
    l.style = 2;
    l.width = 1.4;
    f.lines.push_back(l);
    // At the foot above the ticks (the legend is at the top), on the side of the line with room for the
    // text: right of a mark in the left half of the time axis, left of one in the right half.
    const bool right = t < 0.5 * (f.x_min + f.x_max);
    f.texts.push_back({t, f.y_min, text, right ? 0.0 : 1.0, kAnnotationColor, 0.7, right ? 0.4 : -0.4, 1.4});
  };
  if (m.shaft_reversal_time) mark(*m.shaft_reversal_time, fmt::format("shaft reversed {:.0f} s", *m.shaft_reversal_time));
  if (m.stopped) mark(m.time_to_stop, fmt::format("stopped {:.0f} s", m.time_to_stop));
}

PlotLine series_line(std::string legend, int color, int style) {
  PlotLine l;
  l.legend = std::move(legend);
  l.series = true;
  l.color = color;
  l.style = style;
  l.width = 2.5;
  return l;
}

}  // namespace

std::vector<Figure> crash_stop_figures(const CrashStopRun& run, const PlotSettings& settings, const std::string& what) {
  if (run.trajectory.size() < 2) throw std::invalid_argument("crash_stop_figures: fewer than two samples");
  if (!(settings.length > 0)) throw std::invalid_argument("crash_stop_figures: PlotSettings::length must be > 0");
  const DisplayUnit& lu = display_units(settings.units).length;
  const DisplayUnitSet du = display_units(settings.units);
  const CrashStopMeasures& m = run.measures;
  const double L = settings.length;
  const int dd = distance_decimals(L / lu.si);
  const double dt = std::max(run.time_step, (run.trajectory.back().t - run.trajectory.front().t) / 2000);
  const std::vector<CrashStopRow> rows = crash_stop_rows(run, dt);
  std::vector<Figure> out;

  // The track: transfer across, advance up. A stop's track is long and narrow (15 L against a
  // fraction of L), so the transfer axis is enlarged, not to equal scales, and the title says so.
  {
    Figure f;
    f.name = "crash_stop_track";
    f.group = "stopping";
    f.title = "Crash stop: track of the ship's origin (transfer scale enlarged)" +
              (run.result.ok() ? "" : std::string(" (FAILED)"));
    f.subtitle = subtitle_with(settings, what);
    state_convention(f, settings);
    f.x_label = fmt::format("transfer y₀ [{}]   (← port | starboard →)", lu.name);
    f.y_label = fmt::format("advance x₀ [{}]   (along the approach course)", lu.name);
    f.equal_scales = false;
    f.legend = LegendPlace::Below;
    ValueRange xr, yr;
    PlotLine track = series_line("track", series_color(settings, 0), 1);
    for (const CrashStopRow& r : rows) {
      track.x.push_back(r.transfer / lu.si);
      track.y.push_back(r.advance / lu.si);
    }
    xr.add(track.x);
    yr.add(track.y);
    f.lines.push_back(track);
    f.lines.push_back(marker("full astern ordered", 0, 0, kUp, 1, 1.2));
    if (m.stopped) {
      const CrashStopRow& e = rows.back();
      f.lines.push_back(marker(fmt::format("stopped: track reach {:.{}f} {} ({:.2f} L)", m.track_reach / lu.si, dd,
                                           lu.name, m.track_reach / L),
                               e.transfer / lu.si, e.advance / lu.si, kSquare, series_color(settings, 1), 1.2));
      f.texts.push_back({e.transfer / lu.si, e.advance / lu.si,
                         fmt::format("head reach {:.2f} L, lateral {:.2f} L", m.head_reach / L, m.lateral_deviation / L),
                         1.0, 1, 0.7, -1.0, 0.0});
    }
    if (m.shaft_reversal_time) {
      const auto it = std::find_if(rows.begin(), rows.end(),
                                   [&](const CrashStopRow& r) { return r.t >= *m.shaft_reversal_time; });
      if (it != rows.end())
        f.lines.push_back(marker(fmt::format("shaft reversed ({:.0f} s)", *m.shaft_reversal_time), it->transfer / lu.si,
                                 it->advance / lu.si, kDiamond, series_color(settings, 2), 1.1));
    }
    // The IMO limit of the track reach (15 L) as a distance along the approach course:
    // the head reach is at most the track reach, so a stop inside it is inside the line.
    const double limit = 15 * L / lu.si;
    PlotLine imo;
    imo.legend = "15 L from the order (IMO 5.5 track-reach limit)";
    imo.color = kReferenceColor;
    imo.style = 2;
    imo.width = 1.6;
    auto [x0, x1] = xr.padded(0.1);
    const double half = std::max({std::abs(x0), std::abs(x1), 1.5 * L / lu.si});
    imo.x = {-half, half};
    imo.y = {limit, limit};
    f.lines.push_back(imo);
    yr.add(limit);
    yr.add(-0.5 * L / lu.si);
    auto [y0, y1] = yr.padded(0.04);
    f.x_min = -half;
    f.x_max = half;
    f.y_min = y0;
    f.y_max = y1;
    f.aspect = 0.9;
    out.push_back(std::move(f));
  }

  // Speed and revolutions, and thrust, torque and power, as fractions of their approach values.
  const double u0 = rows.front().u, n0 = m.approach_revolutions, q0 = m.approach_torque, p0 = m.approach_power;
  const double t0 = rows.front().thrust;
  auto time_figure = [&](const std::string& name, const std::string& title, const std::string& y_label) {
    Figure f;
    f.name = name;
    f.group = "stopping";
    f.title = title + (run.result.ok() ? "" : std::string(" (FAILED)"));
    f.subtitle = subtitle_with(settings, what);
    state_convention(f, settings);
    f.x_label = "time after full astern was ordered t [s]";
    f.y_label = y_label;
    f.legend = LegendPlace::TopRight;
    f.y_grid = {0};
    f.aspect = 0.56;
    return f;
  };
  auto finish = [&](Figure& f, ValueRange& yr) {
    auto [y0, y1] = yr.padded(0.06);
    f.x_min = rows.front().t;
    f.x_max = rows.back().t * 1.04;  // the stop's line off the frame
    f.y_min = y0 - (y1 - y0) * 0.06;  // room for the marks' labels
    f.y_max = y1 + (y1 - y0) * 0.30;  // room for the legend
    time_marks(f, m);
  };
  if (u0 > 0 && n0 > 0) {
    Figure f = time_figure("crash_stop_speed", "Crash stop: speed and revolutions",
                           "fraction of the approach value [–]");
    PlotLine u = series_line(fmt::format("forward speed u/u₀ (u₀ = {:.2f} kn)", u0 / units::kKnot),
                             series_color(settings, 0), 1);
    PlotLine n = series_line(fmt::format("revolutions n/n₀ (n₀ = {:.1f} rpm)", n0 * 60), series_color(settings, 1), 2);
    for (const CrashStopRow& r : rows) {
      u.x.push_back(r.t);
      u.y.push_back(r.u / u0);
      n.x.push_back(r.t);
      n.y.push_back(r.revolutions / n0);
    }
    ValueRange yr;
    yr.add(u.y);
    yr.add(n.y);
    f.lines.push_back(std::move(u));
    f.lines.push_back(std::move(n));
    finish(f, yr);
    out.push_back(std::move(f));
  }
  if (t0 != 0 && q0 != 0 && p0 != 0) {
    Figure f = time_figure("crash_stop_shaft", "Crash stop: propeller thrust, torque and power",
                           "fraction of the approach value [–]");
    PlotLine T = series_line(fmt::format("thrust T/T₀ (T₀ = {:.4g} {})", t0 / du.force.si, du.force.name),
                             series_color(settings, 0), 1);
    PlotLine Q = series_line(fmt::format("torque Q/Q₀ (Q₀ = {:.4g} {})", q0 / du.torque.si, du.torque.name),
                             series_color(settings, 1), 2);
    PlotLine P = series_line(fmt::format("power P/P₀ = 2π n Q/P₀ (P₀ = {:.4g} {})", p0 / du.power.si, du.power.name),
                             series_color(settings, 2), 4);
    for (const CrashStopRow& r : rows) {
      T.x.push_back(r.t);
      T.y.push_back(r.thrust / t0);
      Q.x.push_back(r.t);
      Q.y.push_back(r.torque / q0);
      P.x.push_back(r.t);
      P.y.push_back(r.power / p0);
    }
    ValueRange yr;
    yr.add(T.y);
    yr.add(Q.y);
    yr.add(P.y);
    f.lines.push_back(std::move(T));
    f.lines.push_back(std::move(Q));
    f.lines.push_back(std::move(P));
    finish(f, yr);
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace shipman
