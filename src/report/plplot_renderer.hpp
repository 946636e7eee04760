#pragma once
// Drawing a Figure with PLplot (src/report/plplot_renderer.cpp, the one file that includes
// PLplot); private. figure_files.cpp decides where the drawings go.

#include <filesystem>
#include <string>

#include "shipman/report/plots.hpp"

namespace shipman {

/// Where a drawing's axes box is on the page and the world window it shows.
struct PlotFrame {
  double left = 0, top = 0, right = 0, bottom = 0;  ///< page units (SVG: pt), origin top left
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;            ///< world coordinates (equal scales applied)
};

/// Why `figure` cannot be drawn (an axis range not finite, empty, too narrow for its
/// magnitude, or beyond 1e15; an aspect ratio outside 0.05..20; no finite point in any
/// line), or "" when it can.
std::string figure_drawing_problem(const Figure& figure);

/// Draws `figure` into `file` (which must exist and be writable; its content is replaced):
/// SVG and PDF 900 pt wide, PNG `png_width` px wide (png_size()). One drawing at a time
/// (PLplot keeps global state). Throws OutputError when the format's driver is missing,
/// figure_drawing_problem() finds one, PLplot reports an error or prints a warning (what
/// it prints to stderr while drawing is captured and put into the message, never shown
/// on its own), or it writes nothing.
PlotFrame render_figure(const Figure& figure, PlotFormat format, const std::filesystem::path& file, int png_width);

/// `svg` as PLplot drew `figure`, with a <title> and the series metadata (docs/plots.md)
/// added after the <svg> start tag. Throws OutputError when there is no <svg> element.
std::string svg_with_metadata(std::string svg, const Figure& figure, const PlotFrame& frame);

}  // namespace shipman
