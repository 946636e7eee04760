#pragma once
/// The predict pipeline (docs/library.md section 4, "The predict pipeline"): a ship file,
/// the values set over it (`--set KEY=VALUE`), the options and the maneuvers in; the
/// Prediction with its provenance complete out. `shipman predict` and `shipman imo`, the
/// Python package's predict() and a study's cases all go through it, so that a value is
/// read, checked and reported the same way whichever of them was given it.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "shipman/core/errors.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/io/ship_overrides.hpp"
#include "shipman/prediction.hpp"

namespace shipman {

/// `options.NAME` settings and what gave them, the name their problems are reported under
/// ("--set", "predict()").
struct OptionSettings {
  std::vector<ShipSetting> settings;
  std::string option;
};

/// What to predict and how, as a caller gives it. Applied in this order: the ship file read
/// with `settings`; `options`, with the file's `[open_water] interpolation` unless
/// `interpolation` is given; the `options.NAME` ones of `settings`, then `more_options`;
/// the maneuvers `spec` (else the file's), changed by `adjust_spec`.
struct PredictionRequest {
  /// The ship file as given [path]: read from there (unless `file` is), named in messages
  /// and recorded in the provenance.
  std::string ship_file;
  /// The file already read with `settings` (the Python package's Ship): not read again.
  std::shared_ptr<const ShipFile> file;
  /// Ship-file keys and `options.NAME`, in the order given (shipman/io/ship_overrides.hpp).
  std::vector<ShipSetting> settings;
  std::string settings_option = "--set";  ///< names `settings` in messages
  /// More `options.NAME` settings, applied after those of `settings`.
  OptionSettings more_options;
  /// The options before the ship file and the settings: PredictionOptions{} or
  /// classic_1965_options(), with the caller's changes.
  PredictionOptions options;
  /// An open-water interpolation that overrides the ship file's (`--interpolation`).
  std::optional<Interpolation> interpolation;
  /// The maneuvers; none: the ship file's `[maneuvers]` (or the 1965 standard set).
  std::optional<PredictionSpec> spec;
  /// The caller's changes to the maneuvers (the CLI's maneuver options), before they are
  /// checked; may throw InputError.
  std::function<void(PredictionSpec&)> adjust_spec;
  /// Renames the problems validate() finds in the options and the maneuvers to the
  /// caller's terms (the CLI names the option that gave the value, "--step").
  std::function<void(std::vector<InputProblem>&)> name_problems;
  /// Called with each of the ship file's warnings once it is read, then with each of
  /// predict()'s once it returns (the CLI prints them as they come).
  std::function<void(const std::string& warning)> on_warning;
  /// Called with the checked inputs just before predict() (the CLI checks the work and
  /// locks its output directory); may change the options and throw.
  std::function<void(const ShipFile& file, const PredictionSpec& spec, PredictionOptions& options)> before_predict;
  /// The command line recorded in the provenance; none: the process's (record_command_line).
  std::optional<std::string> command_line;
};

/// The options of `request` over the ship `file` (in the order PredictionRequest states),
/// checked by validate(). Throws InputError naming the setting, or validate()'s problems
/// named by `request.name_problems`.
PredictionOptions request_options(const PredictionRequest& request, const ShipFile& file);

/// The maneuvers of `request` over the ship `file`, checked by validate(spec, file.ship).
/// Throws InputError as request_options does.
PredictionSpec request_spec(const PredictionRequest& request, const ShipFile& file);

/// predict() of a ship read from a file: its key lines given (a diverging run cites the
/// coefficients' lines), its problems located by with_lines(), the file's SHA-256 in the
/// provenance, a warning about a value set over the file named by what set it (`--set:
/// KEY: ...`, ShipFile::set_keys), and the loader's warnings first in Prediction::warnings.
/// `path` names the file in messages and the provenance. The last step of run_prediction(),
/// and of a study case, whose ship file was read when the study was loaded.
Prediction predict_ship_file(const ShipFile& file, const std::string& path, const PredictionSpec& spec,
                             const PredictionOptions& options);

/// The whole pipeline: reads the ship file (unless `request.file` holds it), builds and
/// checks the options and the maneuvers, calls `before_predict`, and predicts
/// (predict_ship_file). Throws InputError with every problem of the first stage that has
/// any, as `shipman predict` reports them; a maneuver that fails is a status in the result.
Prediction run_prediction(const PredictionRequest& request);

}  // namespace shipman
