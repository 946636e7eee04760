#pragma once
/// The whole output set of `shipman predict -o DIR`: the text outputs
/// (shipman/output_set.hpp), then the plots and report.html (docs/plots.md).

#include <filesystem>
#include <vector>

#include "shipman/prediction.hpp"

namespace shipman {

struct PredictionOutputOptions {
  bool plots = true;  ///< false: report.txt, results.json and the CSV histories only
};

/// What was written, in order.
struct WrittenOutputs {
  std::vector<std::filesystem::path> text;   ///< report.txt, results.json, CSV histories
  std::vector<std::filesystem::path> plots;  ///< every plot file (.svg, .png, .pdf) and report.html
};

/// Writes the output set of `p` into `dir`: the text outputs as one all-or-nothing set,
/// then (unless options.plots is false) every plot and report.html. Interrupts are held
/// back until the last file is in place. Throws OutputError naming the path and the
/// reason; a failure while plotting leaves the new text outputs complete, and says so.
WrittenOutputs write_prediction_outputs(const Prediction& p, const std::filesystem::path& dir,
                                        const PredictionOutputOptions& options = {});

}  // namespace shipman
