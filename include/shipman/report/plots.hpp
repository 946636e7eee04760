#pragma once
/// Plots of the standard maneuvers (docs/plots.md), drawn with PLplot's cairo drivers
/// (SVG, PNG, PDF; no X server needed).
///
/// Two steps: a `*_figure` function turns SI data into a `Figure` (curves already in the
/// display units of the axes: ft or m, knots, deg, s), and `write_figure` renders it.
/// Every figure function takes a vector of series, so several runs can be overlaid (a
/// study's plant types, inertia or stability variants); each series gets a colour and
/// a legend entry with its name. Signs are those of docs/conventions.md: rudder positive
/// to port, heading, yaw rate and transfer positive to starboard.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "shipman/analysis/trajectory_analysis.hpp"
#include "shipman/core/state.hpp"
#include "shipman/maneuver/maneuvers.hpp"
#include "shipman/model/ship.hpp"

namespace shipman {

struct Prediction;

// ---------------------------------------------------------------------------------------
// Figures: what is drawn, in display units.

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
/// Palette index of series i: kSeriesColor0 + i % kSeriesColors.
int series_color(std::size_t i);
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

/// Where the legend goes.
enum class LegendPlace { TopRight, TopLeft, BottomRight, BottomLeft, Below };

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

  /// The data series (lines with `series` set), in drawing order.
  std::vector<const PlotLine*> series() const;
};

// ---------------------------------------------------------------------------------------
// Series and settings.

/// How lengths are shown and the ship the outlines are drawn for.
struct PlotSettings {
  DisplayUnits units;             ///< imperial: ft; otherwise m. Speeds always in knots.
  std::string subtitle;           ///< e.g. the ship's title
  double length = 0;              ///< LBP [m]: the outline's length and L in L/R (> 0)
  std::optional<double> beam;     ///< [m]; the outline uses L/7 when absent
  double outline_interval = 0;    ///< [s] between ship outlines on a track; 0: chosen so
                                  ///< that about 10 outlines show
  int png_width = 1800;           ///< PNG size [px]; its height is width * Figure::aspect
};

/// The settings of a prediction's ship: display units, title, LBP, beam.
PlotSettings plot_settings(const Prediction& p);

/// A turning circle; `parameters` supplies the printed advance, transfer (90 deg) and
/// tactical diameter (the marks are placed on the track itself).
struct TurningSeries {
  std::string name;
  Trajectory trajectory;
  std::optional<TurningParameters> parameters;
};

/// A zig-zag; `heading` psi_c [rad] for the reference lines, `execute_times` [s] (the
/// rudder orders) and `measures` for the overshoots.
struct ZigzagSeries {
  std::string name;
  Trajectory trajectory;
  double heading = 0;
  std::vector<double> execute_times;
  std::optional<ZigzagMeasures> measures;
};

/// A spiral's steady points in the order executed.
struct SpiralSeries {
  std::string name;
  std::vector<SpiralPoint> points;
};

/// A reverse spiral's points (mean rudder at each held yaw rate), in the order run.
struct ReverseSpiralSeries {
  std::string name;
  std::vector<ReversePoint> points;
};

/// A pull-out: the whole run and when the rudder was returned [s].
struct PullOutSeries {
  std::string name;
  Trajectory trajectory;
  double t_release = 0;
};

/// Any time history (speed loss).
struct TimeSeries {
  std::string name;
  Trajectory trajectory;
};

/// What the spiral plot shows against the rudder angle.
enum class SpiralQuantity {
  YawRate,          ///< steady yaw rate r [deg/s]: the report's Figure 4
  LengthOverRadius  ///< L/R = L r / U (non-dim., signed as r): the report's Figure 9
};

// ---------------------------------------------------------------------------------------
// Figure builders. None draws anything; all take SI data and throw std::invalid_argument
// when `series` is empty (or a setting they need is missing).

