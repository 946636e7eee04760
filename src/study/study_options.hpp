#pragma once
// The prediction options of a study: [options] and `options.*` keys (the CLI's
// `predict` options). Private to the study module.

#include <map>
#include <string>
#include <toml++/toml.h>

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

/// Applies `options.NAME = value`; "" or the problem. Names come from shipman/io/names.hpp,
/// bounds from shipman/model/validate.hpp (the same as the CLI's `--step`, `--rtol` ...).
std::string apply_option(PredictionOptions& o, bool& interpolation_set, const std::string& name, const toml::node& v);

/// [options]: the prediction options of every case (the CLI's `predict` options).
void read_options(Problems& P, const toml::table& root, StudyOptions& c);

}  // namespace shipman::study_detail
