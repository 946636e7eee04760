#include "shipman/report/prediction_outputs.hpp"

#include <fmt/format.h>

#include "shipman/core/atomic_file.hpp"
#include "shipman/core/errors.hpp"
#include "shipman/output_set.hpp"
#include "shipman/report/html_report.hpp"

namespace shipman {

WrittenOutputs write_prediction_outputs(const Prediction& p, const std::filesystem::path& dir,
                                        const PredictionOutputOptions& options) {
  WrittenOutputs written;
  const DeferredSignals defer;  // held until the plots are written too
  written.text = write_text_outputs(p, dir);
  if (!options.plots) return written;
  // The plots and report.html come after the text outputs: a plotting failure (a PLplot
  // driver missing, say) leaves those written and complete (docs/plots.md).
  try {
    write_plots_and_html_report(p, dir, written.plots);
  } catch (const OutputError& e) {
    throw OutputError(fmt::format("{}\n(report.txt, results.json and the CSV histories were written to {}; "
                                  "report.html and the plots were not all written)",
                                  e.what(), dir.string()));
  }
  return written;
}

}  // namespace shipman
