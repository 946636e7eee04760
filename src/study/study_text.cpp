#include "study_text.hpp"

#include <algorithm>
#include <cctype>
#include <fmt/format.h>

namespace shipman::study_text {

std::string csv_field(std::string_view s) {
  if (s.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(s);
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string file_safe(std::string_view s, std::size_t max_length) {
  std::string out;
  for (unsigned char c : s) {
    if (out.size() >= max_length) break;
    out += std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '+' || c == '=' ? static_cast<char>(c) : '_';
  }
  return out;
}

}  // namespace shipman::study_text
