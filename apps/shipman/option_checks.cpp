#include "option_checks.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "shipman/core/errors.hpp"
#include "shipman/io/ship_overrides.hpp"
#include "shipman/model/validate.hpp"
#include "shipman/prediction/validate.hpp"

namespace shipman::cli {

std::optional<double> parse_number(const std::string& text) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front()))) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return std::nullopt;
  return v;
}

namespace {

/// A CLI11 validator from one of the library's option bounds (shipman/model/validate.hpp).
/// (CLI11's Range would print its bounds with %f, 1e-14 as 0.000000.)
CLI::Validator bounds_validator(std::string (*problem)(double), std::string description) {
  return CLI::Validator(
      [problem](std::string& text) -> std::string {
        const auto v = parse_number(text);
        if (!v) return "expected a number, found \"" + text + "\"";
        if (const std::string why = problem(*v); !why.empty()) return why.substr(0, why.rfind(", found ")) + ", found " + text;
        return {};
      },
      std::move(description));
}

}  // namespace

const CLI::Validator kFinite(
    [](std::string& text) -> std::string {
      const auto v = parse_number(text);
      if (!v) return "expected a number, found \"" + text + "\"";
      if (!std::isfinite(*v)) return "expected a finite number, found " + text;
      return {};
    },
    "FINITE");
const CLI::Validator kPositiveFinite(
    [](std::string& text) -> std::string {
      if (std::string why = kFinite(text); !why.empty()) return why;
      if (!(std::stod(text) > 0)) return "expected a number above 0, found " + text;
      return {};
    },
    "POSITIVE");
const CLI::Validator kToleranceRange = bounds_validator(shipman::tolerance_problem, "1e-14..1e-2");
const CLI::Validator kStepRange = bounds_validator(shipman::classic_step_problem, "1e-6..100");
const CLI::Validator kHistoryInterval(
    [](std::string& text) -> std::string {
      if (text == "step") return {};
      double v = 0;
      try {
        std::size_t used = 0;
        v = std::stod(text, &used);
        if (used != text.size()) throw std::invalid_argument(text);
      } catch (const std::exception&) {
        return "expected a number of seconds or \"step\", found \"" + text + "\"";
      }
      if (v == 0) return "expected a number of seconds or \"step\" (for every step), found " + text;
      if (const std::string why = shipman::history_interval_problem(v, {}); !why.empty())
        return why.substr(0, why.rfind(", found ")) + ", found " + text;
      return {};
    },
    "S|step");
const CLI::Validator kMaxStepRange = bounds_validator(shipman::max_step_problem, "1e-6..1e4");

const CLI::Validator kSettingCheck(
    [](std::string& text) -> std::string {
      try {
        (void)shipman::parse_setting(text, "--set");
        return {};
      } catch (const shipman::InputError& e) {
        return e.problems().front().message;
      }
    },
    "KEY=VALUE");
const char* const kSetHelp =
    "Set a ship-file value, KEY=VALUE, as a study case's set does (docs/study.md section 2): e.g. "
    "coefficients.NRDOT=92.7, approach.speed=\"20 kn\", maneuvers.zigzag[0].rudder_deg=10; options.NAME "
    "sets a prediction option (a study's [options]). Checked as in the ship file; repeatable";

}  // namespace shipman::cli