/// Tracks of the ship's origin in earth axes: transfer y0 horizontal (starboard to the
/// right), advance x0 vertical (the approach course points up), equal scales. The ship's
/// outline (L x B, pointed bow) is drawn every `outline_interval` s at its heading; the
/// execute point, the 90 deg point (advance and transfer dimensioned) and the 180 deg
/// point (tactical diameter) are marked. Needs settings.length > 0.
Figure turning_circle_figure(const std::vector<TurningSeries>& series, const PlotSettings& settings);

/// Heading psi (solid) and rudder angle delta (dashed) [deg] against time [s], with the
/// +-psi_c lines, the executes and each overshoot marked and labelled.
Figure zigzag_figure(const std::vector<ZigzagSeries>& series, const PlotSettings& settings);

/// Steady yaw rate (or L/R) against rudder angle. The descending sweep (rudder stepped
/// from DSM1 down) and the ascending sweep are drawn with different markers (large open
/// down-triangles, small filled up-triangles: both show where they coincide), line
/// styles and, for one series, colours, each connected in the order executed, so the
/// hysteresis loop of an unstable ship shows. Points that were not steady are ringed.
/// `reverse` adds reverse-spiral points (diamonds, dotted line) in their own colour.
/// L/R needs settings.length > 0. `series` may be empty when `reverse` is not.
Figure spiral_figure(const std::vector<SpiralSeries>& series, const PlotSettings& settings,
                     SpiralQuantity quantity = SpiralQuantity::YawRate,
                     const std::vector<ReverseSpiralSeries>& reverse = {});

/// Yaw rate r [deg/s] against the time after the rudder was returned [s], from up to
/// 120 s before it; every series (port and starboard pull-outs) on one chart, the
/// residual rate of each written at its end.
Figure pull_out_figure(const std::vector<PullOutSeries>& series, const PlotSettings& settings);

/// Total speed U [kn] against time [s]. `what` names the maneuver in the title
/// ("35 deg turning circle").
Figure speed_figure(const std::vector<TimeSeries>& series, const PlotSettings& settings,
                    const std::string& what);

/// Every figure of a prediction: turning circles (each rudder angle of
/// `turning_circles`, with the opposite turn of `turning_parameters` at the same angle
/// on the same figure when it was run), zig-zags, spiral (r and L/R, with the reverse
/// spiral's points when it was run), pull-outs, speed loss in the turns and zig-zags.
/// Failed maneuvers are drawn as far as they got. Names are unique.
std::vector<Figure> prediction_figures(const Prediction& p);

// ---------------------------------------------------------------------------------------
// Rendering.

enum class PlotFormat { Svg, Png, Pdf };
/// "svg", "png", "pdf".
const char* plot_extension(PlotFormat f);

/// Size of a figure's PNG [px]: png_width x round(png_width * aspect).
std::pair<int, int> png_size(const Figure& figure, int png_width);

/// Renders `figure` to `dir / (figure.name + "." + ext)` for each format, atomically
/// (drawn to a temporary file in `dir`, then renamed over the target), and appends each
/// path written to `written`. PNG: `png_width` px wide (`png_size`). The SVG carries a
/// <title> and a <metadata> element listing the figure's series (docs/plots.md). Throws
/// OutputError naming the file and the cause when `dir` is not a writable directory or
/// a PLplot driver is missing; files already written stay.
void write_figure(const Figure& figure, const std::filesystem::path& dir,
                  const std::vector<PlotFormat>& formats, std::vector<std::filesystem::path>& written,
                  int png_width = 1800);

/// The figure as an SVG document (rendered through a temporary file). Throws OutputError.
std::string figure_svg(const Figure& figure);

/// Writes every figure of `prediction_figures(p)` as SVG, PNG and PDF into `dir`
/// (which must exist) and appends the paths to `written`. Returns the figures drawn.
/// Throws OutputError on the first failure, leaving every other file in `dir` as it was.
std::vector<Figure> write_plots(const Prediction& p, const std::filesystem::path& dir,
                                std::vector<std::filesystem::path>& written);

/// Throws OutputError when a PLplot cairo driver needed for `formats` is not installed.
void check_plot_drivers(const std::vector<PlotFormat>& formats);

}  // namespace shipman
