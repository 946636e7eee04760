#pragma once
// The checks of the CLI's option values, where they are read (docs/cli.md): numbers are
// finite, within the library's own bounds (shipman/model/validate.hpp, so that `--step`
// and a study's `options.step_s` are held to the same ones), and `--set` has its form.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace shipman::cli {

/// The whole of `text` as a number (strtod: "1e-320" is a number, "1e400" is inf, left to
/// the finite checks); nothing when it is not a number.
std::optional<double> parse_number(const std::string& text);

/// Every number of an option is finite: "nan", "inf" and 1e400 are refused where they are
/// read, before any default or --no-... flag could hide them.
extern const CLI::Validator kFinite;
/// A finite number above 0 (CLI11's PositiveNumber would print its range with the largest
/// double written out in 309 digits).
extern const CLI::Validator kPositiveFinite;
extern const CLI::Validator kToleranceRange;  ///< --rtol: 1e-14..1e-2
extern const CLI::Validator kStepRange;       ///< --step [s]: 1e-6..100
extern const CLI::Validator kMaxStepRange;    ///< --max-step [s]: 1e-6..1e4
extern const CLI::Validator kHistoryInterval; ///< --history-interval: seconds or "step"

/// `--set KEY=VALUE` of `predict` and `imo` (shipman/io/ship_overrides.hpp): the form here,
/// the value by the ship-file loader.
extern const CLI::Validator kSettingCheck;
/// The help of `--set`.
extern const char* const kSetHelp;

}  // namespace shipman::cli
