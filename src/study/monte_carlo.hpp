#pragma once
// Monte-Carlo studies: [monte_carlo] and its [[monte_carlo.parameter]] tables, the inputs
// they sample. Private to the study module.

#include <string>
#include <toml++/toml.h>
#include <vector>

#include "io/toml_reader.hpp"
#include "shipman/study/study.hpp"
#include "io/toml_path.hpp"

namespace shipman::study_detail {

using namespace toml_path;  // Path, parse_path, set_path ... (src/io/toml_path.hpp)

using toml_reader::Problems;

struct Sampled {
  std::string key;
  Path path;
  int line = 0;
  bool normal = true;
  double mean = 0;
  double spread = 0;      ///< normal: sd; uniform: unused
  double lo = 0, hi = 0;  ///< uniform bounds
  std::string unit;       ///< "" for plain numbers
};

/// [monte_carlo]: count, seed and the sampled inputs (patterns expanded against the base
/// table). False when the study has no [monte_carlo].
bool read_monte_carlo(Problems& P, const toml::table& root, const toml::table& base_table, Study& study,
                      std::vector<Sampled>& sampled);

}  // namespace shipman::study_detail
