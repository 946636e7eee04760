#include "shipman/report/prediction_outputs.hpp"

#include <fmt/format.h>

#include "shipman/core/errors.hpp"
#include "shipman/core/output_directory.hpp"
#include "shipman/output_set.hpp"
#include "shipman/report/html_report.hpp"

namespace shipman {

WrittenOutputs write_prediction_outputs(const Prediction& p, const std::filesystem::path& dir,
                                        const PredictionOutputOptions& options) {
  // Every file is written into a staging directory that then replaces `dir` whole: a
  // failure or an interrupt at any point leaves the previous set (docs/faults.md).
  OutputDirectory out(dir, "predict");
  WrittenOutputs staged;
  try {
    staged.text = write_text_outputs(p, out.staging());
    if (options.plots) write_plots_and_html_report(p, out.staging(), staged.plots);
  } catch (const OutputError& e) {
    throw OutputError(fmt::format("{}\n(nothing was replaced: {} holds what it held before)", out.name_in_message(e.what()),
                                  dir.string()));
  }
  out.commit();
  WrittenOutputs written;
  for (const auto& f : staged.text) written.text.push_back(out.final_path(f));
  for (const auto& f : staged.plots) written.plots.push_back(out.final_path(f));
  return written;
}

}  // namespace shipman
