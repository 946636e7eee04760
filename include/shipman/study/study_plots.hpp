#pragma once
/// Plots of a study (docs/study.md). Part of the plots library (shipman::plots, which
/// links PLplot); the rest of the study code is in the engine (shipman/study/results.hpp).

#include <filesystem>
#include <string>
#include <vector>

#include "shipman/report/html_report.hpp"
#include "shipman/study/results.hpp"

namespace shipman {

/// Plots of a complete study into dir / "plots" in each of `formats`: every key measure
/// against every swept input (with the IMO limit where the measure has one), overlays of
/// every case (turning circles, zig-zags, spirals r and L/R, speed, rpm against speed)
/// when the predictions were kept, coloured by the first swept input, and histograms of
/// `results.histograms` for Monte-Carlo; then dir / "report.html" with the summary and
/// the plots drawn (docs/study.md section 5). Never throws: when plotting is unavailable
/// the reason is returned in `problem` and nothing else fails.
struct StudyPlots {
  std::vector<std::filesystem::path> written;
  std::string problem;  ///< "" when every plot was written
};
/// The study's report.html: what was studied, the cases with their inputs and key
/// measures, failed cases, Monte-Carlo statistics, then `plots` (placed by group:
/// "inputs", the overlays, "histogram").
std::string study_html_report(const StudyResults& results, const std::vector<HtmlPlot>& plots);

StudyPlots write_study_plots(const StudyResults& results, const std::filesystem::path& dir,
                             const std::vector<std::string>& formats);

}  // namespace shipman
