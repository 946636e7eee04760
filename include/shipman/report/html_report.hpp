#pragma once
/// The prediction as one self-contained HTML page (docs/plots.md, "The HTML report"):
/// everything of the text report as tables with units, the plots inlined beside them
/// (PNG as data: URIs; no network, no script), and links to the SVG/PDF/PNG files
/// written next to it.

#include <filesystem>
#include <string>
#include <vector>

#include "shipman/prediction/results.hpp"
#include "shipman/report/plots.hpp"

namespace shipman {

/// A plot shown in the report.
struct HtmlPlot {
  std::string name;                ///< file stem (Figure::name)
  std::string title;               ///< caption
  std::string group;               ///< the report section it is placed in (Figure::group)
  std::string png;                 ///< the PNG file's bytes, inlined; "" = caption only
  int width = 0, height = 0;       ///< PNG size [px] (width and height attributes)
  std::vector<std::string> files;  ///< file names beside report.html, linked ("turning_circle_35.svg")
};

/// The report page. `plots` are placed in the section of their group ("turning",
/// "zigzag", "spiral", "pull_out"; others at the end), in the order given. Sections
/// whose maneuvers were not run (pull-outs, reverse spiral, IMO, X fit) are left out.
std::string html_report(const Prediction& p, const std::vector<HtmlPlot>& plots);

/// The plots of `figures` as written into `dir` by `write_plots`: reads each
/// `dir/NAME.png` and links NAME.svg, NAME.png, NAME.pdf. Throws OutputError when a
/// PNG cannot be read.
std::vector<HtmlPlot> html_plots(const std::vector<Figure>& figures, const std::filesystem::path& dir);

/// Draws every plot into `dir` (`write_plots`: SVG, PNG, PDF), then writes
/// `dir/report.html` atomically with them inlined; appends each path to `written`.
/// Throws OutputError (PLplot driver missing, directory not writable ...) at the first
/// failure; files written before stay, report.html is then not (re)written.
void write_plots_and_html_report(const Prediction& p, const std::filesystem::path& dir,
                                 std::vector<std::filesystem::path>& written);

}  // namespace shipman
