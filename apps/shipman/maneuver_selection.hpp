#pragma once
// `predict --maneuvers turning,zigzag,...`: the names of the maneuver families, in one
// table, and the selection they make (docs/cli.md, "Choosing the maneuvers").

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "shipman/prediction.hpp"

namespace shipman::cli {

/// The family names, in the order `--help` lists them: turning, zigzag, spiral,
/// reverse-spiral, pull-out, imo.
std::vector<std::string> maneuver_family_names();

/// "turning, zigzag, ..." with what each runs, for `--help`.
std::string maneuver_families_help();

/// What is wrong with `--maneuvers NAMES` ("" when nothing): a name not in the table (with
/// the nearest one), a family named and removed by its --no-* flag, or an option that gives
/// the values of a family not named (it would be ignored). `given(option)` says whether
/// an option ("--no-spiral", "--zigzag") was on the command line.
std::string maneuver_selection_problem(const std::vector<std::string>& names,
                                       const std::function<bool(std::string_view option)>& given);

/// Keeps in `spec` only the families named in `names` (checked first by
/// maneuver_selection_problem). A named family the spec leaves empty runs its 1965
/// standard set (standard_1965_spec()).
void select_maneuver_families(PredictionSpec& spec, const std::vector<std::string>& names);

}  // namespace shipman::cli
