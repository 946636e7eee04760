#pragma once
/// Plots of the standard maneuvers (docs/plots.md), drawn with PLplot's cairo drivers
/// (SVG, PNG, PDF; no X server needed).
///
/// Two steps: a `*_figure` function (maneuver_figures.hpp) turns SI data into a `Figure`
/// (figure.hpp; curves already in the display units of the axes), and `write_figure`
/// renders it. This header declares the rendering, the one part that needs PLplot, and
/// includes the other two.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "shipman/report/figure.hpp"
#include "shipman/report/maneuver_figures.hpp"

namespace shipman {

struct Prediction;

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
