#pragma once
// Small text helpers of the study module (private).

#include <string>
#include <string_view>
#include <vector>

#include "shipman/model/ship.hpp"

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

}  // namespace shipman::study_text
