#pragma once
/// The figure model (docs/plots.md): what a plot shows, in the display units of its axes.
/// A `Figure` is plain data; maneuver_figures.hpp builds them from maneuvers, plots.hpp
/// draws them. Nothing here needs PLplot.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "shipman/model/ship.hpp"

namespace shipman {

/// A colour of the plot palette (index into `plot_palette()`), 0..255 per channel.
struct PlotColor {
  int r = 0, g = 0, b = 0;
};
/// The palette: 0 background (white), 1 foreground (black), 2 grid (light grey),
/// 3.. the series colours (Okabe-Ito, readable by colour-blind readers), then two greys
/// for reference lines and annotations. Series i is drawn in colour `series_color(i)`.
const std::vector<PlotColor>& plot_palette();
inline constexpr int kSeriesColor0 = 3;
inline constexpr int kSeriesColors = 7;
inline constexpr int kReferenceColor = 10;   ///< palette index of reference lines
inline constexpr int kAnnotationColor = 11;  ///< palette index of annotations
/// Palette index of series i: kSeriesColor0 + i % kSeriesColors.
int series_color(std::size_t i);
/// After the fixed colours, a continuous colour scale of kScaleColors steps (viridis,
/// perceptually uniform and readable by colour-blind readers; its palest end left out so
/// that every step shows on white): for colouring series by a value.
inline constexpr int kScaleColor0 = 12;
inline constexpr int kScaleColors = 64;
/// Palette index of the scale at t in [0, 1] (clamped).
int scale_color(double t);
/// "#0072b2": the palette colour as CSS/SVG writes it.
std::string color_hex(int palette_index);

/// One curve, marker set or filled polygon.
struct PlotLine {
  std::string legend;          ///< legend entry; "" = not in the legend
  std::vector<double> x, y;    ///< in the units of the axes
  int color = 1;               ///< palette index
  int style = 1;               ///< 1 solid, 2 dashed, 3 dotted, 4 dash-dot
  double width = 2.0;          ///< line width (PLplot units at the 900 pt reference page)
  bool draw_line = true;       ///< connect the points
  std::string symbol;          ///< UTF-8 glyph drawn at each point ("" = none)
  double symbol_scale = 1.0;
  double symbol_dy = 0;        ///< glyph shifted up by this many symbol heights (centres ▽)
  std::optional<int> fill;     ///< closed polygon filled with this palette index
  bool series = false;         ///< a data series: listed in the SVG's metadata (docs/plots.md)
};

/// A text placed in world coordinates.
struct PlotText {
  double x = 0, y = 0;   ///< anchor [axis units]
  std::string text;      ///< UTF-8
  double just = 0;       ///< 0 left, 0.5 centre, 1 right of the anchor (along the text)
  int color = 1;
  double scale = 0.8;    ///< relative to the axis-label size
  double dx = 0, dy = 0; ///< offset of the anchor on the page [character heights], + right/up
  bool vertical = false; ///< written upwards (rotated 90 deg counter-clockwise)
};

/// "internal" or "starboard-positive" (the CLI's --plot-convention values).
const char* plot_convention_name(PlotConvention convention);

/// Where the legend goes. `Right`: outside the axes, to their right (the axes narrow to
/// make room), for legends too long to sit on the data.
enum class LegendPlace { TopRight, TopLeft, BottomRight, BottomLeft, Below, Right };

/// A colour bar right of the axes: the colour scale (scale_color) from `min` (t = 0) to
/// `max` (t = 1), labelled, for series coloured by a value.
struct ColorBar {
  std::string label;  ///< with its unit: "steering.rate [deg/s]"
  double min = 0, max = 1;
};

/// A single-panel figure.
struct Figure {
  std::string name;      ///< file stem: "turning_circle" -> turning_circle.svg/.png/.pdf
  std::string group;     ///< what it shows: "turning", "zigzag", "spiral", "speed", "pull_out"
  std::string title;     ///< first title line (what is shown)
  std::string subtitle;  ///< second title line (ship, conditions); may be ""
  std::string x_label, y_label;  ///< with units: "transfer y0 [ft] (starboard +)"
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;  ///< axis ranges
  bool equal_scales = false;  ///< one unit is the same length on both axes (tracks)
  double aspect = 0.68;       ///< page height / width
  std::vector<double> x_grid, y_grid;  ///< extra reference lines (e.g. +-psi_c); 0 drawn solid
  std::vector<PlotLine> lines;
  std::vector<PlotText> texts;
  LegendPlace legend = LegendPlace::TopRight;
  std::optional<ColorBar> color_bar;  ///< drawn right of the axes (and of a `Right` legend)
  PlotConvention convention = PlotConvention::Internal;  ///< the signs the curves are drawn in
  std::string convention_note;  ///< the signs in words, written at the foot of the page ("" = none)

  /// The data series (lines with `series` set), in drawing order.
  std::vector<const PlotLine*> series() const;
};

/// How lengths are shown and the ship the outlines are drawn for.
struct PlotSettings {
  DisplayUnits units;             ///< imperial: ft; otherwise m. Speeds always in knots.
  std::string subtitle;           ///< e.g. the ship's title
  double length = 0;              ///< LBP [m]: the outline's length and L in L/R (> 0)
  std::optional<double> beam;     ///< [m]; the outline uses L/7 when absent
  double outline_interval = 0;    ///< [s] between ship outlines on a track; 0: chosen so
                                  ///< that about 10 outlines show
  int png_width = 1800;           ///< PNG size [px]; its height is width * Figure::aspect
  /// Palette index of each series of an overlay, in the order given; series beyond the
  /// list (or all, when it is empty) take series_color(i).
  std::vector<int> series_colors;
  PlotConvention convention = PlotConvention::Internal;  ///< signs of the rudder on the plots
};

/// The colour of series i under `settings` (settings.series_colors, else series_color(i)).
int series_color(const PlotSettings& settings, std::size_t i);

}  // namespace shipman
