#pragma once
// Small helpers of the study module's tables and texts (private): the summary's columns,
// a case's values by name, CSV fields and file names, how a metric is shown.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shipman/model/ship.hpp"
#include "shipman/study/results.hpp"

namespace shipman::study_text {

/// A CSV field, quoted when it holds a comma, quote or line break.
std::string csv_field(std::string_view s);

/// A file-name-safe form of a case name: letters, digits, - _ . + = kept, others '_'.
std::string file_safe(std::string_view s, std::size_t max_length = 60);

/// How a metric is shown, chosen by the unit suffix of its name ("tactical_diameter_m"):
/// lengths in the ship's display units (shipman/model/ship.hpp), C in 1e-5 as the report
/// prints it, the others in the unit of their name.
struct Display {
  double factor = 1;  ///< shown = value * factor
  std::string unit;   ///< "ft", "deg/s", ...; "" for a plain number
};
Display display_of(const std::string& metric, const DisplayUnits& units);

bool ends_with(std::string_view s, std::string_view suffix);

/// A number as summary.csv writes it: the shortest text that reads back the same; "" for
/// none.
std::string number(double v);
std::string number(const std::optional<double>& v);

/// Keys of every input and every metric, in order of first appearance over the cases.
struct Columns {
  std::vector<std::string> inputs, metrics;
};
Columns columns(const StudyResults& r);

/// The case's metric `name`; null when the case has none of that name.
const std::optional<double>* find_metric(const CaseResult& c, const std::string& name);

/// The case's input `key`, the last one set when it is set twice (as in the case); null
/// when the case does not set it.
const StudyInput* find_input(const CaseResult& c, const std::string& key);

}  // namespace shipman::study_text
