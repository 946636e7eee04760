// The predict pipeline (shipman/pipeline.hpp; docs/library.md section 4): the sequence
// `shipman predict`, the Python package and a study case share, once.

#include "shipman/pipeline.hpp"

#include <cstddef>
#include <utility>

#include "shipman/model/validate.hpp"

namespace shipman {
namespace {

/// Throws `problems` (named in the caller's terms) when there are any.
void throw_if_any(std::vector<InputProblem> problems, const PredictionRequest& request) {
  if (problems.empty()) return;
  if (request.name_problems) request.name_problems(problems);
  throw InputError(std::move(problems));
}

}  // namespace

PredictionOptions request_options(const PredictionRequest& request, const ShipFile& file) {
  PredictionOptions options = request.options;
  if (request.interpolation) options.interpolation = *request.interpolation;
  else if (file.interpolation) options.interpolation = *file.interpolation;
  apply_option_settings(options, request.settings, request.settings_option);  // options.NAME only
  if (!request.more_options.settings.empty())
    apply_option_settings(options, request.more_options.settings, request.more_options.option);
  throw_if_any(validate(options), request);
  return options;
}

PredictionSpec request_spec(const PredictionRequest& request, const ShipFile& file) {
  PredictionSpec spec = request.spec ? *request.spec : file.maneuvers;
  if (request.adjust_spec) request.adjust_spec(spec);
  throw_if_any(validate(spec, file.ship), request);
  return spec;
}

Prediction predict_ship_file(const ShipFile& file, const std::string& path, const PredictionSpec& spec,
                             const PredictionOptions& options) {
  Prediction p = [&] {
    try {
      return predict(file.ship, spec, options, path, file.key_lines);
    } catch (const InputError& e) {
      throw with_lines(e, file);
    }
  }();
  p.provenance.input_sha256 = file.sha256;
  for (auto& w : p.warnings)  // a warning about a value set over the file names what set it
    for (const auto& [key, option] : file.set_keys)
      if (const std::string at = path + ": " + key + ": "; w.compare(0, at.size(), at) == 0)
        w = option + ": " + w.substr(path.size() + 2);
  p.warnings.insert(p.warnings.begin(), file.warnings.begin(), file.warnings.end());
  return p;
}

Prediction run_prediction(const PredictionRequest& request) {
  const std::shared_ptr<const ShipFile> file =
      request.file ? request.file
                   : std::make_shared<const ShipFile>(
                         load_ship_file(request.ship_file, request.settings, request.settings_option));
  if (request.on_warning)
    for (const auto& w : file->warnings) request.on_warning(w);
  PredictionOptions options = request_options(request, *file);
  const PredictionSpec spec = request_spec(request, *file);
  if (request.before_predict) request.before_predict(*file, spec, options);
  Prediction p = predict_ship_file(*file, request.ship_file, spec, options);
  if (request.command_line) p.provenance.command_line = *request.command_line;
  if (request.on_warning)  // predict()'s own, after the file's
    for (std::size_t i = file->warnings.size(); i < p.warnings.size(); ++i) request.on_warning(p.warnings[i]);
  return p;
}

}  // namespace shipman
