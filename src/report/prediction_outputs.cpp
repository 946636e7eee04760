#include "shipman/report/prediction_outputs.hpp"

#include <fmt/format.h>

#include "shipman/core/errors.hpp"
#include "shipman/core/output_directory.hpp"
#include "shipman/report/output_set.hpp"
#include "shipman/report/html_report.hpp"

namespace shipman {

WrittenOutputs write_prediction_outputs(const Prediction& p, const std::filesystem::path& dir,
                                        const PredictionOutputOptions& options) {
  OutputDirectory out(dir, "predict");
  return write_prediction_outputs(p, out, options);
}

WrittenOutputs write_prediction_outputs(const Prediction& p, OutputDirectory& out, const PredictionOutputOptions& options) {
  // Every file is written into the staging directory, which then replaces the target
  // whole: a failure or an interrupt at any point leaves the previous set (docs/faults.md).
  WrittenOutputs staged;
  try {
    staged.text = write_text_outputs(p, out.staging());
    if (options.plots) write_plots_and_html_report(p, out.staging(), staged.plots);
  } catch (const OutputError& e) {
    throw OutputError(fmt::format("{}\n(nothing was replaced: {} holds what it held before)", out.name_in_message(e.what()),
                                  out.target().string()));
  }
  out.commit();
  WrittenOutputs written;
  for (const auto& f : staged.text) written.text.push_back(out.final_path(f));
  for (const auto& f : staged.plots) written.plots.push_back(out.final_path(f));
  return written;
}

}  // namespace shipman
