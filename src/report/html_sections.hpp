#pragma once
// report.html being written (docs/plots.md, "The HTML report"): the prediction, its units,
// the plots still to place, the page, and the functions that write one section each
// (html_sections_*.cpp); private to the plots library.

#include <string>
#include <vector>

#include "report/html_page.hpp"
#include "shipman/model/hull_model.hpp"
#include "shipman/prediction/results.hpp"

namespace shipman::html {

/// The page being written.
struct HtmlReport {
  HtmlReport(const Prediction& prediction, const std::vector<HtmlPlot>& plots_to_place);
  const Prediction& p;
  const Units u;
  const int dd;  ///< decimals of distances (report/distance_decimals.hpp); 0 when truncated
  const std::vector<HtmlPlot>& plots;
  std::vector<bool> placed;  ///< per plot: in a section already
  Page page;

  /// The plots of `group` not placed yet ("" = all of them).
  void figures(const std::string& group) { page.figures(plots, group, placed); }
};

// The ship and its model (html_sections_ship.cpp).
void xfit_section(HtmlReport& r);
void coefficients_section(HtmlReport& r, const HullModel& hull);

// The maneuvers (html_sections_maneuvers.cpp).
void turning_section(HtmlReport& r);
void zigzag_section(HtmlReport& r);
void spiral_section(HtmlReport& r);
void pull_out_section(HtmlReport& r);

// The crash stop and the IMO criteria (html_sections_stopping.cpp).
void crash_stop_section(HtmlReport& r);
void imo_section(HtmlReport& r);

}  // namespace shipman::html
