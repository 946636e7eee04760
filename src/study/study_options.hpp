#pragma once
// The prediction options of a study: [options] and `options.*` keys (the CLI's
// `predict` options). Private to the study module.

#include <map>
#include <string>
#include <toml++/toml.h>

#include "io/option_values.hpp"
#include "io/toml_reader.hpp"
#include "shipman/prediction.hpp"

namespace shipman::study_detail {

using toml_reader::Problems;

/// What [options] sets for every case.
struct StudyOptions {
  PredictionOptions options;
  bool interpolation_set = false;                   ///< options.interpolation given
  std::map<std::string, const toml::node*> nodes;   ///< [options] entries
};

/// Applies `options.NAME = value`; "" or the problem (io/option_values.hpp, shared with
/// the CLI's `--set options.NAME=VALUE`).
using option_values::apply_option;

/// [options]: the prediction options of every case (the CLI's `predict` options).
void read_options(Problems& P, const toml::table& root, StudyOptions& c);

}  // namespace shipman::study_detail
