#pragma once
/// Plots of a study (docs/study.md). Part of the plots library (shipman::plots, which
/// links PLplot); the rest of the study code is in the engine (shipman/study/results.hpp).

#include <filesystem>
#include <string>
#include <vector>

#include "shipman/study/results.hpp"

namespace shipman {

/// Plots of a complete study into dir / "plots": overlays of every case (turning circles,
/// zig-zags, spirals r and L/R, speed, rpm against speed) when the predictions were kept,
/// and histograms of `results.histograms` for Monte-Carlo. Never throws: when plotting is
/// unavailable the reason is returned in `problem` and nothing else fails.
struct StudyPlots {
  std::vector<std::filesystem::path> written;
  std::string problem;  ///< "" when every plot was written
};
StudyPlots write_study_plots(const StudyResults& results, const std::filesystem::path& dir,
                             const std::vector<std::string>& formats);

}  // namespace shipman
