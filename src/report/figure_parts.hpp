#pragma once
// What the maneuver figure builders share: marker glyphs, display lengths, sampling of a
// trajectory, subtitles; private to src/report/*_figure(s).cpp. No PLplot.

#include <algorithm>
#include <string>

#include "shipman/core/state.hpp"
#include "shipman/report/figure.hpp"

namespace shipman::figure_parts {

// Marker glyphs (DejaVu Sans has them all).
inline constexpr const char* kDot = "●";
inline constexpr const char* kUp = "▲";
inline constexpr const char* kOpenDown = "▽";
inline constexpr const char* kSquare = "■";
inline constexpr const char* kDiamond = "◆";
inline constexpr const char* kRing = "○";

/// A trajectory with something to draw (two samples or more).
bool usable(const Trajectory& t);

/// "35°" or "12.5°".
std::string angle_text(double radians);

/// Samples t0..t1 (both included) at most `max_points` apart on the interpolant.
template <class F>
void sample_densely(const Trajectory& tr, double t0, double t1, F&& f, int max_points = 2000) {
  const double dt = std::max(0.25, (t1 - t0) / max_points);
  for (double t = t0;; t += dt) {
    const double tt = std::min(t, t1);
    f(tt, tr.at(tt));
    if (tt >= t1) break;
  }
}

/// The settings' subtitle and `extra`, joined by a dash when both are there.
std::string subtitle_with(const PlotSettings& s, const std::string& extra);

/// +1, or -1 when the plots show the rudder starboard-positive: multiplies a rudder angle.
double rudder_sign(const PlotSettings& s);

/// "(← starboard | port →)" for an axis of rudder angle, as the convention draws it.
std::string rudder_axis_sides(const PlotSettings& s);

/// "rudder + to port" or "rudder + to starboard".
std::string rudder_positive(const PlotSettings& s);

/// Sets f.convention and the note of the signs written on every plot.
void state_convention(Figure& f, const PlotSettings& s);

/// A marker set of one point (none when x or y is not finite): `symbol` in `color`.
PlotLine marker(std::string legend, double x, double y, const char* symbol, int color = 1, double scale = 1.0);

/// A legend-only entry (no data).
PlotLine legend_key(std::string legend, const char* symbol, int color = 1, double scale = 1.0);

}  // namespace shipman::figure_parts
