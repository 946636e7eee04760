#pragma once
// Small text helpers of the study module (private).

#include <string>
#include <string_view>
#include <vector>

namespace shipman::study_text {

/// A CSV field, quoted when it holds a comma, quote or line break.
std::string csv_field(std::string_view s);

/// A file-name-safe form of a case name: letters, digits, - _ . + = kept, others '_'.
std::string file_safe(std::string_view s, std::size_t max_length = 60);

}  // namespace shipman::study_text
