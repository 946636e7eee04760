#pragma once
// The prediction options as a file or the command line names them: `options.NAME = value`
// of a study's [options] (docs/study.md section 1.2) and of the CLI's `--set options.NAME=...`
// (docs/cli.md), read into PredictionOptions with the names of shipman/io/names.hpp and the
// bounds of shipman/prediction/validate.hpp (the same as the CLI's `--step`, `--rtol` ...).
// Private to the library.

#include <string>
#include <toml++/toml.h>

#include "shipman/prediction/options.hpp"

namespace shipman::option_values {

/// Applies `options.NAME = value`; "" or the problem. `interpolation_set` becomes true when
/// NAME is "interpolation" and the value is taken.
std::string apply_option(PredictionOptions& o, bool& interpolation_set, const std::string& name, const toml::node& v);

}  // namespace shipman::option_values
