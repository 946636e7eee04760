#pragma once
/// The whole output set of `shipman predict -o DIR`: the text outputs
/// (shipman/report/output_set.hpp), the plots and report.html (docs/plots.md), as one unit.

#include <filesystem>
#include <vector>

#include "shipman/core/output_directory.hpp"
#include "shipman/prediction/results.hpp"

namespace shipman {

struct PredictionOutputOptions {
  bool plots = true;  ///< false: report.txt, results.json and the CSV histories only
};

/// What was written, in order.
struct WrittenOutputs {
  std::vector<std::filesystem::path> text;   ///< report.txt, results.json, CSV histories
  std::vector<std::filesystem::path> plots;  ///< every plot file (.svg, .png, .pdf) and report.html
};

/// Writes the output set of `p` as the directory `dir`: the text outputs and (unless
/// options.plots is false) every plot and report.html, all staged beside `dir` and put in
/// its place as one unit (shipman/core/output_directory.hpp): after a failure, an
/// interrupt or a kill at any instant, `dir` holds the previous set or the new one.
/// `dir` must be absent, empty or a previous shipman output set. Returns the paths under
/// `dir`. Throws OutputError naming the path and the reason (also when another run is
/// writing `dir`); `dir` is then unchanged.
WrittenOutputs write_prediction_outputs(const Prediction& p, const std::filesystem::path& dir,
                                        const PredictionOutputOptions& options = {});

/// The same into an OutputDirectory made beforehand (so that its checks and its lock come
/// before the computing, as `shipman predict -o` does), committed here.
WrittenOutputs write_prediction_outputs(const Prediction& p, OutputDirectory& out,
                                        const PredictionOutputOptions& options = {});

}  // namespace shipman
